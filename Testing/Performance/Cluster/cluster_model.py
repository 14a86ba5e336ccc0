#!/usr/bin/python3
"""An alpha-beta model of the SLIC paper's cluster (64 nodes on switched 100BaseT Ethernet).

It predicts a compositing frame's time from the counts slic-bench records for it (its CSV
columns), along the most loaded rank's critical path:

    T = ALPHA * max(messages_max_rank, messages_received_max_rank)
      + max(bytes_sent_max_rank, bytes_received_max_rank) / BETA
      + blended_pixels_max_rank / BLEND_RATE

A switched full-duplex link carries a rank's outgoing and incoming bytes at the same time, so the
larger direction is the one that counts; each message costs a fixed ALPHA of latency and software
overhead; blending follows the exchange. Each term takes its maximum over ranks on its own (the
CSV holds maxima, not every rank's counts), so T bounds the slowest rank's sum from above and
equals it when one rank is the most loaded in every term (SLIC's host, most often).

With a codec (Codec: SLIC's --compression lz4 or zstd) the counts are the payload's: a message's
wire bytes are its payload bytes times the codec's measured ratio, and each rank pays codec time
for what it compresses and decompresses at the codec's measured throughput:

    T = ALPHA * messages + ratio * max(sent, received) / BETA
      + (sent + received) / codec_rate + blended / BLEND_RATE

Without counts measured at a node count (256 and 1024 nodes: more ranks than any run here),
predict_nodes() derives them from a Scene, measured at 8 and 64 nodes, for dense SLIC and IceT's
strategies (IceT run-length encodes active pixels, which its terms include; it has no general
codec). `cluster_model.py --nodes 64,256,1024 --sizes 1024,2048 --compression off,lz4,zstd`
prints that table. Documentation/Benchmarks.md ("The alpha-beta model") says where each
constant comes from.
"""
import argparse
import math
import sys
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Cluster:
    alpha: float       # seconds per message
    beta: float        # bytes per second per link, each direction
    blend_rate: float  # pixels blended per second by one node


# 100BaseT as the emulated cluster measured it (an MPI gather into one node, Benchmarks.md), a
# message cost typical of MPI over TCP on Fast Ethernet, and a 2003 CPU's RGBA8 "over" rate.
PAPER_CLUSTER = Cluster(alpha=100e-6, beta=11.9e6, blend_rate=25e6)


@dataclass(frozen=True)
class Counts:
    messages_sent: int     # the most any rank sent
    messages_received: int
    bytes_sent: int
    bytes_received: int
    blended_pixels: int


def counts_of(row):
    """The model's counts from one slic-bench CSV row; None where they are not known (IceT's rows,
    whose messages, bytes received and blends slic-bench cannot see)."""
    columns = ("messages_max_rank", "messages_received_max_rank", "bytes_sent_max_rank",
               "bytes_received_max_rank", "blended_pixels_max_rank")
    if any(row.get(column, "") == "" for column in columns):
        return None
    return Counts(*(int(row[column]) for column in columns))


@dataclass(frozen=True)
class Codec:
    name: str
    ratio: float  # wire bytes per payload byte
    rate: float   # payload bytes per second one rank compresses or decompresses (math.inf: free)


NO_CODEC = Codec("off", 1.0, math.inf)

# Measured: dense SLIC, the CT at 1024x1024 RGBA8, 8 emulated 100 Mbit/s nodes, 5 views (the run of
# Benchmarks.md, "Message compression"). ratio = bytes_sent_total / payload_bytes_sent_total over
# the views; rate = (bytes_sent_max_rank + bytes_received_max_rank of the uncompressed run, view by
# view) / codec_s_max_rank, summed over the views: the busiest rank's payload through the codec as
# the model counts it, so the model gives that run's codec time back. 8 ranks shared 2 cores there.
CODECS = {
    "off": NO_CODEC,
    "lz4": Codec("lz4", ratio=0.4230, rate=380.8e6),
    "zstd": Codec("zstd", ratio=0.3666, rate=263.5e6),
}


def predict(counts, cluster=PAPER_CLUSTER, codec=NO_CODEC):
    """Seconds per frame on cluster for these counts (the payload's, with a codec)."""
    wire = max(counts.bytes_sent, counts.bytes_received) * codec.ratio
    codec_s = 0.0 if codec.rate == math.inf else (counts.bytes_sent + counts.bytes_received) / codec.rate
    return (cluster.alpha * max(counts.messages_sent, counts.messages_received)
            + wire / cluster.beta
            + counts.blended_pixels / cluster.blend_rate
            + codec_s)


