#!/usr/bin/env python3
"""The tables of fault_study.sh's runs, in Markdown: each fault's frame times against the healthy
runs', every frame's error, and what netemu counted on the network (TCP retransmissions and
timeouts, packets dropped)."""
import argparse
import csv
import re
import statistics
from pathlib import Path

ALGORITHMS = ["slic", "slic+rle", "icet-tree"]


def frames(out, run):
    """{algorithm: [rows]} of a run's --frame-csv, times and errors as floats."""
    by_algorithm = {}
    with open(out / f"{run}-frames.csv") as file:
        for row in csv.DictReader(file):
            for key in ("wall_start_s", "time_s", "max_abs_error"):
                row[key] = float(row[key])
            row["frame"] = int(row["frame"])
            by_algorithm.setdefault(row["algorithm"], []).append(row)
    return by_algorithm


def network(out, run):
    """What netemu's log says of the run: wall time, retransmissions, timeouts, drops, flap."""
    text = (out / f"{run}.log").read_text()
    found = {}
    for key, pattern in [("wall", r"run: ([0-9.]+) s;"), ("retransmitted", r"retransmitted (\d+) segments"),
                         ("timeouts", r"(\d+) timeouts"), ("probes", r"(\d+) tail loss probes"),
                         ("queue_drops", r"queues dropped (\d+)"),
                         ("loss_drops", r"loss: (\d+) packets dropped"), ("down", r"down at ([0-9.]+)"),
                         ("up", r"up at ([0-9.]+)")]:
        match = re.search(pattern, text)
        found[key] = float(match.group(1)) if match else None
    return found


def timed(rows):
    """The frames slic-bench times (frame 0 is each view's warm-up)."""
    return [row["time_s"] for row in rows if row["frame"] > 0]


def mean_time(rows):
    return statistics.mean(timed(rows))


def worst_error(rows):
    return max(row["max_abs_error"] for row in rows)


def same_images(rows, healthy_rows):
    """Whether every frame's image equals the healthy runs' image of its view, checksum for checksum."""
    expected = {}
    for row in healthy_rows:
        expected.setdefault(row["view"], set()).add(row["result_checksum"])
    return all(expected.get(row["view"]) == {row["result_checksum"]} for row in rows)


def counts(net):
    drops = f"{net['loss_drops']:.0f} by the loss rule, " if net["loss_drops"] is not None else ""
    probes = f", {net['probes']:.0f} tail loss probes" if net["probes"] is not None else ""
    return (f"{net['retransmitted']:.0f} retransmitted, {net['timeouts']:.0f} timeouts{probes}; "
            f"{drops}{net['queue_drops']:.0f} by the queues")


def fault_table(out, fault, healthy_runs):
    """Mean, median and max frame time with the fault against the healthy runs' mean."""
    faulty = frames(out, fault)
    healthy = [frames(out, run) for run in healthy_runs]
    lines = [f"| algorithm | healthy mean (s) | {fault} mean (s) | slowdown | {fault} median (s) | "
             f"{fault} max (s) | frames over twice the healthy median | frames checked | max error | "
             "images as healthy |", "|" + " --- |" * 10]
    for algorithm in ALGORITHMS:
        base = [mean_time(run[algorithm]) for run in healthy]
        rows = faulty[algorithm]
        twice = 2 * statistics.median([t for run in healthy for t in timed(run[algorithm])])
        lines.append(f"| {algorithm} | {statistics.mean(base):.4f} ({', '.join(f'{b:.4f}' for b in base)}) | "
                     f"{mean_time(rows):.4f} | {mean_time(rows) / statistics.mean(base):.2f}x | "
                     f"{statistics.median(timed(rows)):.4f} | {max(timed(rows)):.4f} | "
                     f"{sum(t > twice for t in timed(rows))} of {len(timed(rows))} | {len(rows)} | "
                     f"{worst_error(rows):g} | "
                     f"{'yes' if same_images(rows, [r for run in healthy for r in run[algorithm]]) else 'no'} |")
    lines.append("")
    lines.append(f"Network during the {fault} run: {counts(network(out, fault))}; healthy runs: "
                 + "; ".join(counts(network(out, run)) for run in healthy_runs) + ".")
    return lines


def flap_table(out):
    """Per algorithm: the healthy and the flapped run of 50 frames, and the frames the outage hit."""
    lines = ["| algorithm | run | frames checked | max error | images as healthy | median (s) | max (s) | "
             "sum of frames (s) | wall (s) | network |", "|" + " --- |" * 10]
    notes = []
    for algorithm in ALGORITHMS:
        healthy = frames(out, f"flap-healthy-{algorithm}")[algorithm]
        for run in (f"flap-healthy-{algorithm}", f"flap-{algorithm}"):
            rows = frames(out, run)[algorithm]
            net = network(out, run)
            lines.append(f"| {algorithm} | {'healthy' if 'healthy' in run else 'flap'} | {len(rows)} | "
                         f"{worst_error(rows):g} | {'yes' if same_images(rows, healthy) else 'no'} | "
                         f"{statistics.median(timed(rows)):.4f} | {max(timed(rows)):.4f} | "
                         f"{sum(timed(rows)):.2f} | {net['wall']:.2f} | {counts(net)} |")
        notes.append(hit_frames(algorithm, frames(out, f"flap-{algorithm}")[algorithm],
                                network(out, f"flap-{algorithm}")))
    return lines + [""] + notes


def hit_frames(algorithm, rows, net):
    """The frames that were running while the link was down, and how long they took."""
    if net["down"] is None or net["up"] is None:
        return f"- {algorithm}: the log has no flap times."
    hit = [row for row in rows
           if row["wall_start_s"] < net["up"] and row["wall_start_s"] + row["time_s"] > net["down"]]
    where = ", ".join(f"frame {row['frame']} started {row['wall_start_s'] - net['down']:+.2f} s from the link "
                      f"going down, took {row['time_s']:.3f} s" for row in hit)
    if not hit:
        return f"- {algorithm}: link down for {net['up'] - net['down']:.2f} s, while no frame ran."
    end = max(row["wall_start_s"] + row["time_s"] for row in hit)
    others = statistics.median(row["time_s"] for row in rows if row not in hit and row["frame"] > 0)
    cost = sum(row["time_s"] for row in hit) - len(hit) * others
    return (f"- {algorithm}: link down for {net['up'] - net['down']:.2f} s; {where}; the last of them ended "
            f"{end - net['up']:.2f} s after the link came back; {cost:.2f} s more than as many of the run's "
            f"other frames (median {others:.4f} s).")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", type=Path)
    parser.add_argument("--nodes", type=int, default=8)
    parser.add_argument("--node", type=int, default=5)
    args = parser.parse_args()
    healthy = ["healthy", "healthy-again"]
    loss_healthy = ["loss-healthy", "loss-healthy-again"]  # --loss 0: one frame a packet, none dropped
    sections = [(f"1% loss on every node, {args.nodes} nodes", fault_table(args.out, "loss", loss_healthy)),
                (f"node {args.node} at 10 Mbit/s, the others at 100", fault_table(args.out, "straggler", healthy)),
                (f"node {args.node}'s link down for 2 s during 50 frames", flap_table(args.out))]
    for title, lines in sections:
        print(f"### {title}\n")
        print("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
