#!/usr/bin/python3
"""The paper's table and figures from paper_study.sh's CSVs (matplotlib, Agg backend).

    paper_figures.py OUT

Writes OUT/table1.md (SLIC's mean time per node count and size, beside the host-link floor) and
OUT/figure7.png (time against nodes for each algorithm and size), figure8.png (the active-pixel
variants), figure10.png (schedule time against nodes), figure11.png and figure12.png (spans per
node and in total), and bytes.png (bytes sent against the lower bound).
"""
import collections
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GOODPUT = 11.9e6  # bytes/s into one node, measured on the emulated cluster (Benchmarks.md)


def load(out):
    rows = []
    for path in sorted(glob.glob(os.path.join(out, "paper-n*-s*.csv"))):
        with open(path) as stream:
            rows.extend(csv.DictReader(stream))
    if not rows:
        sys.exit(f"paper_figures: error: no paper-n*-s*.csv under {out}")
    return rows


def label(row):
    return row["algorithm"] + ("+rle" if row["rle"] == "1" else "")


def means(rows, value):
    """(label, size) -> {nodes: mean of value over views}"""
    sums = collections.defaultdict(lambda: collections.defaultdict(list))
    for row in rows:
        sums[(label(row), int(row["width"]))][int(row["ranks"])].append(value(row))
    return {key: {n: sum(v) / len(v) for n, v in per.items()} for key, per in sums.items()}


def plot(path, series, ylabel, title, logy=True):
    sizes = sorted({size for _, size in series})
    figure, axes = plt.subplots(1, len(sizes), figsize=(4.5 * len(sizes), 4), squeeze=False)
    for axis, size in zip(axes[0], sizes):
        for (name, s), points in sorted(series.items()):
            if s == size:
                nodes = sorted(points)
                axis.plot(nodes, [points[n] for n in nodes], marker="o", label=name)
        axis.set_title(f"{size}x{size}")
        axis.set_xlabel("nodes")
        axis.set_xscale("log", base=2)
        if logy:
            axis.set_yscale("log")
        axis.set_ylabel(ylabel)
        axis.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=7)
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(out):
    rows = load(out)
    times = means(rows, lambda r: float(r["time_s"]))
    plot(os.path.join(out, "figure7.png"), {k: v for k, v in times.items() if "+rle" not in k[0]},
         "frame time (s)", "Figure 7: compositing time, dense")
    plot(os.path.join(out, "figure8.png"), {k: v for k, v in times.items() if "+rle" in k[0] or k[0] == "slic"},
         "frame time (s)", "Figure 8: active-pixel variants")
    slic = [r for r in rows if r["algorithm"] == "slic" and r["rle"] == "0" and r["policy"] == "paper"]
    plot(os.path.join(out, "figure10.png"), means(slic, lambda r: 1e3 * float(r["schedule_s"])),
         "schedule time (ms)", "Figure 10: SLIC's schedule time, slowest rank", logy=False)
    plot(os.path.join(out, "figure11.png"), means(slic, lambda r: int(r["spans_total"]) / int(r["ranks"])),
         "spans per node", "Figure 11: spans per node", logy=False)
    plot(os.path.join(out, "figure12.png"), means(slic, lambda r: int(r["spans_total"])),
         "spans", "Figure 12: spans in total", logy=False)
    plot(os.path.join(out, "bytes.png"),
         means([r for r in rows if r["algorithm"] != "reference"],
               lambda r: int(r["bytes_sent_total"]) / max(1, int(r["lower_bound_bytes"]))),
         "bytes sent / lower bound", "Bytes against the frame lower bound")
    floors = means(slic, lambda r: int(r["bytes_into_host"]) / GOODPUT)
    with open(os.path.join(out, "table1.md"), "w") as table:
        sizes = sorted({s for _, s in times if _ == "slic"})
        nodes = sorted({n for (name, _), per in times.items() if name == "slic" for n in per})
        table.write("| nodes | " + " | ".join(f"{s}x{s}: time (floor) s" for s in sizes) + " |\n")
        table.write("| --- |" + " --- |" * len(sizes) + "\n")
        for n in nodes:
            cells = [f"{times[('slic', s)][n]:.3f} ({floors[('slic', s)][n]:.3f})" for s in sizes]
            table.write(f"| {n} | " + " | ".join(cells) + " |\n")
    print(f"[paper] figures and table1.md written under {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/paper")
