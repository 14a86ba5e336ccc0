#!/usr/bin/python3
"""A rank killed in the middle of a long run: the job must end, everywhere, with a failure.

    check_rank_killed.py --mpiexec MPIEXEC --soak slic-soak [--ranks 4] [--limit 20]

Starts `mpiexec -n RANKS slic-soak --frames 10000` in a session of its own, waits until rank 0
reports frame 1000 (so the ranks are deep in the exchanges), kills one slic-soak process with
SIGKILL, and requires that mpiexec exits with a non-zero status and that no slic-soak process of
the session is left, both within LIMIT seconds. A hang is the failure this guards against: the
survivors blocked in a receive or a collective that the dead rank will never join.
"""
import argparse
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Common"))
from mpiexec_flags import mpiexec_preflags  # noqa: E402


def session_processes(session, name):
    """Pids of the processes called name in the session."""
    found = subprocess.run(["pgrep", "-s", str(session), "-x", name], capture_output=True, text=True)
    return [int(pid) for pid in found.stdout.split()]


def wait_for_line(process, text, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        line = process.stdout.readline()
        if not line:
            return False
        if text in line:
            return True
    return False


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--mpiexec", required=True)
    parser.add_argument("--soak", required=True)
    parser.add_argument("--ranks", type=int, default=4)
    parser.add_argument("--limit", type=float, default=20.0)
    args = parser.parse_args()
    command = [args.mpiexec, "-n", str(args.ranks), *mpiexec_preflags(args.mpiexec), args.soak,
               "--frames", "10000", "--size", "256"]
    job = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        if not wait_for_line(job, "frame 1000/", 300):
            print("check_rank_killed: error: the run never reached frame 1000", file=sys.stderr)
            return 1
        ranks = session_processes(job.pid, os.path.basename(args.soak))
        if len(ranks) != args.ranks:
            print(f"check_rank_killed: error: found {len(ranks)} slic-soak processes, not {args.ranks}", file=sys.stderr)
            return 1
        victim = ranks[len(ranks) // 2]
        os.kill(victim, signal.SIGKILL)
        killed = time.monotonic()
        try:
            job.communicate(timeout=args.limit)
        except subprocess.TimeoutExpired:
            print(f"check_rank_killed: error: mpiexec still running {args.limit:.0f} s after the kill", file=sys.stderr)
            return 1
        ended = time.monotonic() - killed
        left = session_processes(job.pid, os.path.basename(args.soak))
        while left and time.monotonic() - killed < args.limit:
            time.sleep(0.2)
            left = session_processes(job.pid, os.path.basename(args.soak))
        if left:
            print(f"check_rank_killed: error: slic-soak processes {left} outlived mpiexec", file=sys.stderr)
            return 1
        if job.returncode == 0:
            print("check_rank_killed: error: mpiexec reported success after a rank was killed", file=sys.stderr)
            return 1
        print(f"rank process {victim} killed at frame 1000: mpiexec exited with status {job.returncode} "
              f"after {ended:.1f} s, no rank left")
        return 0
    finally:
        if job.poll() is None:
            os.killpg(job.pid, signal.SIGKILL)
            job.wait()


if __name__ == "__main__":
    sys.exit(main())
