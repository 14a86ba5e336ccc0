#!/usr/bin/python3
"""slic-bench's image cache (--image-cache, --prerender) against rendering directly.

    check_image_cache.py --bench SLIC_BENCH --mpiexec MPIEXEC --data DIR --work DIR

1. A run that renders the CT directly and a run that only loads a freshly filled cache (with
   DISPLAY removed, so it could not render if it tried) must give identical CSV rows but for
   the times: image checksums, errors, bytes, messages, blends.
2. A truncated file, a flipped pixel byte and a file holding another view's key must each stop
   the run with a nonzero exit and an error line from every rank, within a timeout (no hang).
"""
import argparse
import csv
import glob
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Common"))
from mpiexec_flags import mpiexec_preflags  # noqa: E402

RANKS, SIZE, VIEWS = 3, 128, 2
TIMED = {"time_s", "schedule_s"}


def fail(message):
    sys.exit(f"check_image_cache: error: {message}")


def bench(args, extra, environment=None, expect_success=True):
    command = [args.mpiexec, "-n", str(RANKS), *mpiexec_preflags(args.mpiexec), args.bench, "--scene", "ct",
               "--data", args.data, "--size", f"{SIZE}x{SIZE}", "--views", str(VIEWS), "--frames", "1",
               "--algorithm", "slic,direct-send,binary-swap", "--rle", "both"] + extra
    try:
        run = subprocess.run(command, env=environment, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        fail(f"timed out (a hang?): {' '.join(command)}")
    if expect_success and run.returncode != 0:
        fail(f"exit {run.returncode}: {' '.join(command)}\n{run.stdout}{run.stderr}")
    return run


def rows(path):
    with open(path) as stream:
        return {(r["algorithm"], r["rle"], r["view"]): r for r in csv.DictReader(stream)}


def fnv1a(data):
    digest = 14695981039346656037
    for byte in data:
        digest = ((digest ^ byte) * 1099511628211) % 2**64
    return digest


def compare(direct, cached):
    if direct.keys() != cached.keys() or len(direct) != 2 * 3 * VIEWS:
        fail(f"rows differ: {sorted(direct)} against {sorted(cached)}")
    empty = f"{fnv1a(bytes(SIZE * SIZE * 4)):016x}"  # the checksum of a background-only image
    for key, row in direct.items():
        for column, value in row.items():
            if column not in TIMED and cached[key][column] != value:
                fail(f"{key} {column}: rendered {value}, from the cache {cached[key][column]}")
        if row["result_checksum"] == empty or not row["bytes_sent_total"].isdigit():
            fail(f"{key}: the composited image is empty or the counts are missing: {row}")
    checksums = {row["view"]: row["result_checksum"] for row in direct.values()}
    if len(set(checksums.values())) != VIEWS:
        fail(f"the views' images should differ: {checksums}")
    print(f"check_image_cache: {len(direct)} rows identical, rendered and from the cache; checksums {checksums}")


def corrupt_and_expect_error(args, cache, name, damage, reason):
    broken = os.path.join(args.work, f"cache-{name}")
    shutil.rmtree(broken, ignore_errors=True)
    shutil.copytree(cache, broken)
    victim = damage(broken)
    run = bench(args, ["--image-cache", broken], environment=without_display(), expect_success=False)
    output = run.stdout + run.stderr
    if run.returncode == 0:
        fail(f"{name}: a damaged cache ({victim}) was accepted")
    for rank in range(RANKS):
        if f"slic-bench: error: rank {rank}:" not in output:
            fail(f"{name}: rank {rank} printed no error:\n{output}")
    if reason not in output or "[view" in output:
        fail(f"{name}: expected '{reason}' before any frame:\n{output}")
    print(f"check_image_cache: {name}: exit {run.returncode}, every rank reported it ('{reason}')")


def view_file(cache, rank, view):
    found = glob.glob(os.path.join(cache, f"ct-*-n{RANKS}-r{rank}-v{view}of{VIEWS}-*.slicview"))
    if len(found) != 1:
        fail(f"expected one cache file for rank {rank}, view {view}: {found}")
    return found[0]


def truncate(cache):
    path = view_file(cache, 1, 1)
    os.truncate(path, os.path.getsize(path) - 100)
    return path


def flip_pixel_byte(cache):
    path = view_file(cache, 2, 0)
    data = bytearray(open(path, "rb").read())
    data[-1000] ^= 0x40  # inside the colour, before the checksum
    open(path, "wb").write(data)
    return path


def swap_views(cache):
    shutil.copy(view_file(cache, 0, 0), view_file(cache, 0, 1))
    return view_file(cache, 0, 1)


def without_display():
    environment = dict(os.environ)
    environment.pop("DISPLAY", None)
    return environment


def main():
    parser = argparse.ArgumentParser()
    for option in ("--bench", "--mpiexec", "--data", "--work"):
        parser.add_argument(option, required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    cache = os.path.join(args.work, "cache")
    direct_csv, cached_csv = os.path.join(args.work, "direct.csv"), os.path.join(args.work, "cached.csv")
    bench(args, ["--csv", direct_csv])
    fill = bench(args, ["--image-cache", cache, "--prerender"])
    files = glob.glob(os.path.join(cache, "*.slicview"))
    if len(files) != RANKS * VIEWS or "[prerender] view 2/2" not in fill.stdout:
        fail(f"the pre-render pass should write {RANKS * VIEWS} files and report progress: {files}\n{fill.stdout}")
    bench(args, ["--image-cache", cache, "--csv", cached_csv], environment=without_display())
    compare(rows(direct_csv), rows(cached_csv))
    corrupt_and_expect_error(args, cache, "truncated", truncate, "(truncated)")
    corrupt_and_expect_error(args, cache, "flipped", flip_pixel_byte, "checksum mismatch")
    corrupt_and_expect_error(args, cache, "swapped", swap_views, "view=0 of 2")


if __name__ == "__main__":
    main()
