"""SLICRenderView in client-server mode: pvserver on N ranks and a pvpython client.

    python3 check_client_server.py --ranks N --mpiexec MPIEXEC --pvserver PVSERVER \
        --pvpython PVPYTHON --plugin SLIC.so --data ct.vti --baselines DIR --out DIR

Starts pvserver under mpiexec on a free local port, runs the client (client_server_client.py)
against it, and then expects the server to exit cleanly: ParaView closes the connection when the
client process ends, and the server exits with it. Every wait is bounded; on any failure the
server's whole process group is killed, so no rank is left behind.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import threading
import time

STARTUP_SECONDS = 120
CLIENT_SECONDS = 300
SHUTDOWN_SECONDS = 60
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Common"))
from mpiexec_flags import mpiexec_preflags  # noqa: E402


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


class ServerOutput(threading.Thread):
    """Echoes the server's output, keeps its lines and notes when it accepts connections. A
    thread, because a buffered pipe defeats select()."""

    def __init__(self, server):
        super().__init__(daemon=True)
        self.server = server
        self.accepting = threading.Event()
        self.lines = []

    def run(self):
        for line in self.server.stdout:
            print("pvserver:", line.rstrip(), flush=True)
            self.lines.append(line)
            if "Accepting connection" in line:
                self.accepting.set()


def start_server(args, port, mpiexec_options=(), server_options=()):
    command = [args.mpiexec, "-n", str(args.ranks), *mpiexec_preflags(args.mpiexec), *mpiexec_options, args.pvserver,
               f"--server-port={port}", "--force-offscreen-rendering", *server_options]
    print("starting:", " ".join(command), flush=True)
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def wait_until_accepting(server, output):
    deadline = time.monotonic() + STARTUP_SECONDS
    while time.monotonic() < deadline and server.poll() is None:
        if output.accepting.wait(timeout=1.0):
            return True
    return False


def run_client(args, port):
    return run_pvpython([args.pvpython, os.path.join(HERE, "client_server_client.py"), "--port", str(port),
                         "--ranks", str(args.ranks), "--plugin", args.plugin, "--data", args.data,
                         "--baselines", args.baselines, "--out", args.out], CLIENT_SECONDS)


def run_pvpython(command, seconds):
    """The client's exit status, or None when it ran past seconds."""
    print("client:", " ".join(command), flush=True)
    try:
        return subprocess.run(command, timeout=seconds).returncode
    except subprocess.TimeoutExpired:
        print(f"FAILED: the client did not finish within {seconds} s", flush=True)
        return None


def add_self_client_arguments(parser, ranks):
    """The arguments of a script that is both the driver and, with --client, its pvpython client."""
    for name in ("plugin", "data", "out"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--mpiexec")
    parser.add_argument("--pvserver")
    parser.add_argument("--pvpython")
    parser.add_argument("--ranks", type=int, default=ranks)
    parser.add_argument("--client", action="store_true", help="(internal) run as the pvpython client")
    parser.add_argument("--port", type=int, help="(with --client) the server's port")


def run_self_client(args, port, script, extra=(), seconds=CLIENT_SECONDS):
    """Runs script under pvpython as its own client (--client) against the server on port."""
    return run_pvpython([args.pvpython, os.path.abspath(script), "--client", "--port", str(port), "--plugin",
                         args.plugin, "--data", args.data, "--out", args.out, "--ranks", str(args.ranks), *extra],
                        seconds)


def parse_self_client(doc, ranks):
    """The arguments of a self-client script whose docstring is doc."""
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    add_self_client_arguments(parser, ranks)
    return parser.parse_args()


def report(failures, what):
    """Prints the failures and the line ctest looks for; the exit status."""
    for failure in failures:
        print("FAILED:", failure, flush=True)
    print(f"{what}: " + ("all checks passed" if not failures else f"{len(failures)} failure(s)"), flush=True)
    return 1 if failures else 0


def self_client_main(args, client, drive):
    """A script that is both the driver and its own client: the client's checks under --client."""
    os.makedirs(args.out, exist_ok=True)
    if args.client:
        client(args)
        return 0
    return drive(args)


def wait_for_exit(server):
    try:
        return server.wait(timeout=SHUTDOWN_SECONDS)
    except subprocess.TimeoutExpired:
        return None


def run_with_server(args, client, mpiexec_options=(), server_options=()):
    """Starts pvserver, runs client(port) for its status once the server accepts connections, and
    expects the server to exit cleanly after it; on any failure the server's process group is
    killed. Returns the failures and the server's output lines."""
    port = free_port()
    server = start_server(args, port, mpiexec_options, server_options)
    output = ServerOutput(server)
    output.start()
    failures = []
    try:
        if not wait_until_accepting(server, output):
            failures.append(f"pvserver accepts connections on port {port} within {STARTUP_SECONDS} s")
        else:
            status = client(port)
            if status != 0:
                failures.append(f"the client's checks (status {status})")
            code = wait_for_exit(server)
            if code != 0:
                failures.append(f"pvserver exits cleanly within {SHUTDOWN_SECONDS} s of the client (status {code})")
    finally:
        if server.poll() is None:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()
        output.join(timeout=10)
    return failures, output.lines


def main():
    parser = argparse.ArgumentParser()
    for name in ("mpiexec", "pvserver", "pvpython", "plugin", "data", "baselines", "out"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--ranks", type=int, required=True)
    args = parser.parse_args()
    failures, _ = run_with_server(args, lambda port: run_client(args, port))
    for failure in failures:
        print("FAILED:", failure, flush=True)
    print("client-server: " + ("all checks passed" if not failures else f"{len(failures)} failure(s)"), flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
