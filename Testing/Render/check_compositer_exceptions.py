#!/usr/bin/python3
"""std::bad_alloc inside the VTK compositers, under mpiexec: on every rank, and on one.

A soft address-space limit (RLIMIT_AS) a few MiB above what the process maps makes the call's
next image-sized allocation throw std::bad_alloc, as on a rank short of memory; the limit is
lifted as soon as the call returns. Two provocations, both before any message is posted:
- every rank, direct send's working image (after the agreement): the exception must stop at the
  compositer's boundary (CompositeBuffer's catch);
- the last rank alone, the RGBA copy of its RGB pBuf (before the agreement): that rank must report
  it in the agreement. It threw instead, and the other ranks waited in the agreement for its next
  frame, which they then composited as this one.
Either way CompositeBuffer must return normally to Python, the error observer must see the error,
GetLastError must hold the same text on every rank with status FAILED, the host's pBuf must be the
error checkerboard and the other ranks' pBuf untouched. The same compositer's next frame, with the
limit lifted, must be the nearest-depth merge numpy computes from every rank's image. A rank left
waiting fails the test after HANG_SECONDS instead of hanging it.
"""
import os
import sys

# glibc must not serve an allocation the limit refuses some other way: it retries a failed one in
# another thread's arena, whose 64 MiB of address space is reserved already (now and then an MPI
# thread had made one, and the provoked allocation passed, so that the rank threw later, alone,
# after the agreement), and serves large ones from freed heap memory. One arena, and allocations
# of a MiB or more mapped afresh, from the start: set before anything allocates, hence the exec.
MALLOC = {"MALLOC_ARENA_MAX": "1", "MALLOC_MMAP_THRESHOLD_": str(1 << 20), "MALLOC_TRIM_THRESHOLD_": str(1 << 20)}
if any(os.environ.get(name) != value for name, value in MALLOC.items()):
    os.environ.update(MALLOC)
    os.execv(sys.executable, [sys.executable] + sys.argv)

import collections  # noqa: E402
import contextlib  # noqa: E402
import faulthandler  # noqa: E402
import resource  # noqa: E402

import numpy  # noqa: E402
from mpi4py import MPI  # noqa: E402

import slic  # noqa: E402
from check_compositer_errors import nearest_depth, synthetic  # noqa: E402
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray  # noqa: E402
from vtkmodules.vtkParallelMPI import vtkMPIController  # noqa: E402

HEADROOM = 8 << 20  # what the limit leaves for the call's small allocations; both cases provoke 16 MB
HANG_SECONDS = 120
WARM_UP_SIZE = (37, 23)  # a first frame outside the limit makes the communicator and strategy

# host_room: bytes per pixel the limit leaves the host beyond HEADROOM; room(ranks): every limited rank.
Case = collections.namedtuple("Case", "name compositer size convert limited host_room expected room",
                              defaults=(lambda ranks: 0,))


def rgba_float(color, depth):
    return (color / 255.0).astype(numpy.float32), depth


def rgb_bytes(color, depth):
    return numpy.ascontiguousarray(color[:, :3]), depth


CASES = [
    # The host first sizes its final image (colour and depth), which this case does not provoke.
    Case("every rank, direct send's working image", slic.vtkDirectSendCompositer, (1000, 1000), rgba_float,
         lambda rank, ranks: True, 20,
         "SLIC (direct-send): invalid frame: a rank failed during the exchange (out of memory or an internal error)"
         " (first on rank 0)"),
    Case("the last rank, the RGBA copy of its RGB pBuf", slic.vtkSLICCompositer, (2000, 2000), rgb_bytes,
         lambda rank, ranks: rank == ranks - 1, 0, "a rank could not allocate the RGBA copy of its RGB pBuf"),
    # After the agreement, on one rank alone: its peers are already exchanging, so it must finish
    # the exchange without the buffers it could not have (Design.md, "A rank that fails part-way").
    # Its disc's rectangle, to which SLIC clips its footprint, is about 28% of the image: at
    # 2000x2000 its pieces alone take over 10 MB, beyond the HEADROOM the limit leaves.
    Case("the last rank but the host, SLIC's message buffers", slic.vtkSLICCompositer, (2000, 2000), rgba_float,
         lambda rank, ranks: ranks > 1 and rank == ranks - 1, 0,
         "a rank failed during the exchange (out of memory or an internal error) (first on rank"),
]


def mapped_bytes():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmSize:"))


@contextlib.contextmanager
def address_space_limit(extra):
    """Within it the process may map only extra bytes more than it does now; None: no limit."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if extra is not None:
        limit = mapped_bytes() + extra
        resource.setrlimit(resource.RLIMIT_AS, (limit if hard == resource.RLIM_INFINITY else min(limit, hard), hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def observe_errors(compositer):
    """The texts of the compositer's ErrorEvents, as they come."""
    messages = []

    @calldata_type(VTK_STRING)
    def record(caller, event, message):
        messages.append(message)

    compositer.AddObserver("ErrorEvent", record)
    return messages


