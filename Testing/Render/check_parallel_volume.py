#!/usr/bin/python3
"""Render regression for the VTK compositers, under mpiexec and an X server (xvfb-run -a).

Every rank renders its block of the CT volume for each view; the image is composited with each
compositer (slic, direct-send, binary-swap, radix-k). Rank 0 checks each result
  - against the baseline for this rank count and view (Data/Baseline/ct-np<N>-view<V>.png),
  - against its own serial render of the whole volume (no compositing at all), and
  - SLIC's against direct send's, pixel for pixel: direct send ships every pixel, so equality
    proves that SLIC's footprints lost nothing at the block seams.
Exit status 0 when all hold; 1 with the reasons on rank 0 otherwise. --generate writes the
baselines instead of comparing with them.
"""
import argparse
import os
import sys

from mpi4py import MPI

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Documentation", "Examples"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parallel_volume as pv  # noqa: E402
from image_difference import difference, load_png  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray  # noqa: E402

ALGORITHMS = ["slic", "direct-send", "binary-swap", "radix-k"]
# Block seams resample the volume: a few pixels differ from the serial render (measured: 0.014%
# of pixels by more than 16 levels, mean 0.18 levels, on 4 ranks at 512x512).
SERIAL_LIMITS = {"mean": 1.0, "beyond": 0.005}
# The same renderer on the same kind of machine: baselines agree to rounding.
BASELINE_LIMITS = {"mean": 0.5, "beyond": 0.002}


def as_rgb(rgba):
    return vtk_to_numpy(rgba).reshape(-1, 4)[:, :3].astype(int)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True)
    parser.add_argument("--baselines", required=True)
    parser.add_argument("--size", default="256x256")
    parser.add_argument("--views", default="0,1,2")
    parser.add_argument("--generate", action="store_true")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    comm = MPI.COMM_WORLD
    rank, ranks = comm.Get_rank(), comm.Get_size()
    problems = []
    path = os.path.join(args.data, "ct.vti")
    if not os.environ.get("DISPLAY"):
        problems.append("no X display: run under xvfb-run -a")
    if not os.path.isfile(path):
        problems.append(f"{path} is missing: ./slic build extracts it from invesalius-examples")
    problems = comm.allreduce(problems if rank == 0 else [], op=MPI.SUM)
    if problems:
        if rank == 0:
            print("check_parallel_volume: error: " + "; ".join(problems), file=sys.stderr)
        return 1

    controller = pv.start_controller()
    block = pv.BlockRenderer(path, "ct", rank, ranks, width, height)
    serial = pv.BlockRenderer(path, "ct", 0, 1, width, height) if rank == 0 else None
    compositers = {a: pv.make_compositer(a, controller, block) for a in ALGORITHMS}
    rendered, image, scratch = vtkUnsignedCharArray(), vtkUnsignedCharArray(), vtkUnsignedCharArray()
    failures = []
    for view in (int(v) for v in args.views.split(",")):
        block.render(view, rendered)
        results = {}
        for algorithm, compositer in compositers.items():
            image.DeepCopy(rendered)
            compositer.CompositeBuffer(image, None, scratch, None)
            if compositer.GetLastError():
                failures.append(f"{algorithm}: {compositer.GetLastError()}")
                continue
            results[algorithm] = as_rgb(image)
            if rank == 0:
                print(f"view {view}, {algorithm}: {compositer.GetBytesSentTotal()} bytes sent, "
                      f"{compositer.GetBytesIntoHost()} into the host", flush=True)
        if rank != 0:
            continue
        baseline = os.path.join(args.baselines, f"ct-np{ranks}-view{view}.png")
        if args.generate:
            pv.write_png_rgb(results["slic"], width, height, baseline)
            print(f"wrote {baseline}")
            continue
        serial.render(view, image)
        reference = as_rgb(image)
        expected = load_png(baseline) if os.path.isfile(baseline) else None
        if expected is None:
            failures.append(f"{baseline} is missing (run with --generate)")
        for algorithm, result in results.items():
            for what, other, limits in [("serial render", reference, SERIAL_LIMITS),
                                        ("baseline", expected, BASELINE_LIMITS)]:
                if other is None:
                    continue
                mean, beyond = difference(result, other)
                if mean > limits["mean"] or beyond > limits["beyond"]:
                    failures.append(f"view {view}, {algorithm} against the {what}: mean difference {mean:.3f}, "
                                    f"{100 * beyond:.3f}% of pixels beyond 16 levels")
        if "slic" in results and "direct-send" in results and (results["slic"] != results["direct-send"]).any():
            failures.append(f"view {view}: SLIC's image differs from direct send's, so a footprint lost pixels")
    failures = comm.bcast(failures, root=0)
    if rank == 0:
        for failure in failures:
            print("check_parallel_volume: error: " + failure, file=sys.stderr)
        if not failures and not args.generate:
            print(f"{ranks} ranks: every compositer matches the baseline and the serial render")
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
