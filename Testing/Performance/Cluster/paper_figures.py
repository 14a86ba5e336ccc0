#!/usr/bin/python3
"""The paper's table and figures from paper_study.sh's CSVs (matplotlib, Agg backend).

    paper_figures.py OUT

Writes OUT/table1.md (SLIC's mean time per node count and size, beside the alpha-beta model's
prediction from the run's counts and the host-link floor; cluster_model.py), OUT/model.md (every
algorithm at the largest node count: measured, model, floor and their ratios), OUT/model.png
(measured against predicted time against nodes), and the figures:
- figure7.png: time against nodes for each algorithm and size, uncompressed; figure8.png: the
  active-pixel variants; compression.png: our strategies with compression off and auto;
- figure9.png: six views at 1024x1024 and 2048x2048, SLIC's default against encoded binary swap
  and the best IceT strategy, at the largest node count that ran both sizes;
- figure10.png: schedule time against nodes;
- figure11.png and figure12.png: spans per node and in total, from the spans pass's
  spans-n*-s*.csv (120 views) when it ran;
- figure13.png: each rank's schedule, exchange, blend and collect for SLIC's default on one view
  (ranks-n*-s*.csv, 512x512 at the most nodes that ran it);
- figure14.png and figure14.md: the cross-over, the sizes at which another algorithm beats
  SLIC's default, for each node count;
- bytes.png: bytes sent against the lower bound;
- goals.md: for every node count and size, SLIC's default against the uncompressed floor (the
  active-pixel bytes into the host over the link's rate), against icet-tree and the fastest
  other algorithm, its image against uncompressed SLIC's, and the codecs auto ran its timed frames
  with (frames-n*-s*.csv, when the study wrote them); then 32 nodes' time over 4 nodes'.

SLIC's default here is the compositers' and the SLIC views': dense spans with their background
ends trimmed, footprints clipped to what each rank drew, the host-aware rule and compression auto
(slic+trim+clip+auto). Figures 7 and 8 and the compression figure are of the paper's forms,
untrimmed and unclipped, with SLIC's default beside them in the compression figure. Labels are
slic-bench's: the algorithm, then +rle or +trim, then +clip, then the codec.
"""
import collections
import csv
import glob
import os
import re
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


SLIC_DEFAULT = "slic+trim+clip+auto"


def papers_form(name):
    """The paper's algorithms as it states them: SLIC neither trimmed nor clipped."""
    return "+trim" not in name and "+clip" not in name


def label(row):
    codec = row.get("compression", "off")
    encoding = "+rle" if row["rle"] == "1" else "+trim" if row.get("trim") == "1" else ""
    clip = "+clip" if row.get("clip_drawn") == "1" else ""
    return row["algorithm"] + encoding + clip + ("" if codec in ("off", "") else "+" + codec)


def ours(name):
    """Our strategies (the codecs apply to them); IceT's run once, uncompressed."""
    return not name.startswith("icet-")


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
    uncompressed = {k: v for k, v in times.items() if "+auto" not in k[0] and papers_form(k[0])}
    plot(os.path.join(out, "figure7.png"), {k: v for k, v in uncompressed.items() if "+rle" not in k[0]},
         "frame time (s)", "Figure 7: compositing time, dense")
    plot(os.path.join(out, "figure8.png"), {k: v for k, v in uncompressed.items() if "+rle" in k[0] or k[0] == "slic"},
         "frame time (s)", "Figure 8: active-pixel variants")
    plot_compression(os.path.join(out, "compression.png"), times)
    plot_views(os.path.join(out, "figure9.png"), rows)
    plot_rank_phases(out)
    write_crossover(out, times)
    write_goals(os.path.join(out, "goals.md"), rows, times, default_codecs(out))
    policy = "host-aware" if any(r["policy"] == "host-aware" for r in rows) else "paper"  # one, if both ran
    slic = [r for r in rows if r["algorithm"] == "slic" and r["rle"] == "0" and r["policy"] == policy
            and papers_form(label(r))]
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


def plot_compression(path, times):
    """Our strategies in the paper's forms and SLIC's default, with compression off (solid) and auto
    (dashed), beside IceT's fastest."""
    def shown(name):
        return ours(name) and (papers_form(name) or name.replace("+auto", "") == SLIC_DEFAULT.replace("+auto", ""))

    algorithms = sorted({name.replace("+auto", "") for name, _ in times if shown(name)})
    series = {key: per for key, per in times.items() if shown(key[0])}
    for size in {s for _, s in times}:
        fastest = fastest_icet(times, size)
        if fastest:
            series[(fastest + " (fastest IceT)", size)] = times[(fastest, size)]

    def style(name):
        if name.endswith("(fastest IceT)"):
            return {"color": "black", "linestyle": ":"}
        base = name.replace("+auto", "")
        return {"color": f"C{algorithms.index(base) % 10}", "linestyle": "--" if "+auto" in name else "-"}

    plot(path, series, "frame time (s)", "Compression off (solid) and auto (dashed)", styles=style)