def host_link_floor(row, cluster=PAPER_CLUSTER):
    """The time the host's link needs for the bytes that entered the host: no frame is faster.
    None where the bytes into the host are not known."""
    into_host = row.get("bytes_into_host", "")
    return None if into_host == "" else int(into_host) / cluster.beta


def codec_of(row):
    """The codec of the frame a CSV row's counts come from: its compression option, or under auto
    the codec that frame used (the codec column); "" where an older CSV does not say."""
    option = row.get("compression", "") or "off"
    return row.get("codec", "") if option == "auto" else option


def predict_row(row, cluster=PAPER_CLUSTER, codecs=CODECS):
    """The prediction for one CSV row. A compressed row's byte columns are wire bytes: the model
    takes its own ratio (bytes_sent_total / payload_bytes_sent_total) to recover the payload and
    the codec's measured rate for the codec time. An auto row is predicted for the codec its
    reported frame used; None where the CSV does not say which."""
    counts = counts_of(row)
    name = codec_of(row)
    if counts is None or name not in codecs:
        return None
    if name == "off":
        return predict(counts, cluster)
    ratio = int(row["bytes_sent_total"]) / int(row["payload_bytes_sent_total"])
    payload = replace(counts, bytes_sent=counts.bytes_sent / ratio, bytes_received=counts.bytes_received / ratio)
    return predict(payload, cluster, Codec(name, ratio, codecs[name].rate))


@dataclass(frozen=True)
class Scene:
    """What the node-count model needs of a scene at one image size (RGBA8, 4 bytes a pixel)."""
    pixels: int               # W * H
    host_pixels: float        # dense SLIC's pixels into the host at 64 nodes
    sent_pixels_8: float      # dense SLIC's bytes_sent_max_rank / 4 at 8 nodes
    blended_pixels_8: float   # dense SLIC's blended_pixels_max_rank at 8 nodes
    active_pixels: float      # the whole volume's active (non-empty) pixels, as IceT's sparse images hold them
    bytes_per_pixel: int = 4

    def at_side(self, side):
        """The same scene at side x side: every pixel count scales with the image's area."""
        f = side * side / self.pixels
        return Scene(side * side, self.host_pixels * f, self.sent_pixels_8 * f, self.blended_pixels_8 * f,
                     self.active_pixels * f, self.bytes_per_pixel)


# The CT at 1024x1024 (Benchmarks.md). host_pixels: dense SLIC's bytes into the host at 64 nodes,
# 12 views (its floor 0.3282 s / 2.144 = 0.1531 s at 11.9 MB/s: 1,821,700 B); 2048x2048 at 32
# nodes measured 7,232,141 B, 0.99 of four times that. sent and blended: the compression run's
# means at 8 nodes (622,805 B, 103,682 pixels). active_pixels: icet-tree's bytes_sent_total at 8
# nodes, 2,459,305 B, is 2.42 (the tree's rounds, below) x active_pixels x 4 B.
CT_1024 = Scene(pixels=1024 * 1024, host_pixels=1821700 / 4, sent_pixels_8=622805 / 4, blended_pixels_8=103682,
                active_pixels=2459305 / 4 / (1 + 2 * 4 ** (-2 / 3) + 4 * 8 ** (-2 / 3)))

ICET_RADIX_K = 8  # ICET_MAGIC_K's default


def covered(scene, blocks, nodes):
    """Active pixels of the composite of `blocks` of the volume's `nodes` k-d blocks: a block of a
    fraction x of the volume projects onto x^(2/3) of its area."""
    return scene.active_pixels * min(1.0, blocks / nodes) ** (2 / 3)


def slic_counts(scene, nodes):
    """Dense SLIC's payload counts at `nodes`: the host receives every non-host rank's pieces and
    results (2(N - 1) messages, 14 measured at 8) and the footprint union less its own 1/N share
    (host_pixels is the union less 1/64); a non-host rank sends N messages (8 at 8) and, like its
    blends, its footprint's share, N^(-2/3) of the volume's."""
    shrink = (8 / nodes) ** (2 / 3)
    into_host = scene.host_pixels * (1 - 1 / nodes) / (1 - 1 / 64)
    return Counts(messages_sent=nodes, messages_received=2 * (nodes - 1),
                  bytes_sent=scene.sent_pixels_8 * shrink * scene.bytes_per_pixel,
                  bytes_received=into_host * scene.bytes_per_pixel,
                  blended_pixels=scene.blended_pixels_8 * shrink)


def icet_tree(scene, nodes, cluster):
    """IceT's tree: in round j of log2 N the root receives and blends the sparse composite of its
    partner's 2^(j-1) blocks, one after another."""
    rounds = round(math.log2(nodes))
    pixels = sum(covered(scene, 2 ** j, nodes) for j in range(rounds))
    return cluster.alpha * rounds + pixels * scene.bytes_per_pixel / cluster.beta + pixels / cluster.blend_rate


