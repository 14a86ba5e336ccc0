"""One pvserver rank killed while a pvpython client renders: nothing may hang.

    python3 check_server_rank_killed.py --ranks 4 --mpiexec MPIEXEC --pvserver PVSERVER \
        --pvpython PVPYTHON --plugin SLIC.so --data ct.vti [--limit 30]

Starts pvserver under mpiexec (as check_client_server.py does) and a client that renders the CT
in SLICRenderView in a loop (server_killed_client.py). After the client's third render, one
non-root pvserver rank is killed with SIGKILL. Within LIMIT seconds the client must be gone (its
render raised, or it reported the lost connection and exited) and so must every pvserver rank.
"""
import argparse
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_client_server import HERE, ServerOutput, free_port, start_server, wait_until_accepting  # noqa: E402


def session_processes(session, name):
    found = subprocess.run(["pgrep", "-s", str(session), "-x", name], capture_output=True, text=True)
    return sorted(int(pid) for pid in found.stdout.split())


def start_client(args, port):
    command = [args.pvpython, os.path.join(HERE, "server_killed_client.py"), "--port", str(port),
               "--plugin", args.plugin, "--data", args.data]
    print("client:", " ".join(command), flush=True)
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def wait_for_render(client, count, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        line = client.stdout.readline()
        if not line:
            return False
        print("client:", line.rstrip(), flush=True)
        if line.startswith(f"render {count} "):
            return True
    return False


def outcome(args, server, client, killed):
    """Waits up to the limit for the client and every rank to be gone; returns the failures."""
    failures = []
    try:
        rest, _ = client.communicate(timeout=max(1.0, args.limit - (time.monotonic() - killed)))
        for line in rest.splitlines()[-8:]:
            print("client:", line, flush=True)
        print(f"the client exited with status {client.returncode} {time.monotonic() - killed:.1f} s after the kill")
    except subprocess.TimeoutExpired:
        failures.append(f"the client is still running {args.limit:.0f} s after the kill: it hangs")
    while session_processes(server.pid, "pvserver") and time.monotonic() - killed < args.limit:
        time.sleep(0.2)
    left = session_processes(server.pid, "pvserver")
    if left:
        failures.append(f"pvserver ranks {left} outlived the kill by {args.limit:.0f} s")
    return failures


def main():
    parser = argparse.ArgumentParser()
    for name in ("mpiexec", "pvserver", "pvpython", "plugin", "data"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--ranks", type=int, default=4)
    parser.add_argument("--limit", type=float, default=30.0)
    args = parser.parse_args()
    port = free_port()
    server = start_server(args, port)
    output = ServerOutput(server)
    output.start()
    client = None
    failures = []
    try:
        if not wait_until_accepting(server, output):
            failures.append("pvserver never accepted a connection")
            return 1
        client = start_client(args, port)
        if not wait_for_render(client, 3, 300):
            failures.append("the client never finished its third render")
            return 1
        ranks = session_processes(server.pid, "pvserver")
        victim = ranks[-1]
        os.kill(victim, signal.SIGKILL)
        print(f"killed pvserver process {victim} of {ranks}", flush=True)
        failures += outcome(args, server, client, time.monotonic())
    finally:
        for process in (client, server):
            if process is not None and process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
        output.join(timeout=10)
        for failure in failures:
            print("FAILED:", failure, flush=True)
        print("server rank killed: " + ("all checks passed" if not failures else f"{len(failures)} failure(s)"),
              flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
