#!/usr/bin/python3
"""slic-schedule-bench's volume scenes against slic-bench's rendered runs.

    check_schedule_spans.py --bench SLIC_BENCH --schedule-bench SLIC_SCHEDULE_BENCH --mpiexec MPIEXEC --data DIR
                            --work DIR

The paper study counts the spans of Figures 11 and 12 with slic-schedule-bench, which aims VTK's
camera at the CT without rendering it. For every rank count and view, the spans it counts must be
those SLIC scheduled in a slic-bench run that rendered the same views on that many ranks (its CSV's
spans_total). It runs with DISPLAY removed: the count needs no X server.
"""
import argparse
import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Common"))
from mpiexec_flags import mpiexec_preflags  # noqa: E402

SIZE, VIEWS = "160x120", 3


def fail(message):
    sys.exit(f"check_schedule_spans: error: {message}")


def run(command, environment=None):
    try:
        done = subprocess.run(command, env=environment, capture_output=True, text=True, timeout=240)
    except subprocess.TimeoutExpired:
        fail(f"timed out: {' '.join(command)}")
    if done.returncode != 0:
        fail(f"exit {done.returncode}: {' '.join(command)}\n{done.stdout}{done.stderr}")


def spans_by_view(path, key):
    with open(path) as stream:
        return {int(row["view"]): int(row["spans_total"]) for row in csv.DictReader(stream) if key(row)}


def check(args, ranks):
    rendered = os.path.join(args.work, f"rendered-n{ranks}.csv")
    counted = os.path.join(args.work, f"counted-n{ranks}.csv")
    run([args.mpiexec, "-n", str(ranks), *mpiexec_preflags(args.mpiexec), args.bench, "--scene", "ct",
         "--data", args.data, "--size", SIZE, "--views", str(VIEWS), "--frames", "1", "--algorithm", "slic",
         "--csv", rendered])
    no_display = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    run([args.schedule_bench, "--scene", "ct", "--data", args.data, "--blocks", str(ranks), "--size", SIZE,
         "--views", str(VIEWS), "--csv", counted], no_display)
    scheduled = spans_by_view(rendered, lambda row: row["algorithm"] == "slic")
    counts = spans_by_view(counted, lambda row: int(row["blocks"]) == ranks)
    if sorted(scheduled) != list(range(VIEWS)) or scheduled != counts:
        fail(f"{ranks} ranks: slic-bench scheduled {scheduled} spans per view, slic-schedule-bench counted {counts}")
    if ranks > 1 and min(counts.values()) <= ranks:
        fail(f"{ranks} ranks: too few spans to tell anything apart: {counts}")
    print(f"{ranks} ranks: spans per view {counts}, the same in both")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--bench", "--schedule-bench", "--mpiexec", "--data", "--work"):
        parser.add_argument(name, required=True)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    for ranks in (2, 3, 5):
        check(args, ranks)
    print("slic-schedule-bench counts the spans slic-bench schedules")


if __name__ == "__main__":
    main()