def fastest_icet(times, size):
    """The IceT strategy with the least mean time over the node counts of size, or None."""
    candidates = {name: per for (name, s), per in times.items() if s == size and not ours(name)}
    return min(candidates, key=lambda n: sum(candidates[n].values()) / len(candidates[n])) if candidates else None


def plot_views(path, rows, views=6):
    """Figure 9: the cost of each of the first six views at 1024x1024 and 2048x2048 (those of
    them that ran), SLIC's default against encoded binary swap and the best IceT strategy (least
    mean over these views), at the largest node count that ran every one of those sizes."""
    sizes = [s for s in (1024, 2048) if any(int(r["width"]) == s for r in rows)]
    counts = [n for n in {int(r["ranks"]) for r in rows}
              if all(any(int(r["ranks"]) == n and int(r["width"]) == s for r in rows) for s in sizes)]
    if not sizes or not counts:
        print("[paper] figure9.png not drawn: no 1024x1024 or 2048x2048 run")
        return
    nodes = max(counts)
    figure, axes = plt.subplots(1, len(sizes), figsize=(6 * len(sizes), 4), squeeze=False)
    for axis, size in zip(axes[0], sizes):
        point = [r for r in rows if int(r["ranks"]) == nodes and int(r["width"]) == size and int(r["view"]) < views]
        per_view = collections.defaultdict(dict)
        for row in point:
            per_view[label(row)][int(row["view"])] = float(row["time_s"])
        icet = [n for n in per_view if not ours(n)]
        best = min(icet, key=lambda n: sum(per_view[n].values())) if icet else None
        shown = [n for n in (SLIC_DEFAULT, "binary-swap+rle", best) if n in per_view]
        seen = sorted(set.intersection(*(set(per_view[n]) for n in shown))) if shown else []
        width = 0.8 / max(1, len(shown))
        for i, name in enumerate(shown):
            axis.bar([v + i * width for v in range(len(seen))], [per_view[name][v] for v in seen], width,
                     label=name + (" (best IceT)" if name == best else ""))
        axis.set_xticks([v + width * (len(shown) - 1) / 2 for v in range(len(seen))], [f"view {v}" for v in seen])
        axis.set_title(f"{size}x{size}, {nodes} nodes")
        axis.set_ylabel("frame time (s)")
        axis.grid(True, axis="y", alpha=0.3)
        axis.legend(fontsize=7)
    figure.suptitle("Figure 9: compositing cost of six views")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_rank_phases(out, size=512, name=SLIC_DEFAULT, view=0):
    """Figure 13: each rank's phases for one view at size, at the most nodes that ran it."""
    rows = [r for r in read_csvs(out, f"ranks-n*-s{size}.csv") if r["algorithm"] == name and int(r["view"]) == view]
    if not rows:
        print(f"[paper] figure13.png not drawn: no {name} rows at {size}x{size} in ranks-n*-s{size}.csv")
        return
    nodes = max(int(r["ranks"]) for r in rows)
    rows = sorted((r for r in rows if int(r["ranks"]) == nodes), key=lambda r: int(r["rank"]))
    figure, axis = plt.subplots(figsize=(max(7, 0.3 * nodes), 4))
    bottom = [0.0] * len(rows)
    for phase in ("validate", "schedule", "exchange", "blend", "collect"):
        values = [1e3 * float(r[phase + "_s"]) for r in rows]
        axis.bar([int(r["rank"]) for r in rows], values, bottom=bottom, label=phase)
        bottom = [b + v for b, v in zip(bottom, values)]
    axis.set_xlabel("rank (0 is the host)")
    axis.set_ylabel("time (ms), median over frames")
    axis.set_title(f"Figure 13: {name}, {nodes} nodes, {size}x{size}, view {view}")
    axis.legend(fontsize=7)
    axis.grid(True, axis="y", alpha=0.3)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "figure13.png"), dpi=110)
    plt.close(figure)


def crossover(times, nodes, sizes):
    """For one node count: {size: (fastest other algorithm, its time / SLIC default's)} at the
    sizes where another algorithm beat SLIC's default, and the sizes where SLIC's default ran."""
    beaten, ran = {}, []
    for size in sizes:
        slic = times.get((SLIC_DEFAULT, size), {}).get(nodes)
        if slic is None:
            continue
        ran.append(size)
        others = {name: per[nodes] for (name, s), per in times.items()
                  if s == size and nodes in per and not name.startswith("slic")}
        if others:
            fastest = min(others, key=others.get)
            if others[fastest] < slic:
                beaten[size] = (fastest, others[fastest] / slic)
    return beaten, ran


