#!/usr/bin/python3
"""The paper's table and figures from paper_study.sh's CSVs (matplotlib, Agg backend).

    paper_figures.py OUT

Writes OUT/table1.md (SLIC's mean time per node count and size, beside the alpha-beta model's
prediction from the run's counts and the host-link floor; cluster_model.py), OUT/model.md (every
algorithm at the largest node count: measured, model, floor and their ratios), OUT/model.png
(measured against predicted time against nodes) and OUT/figure7.png (time against nodes for each algorithm and size), figure8.png (the active-pixel
variants), figure10.png (schedule time against nodes), figure11.png and figure12.png (spans per
node and in total: from the spans pass's spans-n*-s*.csv, 120 views, when it ran), and bytes.png
(bytes sent against the lower bound).
"""
import collections
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cluster_model  # noqa: E402


def read_csvs(out, pattern):
    rows = []
    for path in sorted(glob.glob(os.path.join(out, pattern))):
        with open(path) as stream:
            rows.extend(csv.DictReader(stream))
    return rows


def load(out):
    rows = read_csvs(out, "paper-n*-s*.csv")
    if not rows:
        sys.exit(f"paper_figures: error: no paper-n*-s*.csv under {out}")
    return rows


def plot_spans(out, slic):
    """Figures 11 and 12 from the spans pass's spans-n*-s*.csv when it ran (slic-schedule-bench,
    the paper's 120 views), else from the study's own views."""
    spans = read_csvs(out, "spans-n*-s*.csv")
    rows, nodes = (spans, "blocks") if spans else (slic, "ranks")
    views = len({row["view"] for row in rows})
    series = lambda r: ("slic", int(r["width"]))  # noqa: E731
    per_node = means(rows, lambda r: int(r["spans_total"]) / int(r[nodes]), series, nodes)
    total = means(rows, lambda r: int(r["spans_total"]), series, nodes)
    plot(os.path.join(out, "figure11.png"), per_node, "spans per node",
         f"Figure 11: spans per node, {views} views", logy=False)
    plot(os.path.join(out, "figure12.png"), total, "spans", f"Figure 12: spans in total, {views} views", logy=False)


def label(row):
    return row["algorithm"] + ("+rle" if row["rle"] == "1" else "")


def means(rows, value, series=lambda r: (label(r), int(r["width"])), nodes="ranks"):
    """series(row) (by default (label, size)) -> {nodes: mean of value over views}"""
    sums = collections.defaultdict(lambda: collections.defaultdict(list))
    for row in rows:
        sums[series(row)][int(row[nodes])].append(value(row))
    return {key: {n: sum(v) / len(v) for n, v in per.items()} for key, per in sums.items()}


def known(rows, value):
    """The rows where value(row) is known, with it."""
    return [(row, value(row)) for row in rows if value(row) is not None]


def means_of_known(rows, value):
    return means([row for row, _ in known(rows, value)], value)


def plot(path, series, ylabel, title, logy=True, styles=None):
    sizes = sorted({size for _, size in series})
    figure, axes = plt.subplots(1, len(sizes), figsize=(max(4.5 * len(sizes), 7), 4), squeeze=False)
    for axis, size in zip(axes[0], sizes):
        for (name, s), points in sorted(series.items()):
            if s == size:
                nodes = sorted(points)
                style = dict({"marker": "o"}, **(styles(name) if styles else {}))
                axis.plot(nodes, [points[n] for n in nodes], label=name, **style)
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
    policy = "host-aware" if any(r["policy"] == "host-aware" for r in rows) else "paper"  # one, if both ran
    slic = [r for r in rows if r["algorithm"] == "slic" and r["rle"] == "0" and r["policy"] == policy]
    plot(os.path.join(out, "figure10.png"), means(slic, lambda r: 1e3 * float(r["schedule_s"])),
         "schedule time (ms)", "Figure 10: SLIC's schedule time, slowest rank", logy=False)
    plot_spans(out, slic)
    plot(os.path.join(out, "bytes.png"),
         means([r for r in rows if r["algorithm"] != "reference"],
               lambda r: int(r["bytes_sent_total"]) / max(1, int(r["lower_bound_bytes"]))),
         "bytes sent / lower bound", "Bytes against the frame lower bound")
    models = means_of_known(rows, cluster_model.predict_row)
    floors = means_of_known(rows, cluster_model.host_link_floor)
    plot_model(os.path.join(out, "model.png"), times, models)
    write_table1(os.path.join(out, "table1.md"), times, models, floors)
    write_model_table(os.path.join(out, "model.md"), times, models, floors)
    print(f"[paper] figures, table1.md and model.md written under {out}")


def cell(series, key, n, digits=3):
    value = series.get(key, {}).get(n)
    return "n/a" if value is None else f"{value:.{digits}f}"


def write_table1(path, times, models, floors):
    """SLIC's measured time per node count and size, with the model's and the floor's."""
    sizes = sorted({s for name, s in times if name == "slic"})
    nodes = sorted({n for (name, _), per in times.items() if name == "slic" for n in per})
    with open(path, "w") as table:
        table.write("| nodes | " + " | ".join(f"{s}x{s}: time / model / floor (s)" for s in sizes) + " |\n")
        table.write("| --- |" + " --- |" * len(sizes) + "\n")
        for n in nodes:
            cells = [" / ".join(cell(series, ("slic", s), n) for series in (times, models, floors)) for s in sizes]
            table.write(f"| {n} | " + " | ".join(cells) + " |\n")


def write_model_table(path, times, models, floors):
    """Every algorithm at the largest node count: the goal is measured and model within 1.15x of
    the floor."""
    largest = max(n for per in times.values() for n in per)
    with open(path, "w") as table:
        table.write(f"{largest} nodes; model: cluster_model.PAPER_CLUSTER = {cluster_model.PAPER_CLUSTER}\n\n")
        table.write("| algorithm | size | measured (s) | model (s) | floor (s) | measured / floor | model / floor |\n")
        table.write("| --- | --- | --- | --- | --- | --- | --- |\n")
        for key in sorted(k for k, per in times.items() if largest in per):
            floor = floors.get(key, {}).get(largest)
            ratio = {name: "n/a" if floor is None or series.get(key, {}).get(largest) is None
                     else f"{series[key][largest] / floor:.3f}" for name, series in (("t", times), ("m", models))}
            table.write(f"| {key[0]} | {key[1]} | {cell(times, key, largest, 4)} | {cell(models, key, largest, 4)} | "
                        f"{cell(floors, key, largest, 4)} | {ratio['t']} | {ratio['m']} |\n")


def plot_model(path, times, models):
    """Measured (solid) and predicted (dashed) time against nodes, for the algorithms the model
    covers, dense SLIC and the baselines plus SLIC encoded."""
    chosen = {"slic", "slic+rle", "direct-send", "binary-swap"}
    series = {}
    for key, per in times.items():
        if key[0] in chosen and key in models:
            series[(key[0] + " measured", key[1])] = per
            series[(key[0] + " model", key[1])] = models[key]
    plot(path, series, "frame time (s)", "Measured against the alpha-beta model of the paper's cluster",
         styles=lambda name: model_style(name, sorted(chosen)))


def model_style(name, algorithms):
    """One colour per algorithm; the model's line dashed."""
    algorithm, kind = name.rsplit(" ", 1)
    style = {"color": f"C{algorithms.index(algorithm)}"}
    return dict(style, linestyle="--", marker="x") if kind == "model" else style


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/paper")
