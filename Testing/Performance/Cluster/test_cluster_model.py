"""cluster_model against predictions computed by hand (python3 -m unittest test_cluster_model)."""
import contextlib
import io
import math
import os
import unittest

import cluster_model
from cluster_model import (CODECS, NO_CODEC, PAPER_CLUSTER, Cluster, Codec, Counts, Scene, counts_of, host_link_floor,
                           predict, predict_nodes, predict_row, prediction_table, radix_factors)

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



def old_predict(counts, cluster=PAPER_CLUSTER):
    """The model before codecs, kept verbatim: compression off must give exactly this."""
    return (cluster.alpha * max(counts.messages_sent, counts.messages_received)
            + max(counts.bytes_sent, counts.bytes_received) / cluster.beta
            + counts.blended_pixels / cluster.blend_rate)


class CompressionTest(unittest.TestCase):
    CLUSTER = Cluster(alpha=1.0, beta=2.0, blend_rate=4.0)
    COUNTS = Counts(messages_sent=3, messages_received=1, bytes_sent=8, bytes_received=6, blended_pixels=12)

    def test_half_ratio_by_hand(self):
        # 3 messages * 1 s + 0.5 * 8 B / 2 B/s + 12 px / 4 px/s + (8 + 6) B / 7 B/s = 3 + 2 + 3 + 2
        self.assertAlmostEqual(predict(self.COUNTS, self.CLUSTER, Codec("half", 0.5, 7.0)), 10.0, places=12)
        # The same counts uncompressed: 3 + 4 + 3; ratio 0.5 halved the wire term, the codec added 2.
        self.assertAlmostEqual(predict(self.COUNTS, self.CLUSTER), 10.0, places=12)
        self.assertAlmostEqual(predict(self.COUNTS, self.CLUSTER, Codec("free", 0.25, math.inf)), 7.0, places=12)

    def test_off_reproduces_the_old_model_exactly(self):
        for counts in (self.COUNTS, counts_of(ROW), Counts(20, 10, 2380000, 1190000, 0), Counts(1, 2, 3, 4, 5)):
            for cluster in (PAPER_CLUSTER, self.CLUSTER):
                self.assertEqual(predict(counts, cluster), old_predict(counts, cluster))
                self.assertEqual(predict(counts, cluster, CODECS["off"]), old_predict(counts, cluster))
        for compression in ("off", ""):
            self.assertEqual(predict_row(dict(ROW, compression=compression)), old_predict(counts_of(ROW)))

    def test_a_compressed_row(self):
        # The row's byte columns are wire bytes at ratio 100 / 200: the payload is twice them, and
        # the codec time is that payload at LZ4's rate, on top of the row's own wire time.
        row = dict(ROW, compression="lz4", bytes_sent_total="100", payload_bytes_sent_total="200")
        codec_s = 2 * (200000 + 1190000) / CODECS["lz4"].rate
        self.assertAlmostEqual(predict_row(row), 0.1103 + codec_s, places=12)
        # Under auto, the codec the reported frame used; an older CSV without the column says nothing.
        self.assertEqual(predict_row(dict(row, compression="auto", codec="lz4")), predict_row(row))
        self.assertEqual(predict_row(dict(row, compression="auto", codec="off")),
                         predict_row(dict(ROW, compression="off")))
        self.assertIsNone(predict_row(dict(row, compression="auto")))

    def test_measured_codecs(self):
        self.assertEqual(CODECS["lz4"], Codec("lz4", ratio=0.4230, rate=380.8e6))
        self.assertEqual(CODECS["zstd"], Codec("zstd", ratio=0.3666, rate=263.5e6))
        self.assertIs(CODECS["off"], NO_CODEC)


