#!/usr/bin/python3
"""slic-bench's codec column, and the cluster model's prediction of auto rows from it.

    check_codec_column.py --bench SLIC_BENCH --mpiexec MPIEXEC --work DIR

A row's byte and codec-time columns are its view's last frame's, so its codec column must name the
codec that frame used. With one timed frame a view, Auto's frames run off (the warm-up), LZ4, zstd
(its probes), then its choice: view 0 reports LZ4 and every later view the choice. The bytes must
agree with the codec (on the wire as many as the payload exactly when it is off), and the model
must predict every row from it. The frame CSV names every frame's codec, auto's in that order,
and each view's last frame there is its row.
"""
import argparse
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Common"))
sys.path.insert(0, os.path.join(HERE, "Cluster"))
import cluster_model  # noqa: E402
from mpiexec_flags import mpiexec_preflags  # noqa: E402

VIEWS = 4


def fail(message):
    sys.exit(f"check_codec_column: error: {message}")


def read(path):
    with open(path) as stream:
        return list(csv.DictReader(stream))


def rows_of(args):
    """The rows of the CSV, and of the frame CSV."""
    path = os.path.join(args.work, "codec-column.csv")
    frames = os.path.join(args.work, "codec-column-frames.csv")
    command = [args.mpiexec, "-n", "3", *mpiexec_preflags(args.mpiexec), args.bench, "--algorithm", "slic",
               "--compression", "off,lz4,auto", "--size", "96x64", "--views", str(VIEWS), "--frames", "1",
               "--format", "rgba32f", "--csv", path, "--frame-csv", frames]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=240)
    except subprocess.TimeoutExpired:
        fail(f"timed out: {' '.join(command)}")
    if done.returncode != 0:
        fail(f"exit {done.returncode}: {' '.join(command)}\n{done.stdout}{done.stderr}")
    return read(path), read(frames)


def check_row(row):
    what = f"{row['compression']} row of view {row['view']}"
    codec = row["codec"]
    expected = {row["compression"]}
    if row["compression"] == "auto":
        expected = {"lz4"} if row["view"] == "0" else {"off", "lz4", "zstd"}
    if codec not in expected:
        fail(f"{what}: codec {codec!r}, expected one of {sorted(expected)}")
    wire, payload = int(row["bytes_sent_total"]), int(row["payload_bytes_sent_total"])
    if (codec == "off") != (wire == payload) or payload == 0:
        fail(f"{what}: {wire} bytes on the wire for a payload of {payload} with codec {codec}")
    if cluster_model.predict_row(row) is None:
        fail(f"{what}: the cluster model predicts nothing")
    return codec


def check_frames(rows, frames):
    """Each configuration's frames in order: the codec it was told, or auto's warm-up and probes
    then its choices; and the last frame of every view as its row reports it."""
    for compression in ("off", "lz4", "auto"):
        label = "slic" if compression == "off" else f"slic+{compression}"
        mine = sorted((r for r in frames if r["algorithm"] == label), key=lambda r: (int(r["view"]), int(r["frame"])))
        codecs = [r["codec"] for r in mine]
        if len(codecs) != 2 * VIEWS:
            fail(f"{label}: {len(codecs)} frame rows, expected {2 * VIEWS} (a warm-up and a timed frame a view)")
        allowed = {"off", "lz4", "zstd"} if compression == "auto" else {compression}
        if (compression == "auto" and codecs[:3] != ["off", "lz4", "zstd"]) or not set(codecs) <= allowed:
            fail(f"{label}: frame codecs {codecs}")
        for row in (r for r in rows if r["compression"] == compression):
            last = mine[2 * int(row["view"]) + 1]
            if (last["codec"], last["bytes_into_host"]) != (row["codec"], row["bytes_into_host"]):
                fail(f"{label}, view {row['view']}: last frame {last['codec']}, {last['bytes_into_host']} B into the"
                     f" host; its row {row['codec']}, {row['bytes_into_host']} B")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--bench", "--mpiexec", "--work"):
        parser.add_argument(name, required=True)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    rows, frames = rows_of(args)
    if sorted((row["compression"], row["view"]) for row in rows) != sorted(
            (c, str(v)) for c in ("off", "lz4", "auto") for v in range(VIEWS)):
        fail(f"expected one row per compression and view, got {[(r['compression'], r['view']) for r in rows]}")
    auto = [check_row(row) for row in sorted(rows, key=lambda r: int(r["view"])) if row["compression"] == "auto"]
    for row in rows:
        if row["compression"] != "auto":
            check_row(row)
    check_frames(rows, frames)
    print(f"the codec column names each frame's codec (auto by view: {', '.join(auto)})")


if __name__ == "__main__":
    main()
