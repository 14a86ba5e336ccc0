"""cluster_model against predictions computed by hand (python3 -m unittest test_cluster_model)."""
import unittest

from cluster_model import PAPER_CLUSTER, Cluster, Counts, counts_of, host_link_floor, predict, predict_row

# A row as slic-bench writes it (only the columns the model reads, plus one it must ignore).
ROW = {"algorithm": "slic", "time_s": "0.5", "messages_max_rank": "10", "messages_received_max_rank": "63",
       "bytes_sent_max_rank": "200000", "bytes_received_max_rank": "1190000", "blended_pixels_max_rank": "100000",
       "bytes_into_host": "1190000"}


class ClusterModelTest(unittest.TestCase):
    def test_paper_cluster_constants(self):
        self.assertEqual(PAPER_CLUSTER, Cluster(alpha=100e-6, beta=11.9e6, blend_rate=25e6))

    def test_a_row_by_hand(self):
        # 63 messages * 100 us + 1,190,000 B / 11.9 MB/s + 100,000 px / 25 Mpx/s
        # = 0.0063 + 0.1 + 0.004 s
        self.assertAlmostEqual(predict_row(ROW), 0.1103, places=12)
        self.assertAlmostEqual(host_link_floor(ROW), 0.1, places=12)

    def test_the_busier_direction_counts(self):
        # Sending dominates here: 20 messages, 2,380,000 B out against 10 and 1,190,000 in.
        counts = Counts(messages_sent=20, messages_received=10, bytes_sent=2380000, bytes_received=1190000,
                        blended_pixels=0)
        self.assertAlmostEqual(predict(counts), 20 * 100e-6 + 0.2, places=12)

    def test_other_constants(self):
        cluster = Cluster(alpha=1.0, beta=2.0, blend_rate=4.0)
        counts = Counts(messages_sent=3, messages_received=1, bytes_sent=8, bytes_received=6, blended_pixels=12)
        self.assertAlmostEqual(predict(counts, cluster), 3 * 1.0 + 8 / 2.0 + 12 / 4.0, places=12)

    def test_unknown_counts_give_no_prediction(self):
        iceT = dict(ROW, messages_max_rank="", messages_received_max_rank="", bytes_received_max_rank="",
                    blended_pixels_max_rank="", bytes_into_host="")
        self.assertIsNone(counts_of(iceT))
        self.assertIsNone(predict_row(iceT))
        self.assertIsNone(host_link_floor(iceT))
        older = {k: v for k, v in ROW.items() if k != "bytes_received_max_rank"}  # a CSV from before the columns
        self.assertIsNone(predict_row(older))


if __name__ == "__main__":
    unittest.main()