def icet_exchange_then_collect(scene, nodes, cluster, factors):
    """IceT's binary swap (factors 2, 2, ...) or radix-k: each round a rank sends (k - 1) / k of
    its sparse piece to k - 1 partners and receives and blends as much (active pixels spread evenly
    over the image); then the display rank gathers the N - 1 other final pieces dense, which is
    what makes IceT's times at 2 to 64 nodes (a 4 MiB image in about 0.35 s at 16 and 32)."""
    seconds, blocks = 0.0, 1
    for k in factors:
        piece = covered(scene, blocks, nodes) / blocks
        moved = piece * (k - 1) / k
        seconds += cluster.alpha * (k - 1) + moved * scene.bytes_per_pixel / cluster.beta + moved / cluster.blend_rate
        blocks *= k
    collected = scene.pixels * (nodes - 1) / nodes * scene.bytes_per_pixel
    return seconds + cluster.alpha * (nodes - 1) + collected / cluster.beta


def radix_factors(nodes, k=ICET_RADIX_K):
    factors = []
    while nodes > 1:
        factor = k if nodes % k == 0 else nodes
        factors.append(factor)
        nodes //= factor
    return factors


def predict_nodes(algorithm, nodes, scene=CT_1024, cluster=PAPER_CLUSTER, codec=NO_CODEC):
    """Seconds per frame at `nodes` (a power of two) from the scene's measured figures. Only SLIC
    takes a codec: IceT run-length encodes active pixels, which its bytes already are."""
    if algorithm == "slic":
        if nodes < 16:
            raise ValueError("SLIC's node-count counts hold from 16 nodes (the host's share, the senders' bytes)")
        return predict(slic_counts(scene, nodes), cluster, codec)
    if codec is not NO_CODEC:
        raise ValueError(f"{algorithm} has no general codec")
    if algorithm == "icet-tree":
        return icet_tree(scene, nodes, cluster)
    if algorithm == "icet-bswap":
        return icet_exchange_then_collect(scene, nodes, cluster, [2] * round(math.log2(nodes)))
    if algorithm == "icet-radixk":
        return icet_exchange_then_collect(scene, nodes, cluster, radix_factors(nodes))
    raise ValueError(f"no node-count model for {algorithm}")


ICET_STRATEGIES = ("icet-tree", "icet-radixk", "icet-bswap")


def prediction_table(nodes=(64, 256, 1024), sides=(1024, 2048), compressions=("off", "lz4", "zstd"),
                     cluster=PAPER_CLUSTER, scene=CT_1024, codecs=CODECS):
    """A Markdown table of predict_nodes: SLIC per codec, then IceT's strategies."""
    rows = [("slic" if c == "off" else f"slic+{c}", "slic", codecs[c]) for c in compressions]
    rows += [(name, name, NO_CODEC) for name in ICET_STRATEGIES]
    columns = [(n, side) for side in sides for n in nodes]
    lines = ["| algorithm | " + " | ".join(f"{n} nodes, {side}x{side} (s)" for n, side in columns) + " |",
             "| --- |" + " --- |" * len(columns)]
    for label, algorithm, codec in rows:
        cells = [f"{predict_nodes(algorithm, n, scene.at_side(side), cluster, codec):.4f}" for n, side in columns]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description="The cluster model's predictions for the CT against node count.")
    parser.add_argument("--nodes", default="64,256,1024", help="powers of two, comma-separated")
    parser.add_argument("--sizes", default="1024,2048", help="image sides, comma-separated")
    parser.add_argument("--compression", default="off,lz4,zstd", help="SLIC's codecs: off, lz4, zstd")
    parser.add_argument("--beta", type=float, default=PAPER_CLUSTER.beta, help="link bytes per second")
    parser.add_argument("--alpha", type=float, default=PAPER_CLUSTER.alpha, help="seconds per message")
    args = parser.parse_args(argv)
    split = lambda text: [item for item in text.split(",") if item]  # noqa: E731
    nodes = [int(n) for n in split(args.nodes)]
    if any(n < 2 or n & (n - 1) for n in nodes):
        parser.error("--nodes takes powers of two")
    unknown = [c for c in split(args.compression) if c not in CODECS]
    if unknown:
        parser.error(f"unknown codec {unknown[0]} (off, lz4, zstd)")
    cluster = replace(PAPER_CLUSTER, alpha=args.alpha, beta=args.beta)
    sys.stdout.write(f"{cluster}\n\n" + prediction_table(nodes, [int(s) for s in split(args.sizes)],
                                                         split(args.compression), cluster))


if __name__ == "__main__":
    main()
