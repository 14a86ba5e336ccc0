"""paper_figures.py's count of the codecs SLIC's default ran, from the study's frame CSVs."""
import csv
import os
import tempfile
import unittest

import paper_figures

HEADER = ["algorithm", "view", "frame", "wall_start_s", "time_s", "max_abs_error", "result_checksum", "codec",
          "bytes_into_host"]


def write_frames(directory, name, frames):
    with open(os.path.join(directory, name), "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(HEADER)
        for algorithm, view, frame, codec in frames:
            writer.writerow([algorithm, view, frame, "0", "0.01", "0", "0", codec, "100"])


class DefaultCodecsTest(unittest.TestCase):
    def test_counts_the_defaults_timed_frames_per_point(self):
        default = paper_figures.SLIC_DEFAULT
        with tempfile.TemporaryDirectory() as out:
            write_frames(out, "frames-n16-s1024.csv", [
                (default, 0, 0, "off"),  # the warm-up: not timed
                (default, 0, 1, "lz4"), (default, 0, 2, "zstd"), (default, 0, 3, "zstd"),
                (default, 1, 0, "zstd"), (default, 1, 1, "off"),
                ("slic+trim+clip", 0, 1, "off"),  # another configuration
            ])
            write_frames(out, "frames-n2-s256.csv", [(default, 0, 1, "zstd")])
            write_frames(out, "paper-n2-s256.csv", [(default, 0, 1, "lz4")])  # not a frame CSV
            counts = paper_figures.default_codecs(out)
        self.assertEqual(dict(counts[(16, 1024)]), {"lz4": 1, "zstd": 2, "off": 1})
        self.assertEqual(dict(counts[(2, 256)]), {"zstd": 1})
        self.assertEqual(set(counts), {(16, 1024), (2, 256)})


if __name__ == "__main__":
    unittest.main()