def arrays(case, rank, size):
    color, depth = case.convert(*synthetic(rank, *size))
    return numpy_to_vtk(color, deep=True), numpy_to_vtk(depth, deep=True)


def composite(compositer, pbuf, zbuf):
    compositer.CompositeBuffer(pbuf, zbuf, vtkUnsignedCharArray(), vtkFloatArray())


def check_failure(case, comm, compositer, messages, before, pbuf):
    """The provoked frame's failures on this rank, and whether every rank reported the same."""
    rank = comm.Get_rank()
    label = f"rank {rank}, {case.name}"
    error = compositer.GetLastError()
    failures = []
    if case.expected not in error or compositer.GetLastFrameStatus() != compositer.FAILED:
        failures.append(f"{label}: status {compositer.GetLastFrameStatus()}, error {error!r}, not FAILED with"
                        f" {case.expected!r}")
    if not any(error and error in message for message in messages):
        failures.append(f"{label}: the error observer saw {messages}, not {error!r}")
    after = vtk_to_numpy(pbuf)
    full = 255 if after.dtype == numpy.uint8 else 1.0
    if rank == 0 and not (list(after[0][:3]) == [full, 0, full] and list(after[16][:3]) == [0, 0, 0]):
        failures.append(f"{label}: the host's pBuf is not the error checkerboard: {after[0]}, {after[16]}")
    if rank != 0 and not numpy.array_equal(before, after):
        failures.append(f"{label}: the failed call changed a non-host pBuf")
    reports = comm.allgather((error, compositer.GetLastFrameStatus()))
    if len(set(reports)) != 1:
        failures.append(f"{case.name}: ranks report different outcomes: {reports}")
    return failures


def check_next_frame(case, comm, compositer, pbuf, zbuf):
    """The same compositer's frame with memory again: rank 0 must hold the nearest-depth merge."""
    rank, ranks = comm.Get_rank(), comm.Get_size()
    if compositer.GetLastFrameStatus() != compositer.COMPOSITED or compositer.GetLastError():
        return [f"rank {rank}, {case.name}, next frame: status {compositer.GetLastFrameStatus()},"
                f" error {compositer.GetLastError()!r}"]
    if rank != 0:
        return []
    color, depth = nearest_depth([case.convert(*synthetic(r, *case.size)) for r in range(ranks)])
    if not (numpy.array_equal(vtk_to_numpy(pbuf), color) and numpy.array_equal(vtk_to_numpy(zbuf), depth)):
        return [f"{case.name}, next frame: rank 0's image is not the nearest-depth merge"]
    return []


@contextlib.contextmanager
def watchdog():
    """A rank left waiting in here fails the test after HANG_SECONDS instead of hanging it."""
    faulthandler.dump_traceback_later(HANG_SECONDS, exit=True)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


def check_case(case, comm, controller):
    rank, ranks = comm.Get_rank(), comm.Get_size()
    compositer = case.compositer()
    compositer.SetController(controller)
    messages = observe_errors(compositer)
    composite(compositer, *arrays(case, rank, WARM_UP_SIZE))
    pbuf, zbuf = arrays(case, rank, case.size)
    before = vtk_to_numpy(pbuf).copy()
    pixels = case.size[0] * case.size[1]
    room = HEADROOM + case.room(ranks) * pixels + (case.host_room * pixels if rank == 0 else 0)
    comm.Barrier()
    with watchdog():
        with address_space_limit(room if case.limited(rank, ranks) else None):
            composite(compositer, pbuf, zbuf)
        failures = check_failure(case, comm, compositer, messages, before, pbuf)
        pbuf, zbuf = arrays(case, rank, case.size)
        composite(compositer, pbuf, zbuf)
    return failures + check_next_frame(case, comm, compositer, pbuf, zbuf)


def main():
    comm = MPI.COMM_WORLD
    controller = vtkMPIController()
    controller.Initialize()  # not the global controller: each compositer is given it
    failures = []
    for case in CASES:
        if any(case.limited(rank, comm.Get_size()) for rank in range(comm.Get_size())):
            failures += check_case(case, comm, controller)
    failures = [f for part in comm.allgather(failures) for f in part]
    if comm.Get_rank() == 0:
        for failure in failures:
            print("check_compositer_exceptions: error: " + failure, file=sys.stderr)
        if not failures:
            print(f"{comm.Get_size()} ranks: std::bad_alloc stopped at the boundary and agreed on every rank,"
                  " next frames exact")
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