class NodeCountTest(unittest.TestCase):
    CLUSTER = Cluster(alpha=1.0, beta=2.0, blend_rate=4.0)
    # host_pixels 63 at 64 nodes is 60 at 16 (the union less the host's 1/16 instead of 1/64).
    SCENE = Scene(pixels=1000, host_pixels=63, sent_pixels_8=40, blended_pixels_8=8, active_pixels=64)

    def test_slic_by_hand(self):
        shrink = 0.5 ** (2 / 3)  # (8 / 16)^(2/3)
        # 30 messages into the host; 60 px * 4 B received against 40 * shrink * 4 B sent.
        expected = 30 * 1.0 + 240 / 2.0 + 8 * shrink / 4.0
        self.assertAlmostEqual(predict_nodes("slic", 16, self.SCENE, self.CLUSTER), expected, places=12)
        codec = Codec("half", 0.5, 10.0)
        self.assertAlmostEqual(predict_nodes("slic", 16, self.SCENE, self.CLUSTER, codec),
                               30 + 120 / 2.0 + 8 * shrink / 4.0 + (240 + 160 * shrink) / 10.0, places=12)
        with self.assertRaises(ValueError):
            predict_nodes("slic", 8, self.SCENE, self.CLUSTER)

    def test_icet_by_hand(self):
        # Tree, 8 nodes: 3 rounds into the root, 1, 2 and 4 blocks' pixels: 64 * (1/8, 1/4, 1/2)^(2/3).
        pixels = 16 + 64 * 0.25 ** (2 / 3) + 64 * 0.5 ** (2 / 3)
        self.assertAlmostEqual(predict_nodes("icet-tree", 8, self.SCENE, self.CLUSTER),
                               3 * 1.0 + pixels * 4 / 2.0 + pixels / 4.0, places=12)
        # Binary swap, 2 nodes: one round moving half a block's 64 * (1/2)^(2/3) pixels, then the
        # display rank gathers the other half of the 1000-pixel image dense.
        moved = 64 * 0.5 ** (2 / 3) / 2
        expected = 1.0 + moved * 4 / 2.0 + moved / 4.0 + 1.0 + 500 * 4 / 2.0
        self.assertAlmostEqual(predict_nodes("icet-bswap", 2, self.SCENE, self.CLUSTER), expected, places=12)
        self.assertAlmostEqual(predict_nodes("icet-radixk", 2, self.SCENE, self.CLUSTER), expected, places=12)
        self.assertEqual([radix_factors(n) for n in (2, 64, 256, 1024)], [[2], [8, 8], [8, 8, 4], [8, 8, 8, 2]])
        with self.assertRaises(ValueError):  # IceT has no general codec
            predict_nodes("icet-tree", 8, self.SCENE, self.CLUSTER, CODECS["lz4"])

    def test_a_larger_image_scales_every_pixel_count(self):
        larger = self.SCENE.at_side(20)  # 400 pixels: 0.4 times every count
        self.assertEqual(larger.pixels, 400)
        for got, expected in zip((larger.host_pixels, larger.sent_pixels_8, larger.blended_pixels_8,
                                  larger.active_pixels), (25.2, 16, 3.2, 25.6)):
            self.assertAlmostEqual(got, expected, places=12)

    def test_benchmarks_md_holds_the_printed_table(self):
        document = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "Documentation",
                                "Benchmarks.md")
        with open(document) as stream:
            text = stream.read()
        for line in prediction_table().splitlines():
            self.assertIn(line + "\n", text)

    def test_the_command_line(self):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            cluster_model.main(["--nodes", "64", "--sizes", "1024", "--compression", "off,zstd"])
        lines = out.getvalue().splitlines()
        self.assertEqual(lines[2], "| algorithm | 64 nodes, 1024x1024 (s) |")
        self.assertEqual([line.split(" |")[0] for line in lines[4:]],
                         ["| slic", "| slic+zstd", "| icet-tree", "| icet-radixk", "| icet-bswap"])
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            cluster_model.main(["--compression", "gzip"])


if __name__ == "__main__":
    unittest.main()