def write_crossover(out, times):
    """Figure 14: for each node count, the largest size at which another algorithm (our baselines
    in every variant, or any IceT strategy) beat SLIC's default; the paper's line lay between
    300x300 and 500x500. The table lists each beaten point."""
    sizes = sorted({s for name, s in times if name == SLIC_DEFAULT})
    nodes = sorted({n for (name, _), per in times.items() if name == SLIC_DEFAULT for n in per})
    if not sizes:
        print(f"[paper] figure14.png not drawn: no {SLIC_DEFAULT} rows")
        return
    lines, line = [], {}
    for n in nodes:
        beaten, ran = crossover(times, n, sizes)
        line[n] = max(beaten) if beaten else None
        for size in ran:
            fastest, ratio = beaten.get(size, ("none", None))
            lines.append(f"| {n} | {size}x{size} | {fastest} | {'' if ratio is None else f'{ratio:.3f}'} |")
    with open(os.path.join(out, "figure14.md"), "w") as table:
        table.write(f"Every point {SLIC_DEFAULT} ran; where another algorithm beat it, the fastest of those,"
                    f" with its time over {SLIC_DEFAULT}'s\n\n")
        table.write("| nodes | size | fastest other, where it beat SLIC | its time / SLIC's |\n| --- | --- | --- | --- |\n")
        table.write("\n".join(lines) + "\n")
    figure, axis = plt.subplots(figsize=(7, 4))
    beaten_nodes = [n for n in nodes if line[n] is not None]
    axis.plot(beaten_nodes, [line[n] for n in beaten_nodes], "o-", color="C3",
              label="largest size where another algorithm is faster")
    clear = [n for n in nodes if line[n] is None]
    axis.plot(clear, [min(sizes)] * len(clear), "s", color="C2", label=f"{SLIC_DEFAULT} fastest at every size")
    axis.set_xscale("log", base=2)
    axis.set_yscale("log", base=2)
    axis.set_yticks(sizes, [f"{s}x{s}" for s in sizes])
    axis.set_xlabel("nodes")
    axis.set_ylabel("image size")
    axis.set_title(f"Figure 14: the cross-over line,\n{SLIC_DEFAULT} against every other algorithm")
    axis.grid(True, alpha=0.3)
    axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "figure14.png"), dpi=110)
    plt.close(figure)


def uncompressed_floor(row):
    """The active-pixel bytes into the host over the link's rate: the floor without a codec."""
    return int(row["host_lower_bound_bytes"]) / cluster_model.PAPER_CLUSTER.beta


def default_codecs(out):
    """(nodes, size) -> how many of SLIC's default's timed frames ran each codec (frames-n*-s*.csv)."""
    counts = collections.defaultdict(collections.Counter)
    for path in glob.glob(os.path.join(out, "frames-n*-s*.csv")):
        n, size = re.fullmatch(r"frames-n(\d+)-s(\d+)\.csv", os.path.basename(path)).groups()
        with open(path) as stream:
            for row in csv.DictReader(stream):
                if row["algorithm"] == SLIC_DEFAULT and int(row["frame"]) > 0 and row.get("codec"):
                    counts[(int(n), int(size))][row["codec"]] += 1
    return counts


def write_goals(path, rows, times, codecs):
    """SLIC's default at every point: x the uncompressed floor, against icet-tree and the fastest
    other algorithm, the views whose image equals uncompressed dense SLIC's (checksums), and
    auto's codecs over the timed frames."""
    by = collections.defaultdict(dict)  # (nodes, size) -> label -> {view: row}
    for row in rows:
        by[(int(row["ranks"]), int(row["width"]))].setdefault(label(row), {})[int(row["view"])] = row
    with open(path, "w") as table:
        table.write(f"| nodes | size | {SLIC_DEFAULT} (s) | x floor | floor (s) | icet-tree (s) | vs icet-tree |"
                    " fastest other (s) | vs it | image = slic's, views | codecs, timed frames |\n")
        table.write("|" + " --- |" * 11 + "\n")
        for (n, size), labels in sorted(by.items()):
            default, dense = labels.get(SLIC_DEFAULT), labels.get("slic")
            if not default:
                continue
            time = times[(SLIC_DEFAULT, size)][n]
            floor = sum(uncompressed_floor(r) for r in default.values()) / len(default)
            icet = times.get(("icet-tree", size), {}).get(n)
            others = {name: times[(name, size)][n] for name in labels if not name.startswith("slic")}
            fastest = min(others, key=others.get) if others else None
            same = sum(1 for v, r in default.items() if dense and v in dense
                       and r["result_checksum"] == dense[v]["result_checksum"])
            table.write(f"| {n} | {size}x{size} | {time:.4f} | {time / floor:.3f} | {floor:.4f} | "
                        + (f"{icet:.4f} | {icet / time:.2f}x | " if icet else "n/a | | ")
                        + (f"{others[fastest]:.4f} ({fastest}) | {others[fastest] / time:.2f}x | " if fastest else "n/a | | ")
                        + f"{same} of {len(default)} | "
                        + (", ".join(f"{c} {k}" for c, k in codecs[(n, size)].most_common()) or "n/a") + " |\n")
        for size in sorted({s for name, s in times if name == SLIC_DEFAULT}):
            per = times[(SLIC_DEFAULT, size)]
            if 4 in per and 32 in per:
                table.write(f"\n{size}x{size}: 32 nodes take {per[32] / per[4]:.2f}x the time of 4 nodes.\n")


def model_style(name, algorithms):
    """One colour per algorithm; the model's line dashed."""
    algorithm, kind = name.rsplit(" ", 1)
    style = {"color": f"C{algorithms.index(algorithm)}"}
    return dict(style, linestyle="--", marker="x") if kind == "model" else style


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/paper")
