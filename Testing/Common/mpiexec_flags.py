"""The flags mpiexec gets before the program, for the test helpers that start mpiexec themselves.

ctest passes CMake's MPIEXEC_PREFLAGS in SLIC_MPIEXEC_PREFLAGS (shell words). Run by hand, without
it, the helpers use --oversubscribe under Open MPI, which otherwise refuses more ranks than cores,
and nothing under any other MPI.
"""
import os
import shlex
import subprocess


def mpiexec_preflags(mpiexec):
    flags = os.environ.get("SLIC_MPIEXEC_PREFLAGS")
    if flags is not None:
        return shlex.split(flags)
    try:
        version = subprocess.run([mpiexec, "--version"], capture_output=True, text=True, timeout=60)
        text = version.stdout + version.stderr
    except (OSError, subprocess.SubprocessError):
        return []
    return ["--oversubscribe"] if any(name in text for name in ("Open MPI", "OpenRTE", "open-mpi")) else []
