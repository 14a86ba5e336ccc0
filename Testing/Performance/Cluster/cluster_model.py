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
Documentation/Benchmarks.md ("The alpha-beta model") says where each constant comes from.
"""
from dataclasses import dataclass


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


def predict(counts, cluster=PAPER_CLUSTER):
    """Seconds per frame on cluster for these counts."""
    return (cluster.alpha * max(counts.messages_sent, counts.messages_received)
            + max(counts.bytes_sent, counts.bytes_received) / cluster.beta
            + counts.blended_pixels / cluster.blend_rate)


def host_link_floor(row, cluster=PAPER_CLUSTER):
    """The time the host's link needs for the bytes that entered the host: no frame is faster.
    None where the bytes into the host are not known."""
    into_host = row.get("bytes_into_host", "")
    return None if into_host == "" else int(into_host) / cluster.beta


def predict_row(row, cluster=PAPER_CLUSTER):
    counts = counts_of(row)
    return None if counts is None else predict(counts, cluster)
