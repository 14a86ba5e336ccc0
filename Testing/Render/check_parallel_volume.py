#!/usr/bin/python3
"""Render regression for the VTK compositers, under mpiexec and an X server
(xvfb-run -a -s -noreset).

Every rank renders its block of the CT volume for each view; the image is composited with each
compositer (slic, direct-send, binary-swap, radix-k). Rank 0 checks each result
  - against the baseline for this rank count and view (Data/Baseline/ct-np<N>-view<V>.png),
  - against its own serial render of the whole volume (no compositing at all), and
  - SLIC's against direct send's, pixel for pixel: direct send ships every pixel, so equality
    proves that SLIC's footprints lost nothing at the block seams.
Every frame composites with the chosen strategy (no fallback). With geometry beside the volume (an
outline of the whole volume on rank 0, which its bounds do not hold), SLIC must see the prop
itself and fall back to whole images on every rank, giving direct send's image. And the volume
composited by depth instead must fail with the same clear error on every rank.
Exit status 0 when all hold; 1 with the reasons on rank 0 otherwise. --generate writes the
baselines instead of comparing with them.
"""
import os
import sys

from mpi4py import MPI

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Documentation", "Examples"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parallel_volume as pv  # noqa: E402
from image_difference import load_png  # noqa: E402
from render_check import as_rgb, compare, environment_ready, parse_arguments  # noqa: E402
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray  # noqa: E402
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper  # noqa: E402

ALGORITHMS = ["slic", "direct-send", "binary-swap", "radix-k"]
# Block seams resample the volume: a few pixels differ from the serial render (measured: 0.014%
# of pixels by more than 16 levels, mean 0.18 levels, on 4 ranks at 512x512).
SERIAL_LIMITS = {"mean": 1.0, "beyond": 0.005}
# The same renderer on the same kind of machine: baselines agree to rounding.
BASELINE_LIMITS = {"mean": 0.5, "beyond": 0.002}


def check_geometry_beside_the_volume(comm, controller, block, view):
    """Rank 0 draws an outline of the whole volume beside its block (footprint check off, as users
    run): SLIC must fall back on every rank, naming the prop, and give direct send's image."""
    failures = []
    outline = vtkActor()
    if comm.Get_rank() == 0:
        edges = vtkOutlineFilter()
        edges.SetInputData(block.whole)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(edges.GetOutputPort())
        outline.SetMapper(mapper)
        block.renderer.AddActor(outline)
    rendered, image, scratch = vtkUnsignedCharArray(), vtkUnsignedCharArray(), vtkUnsignedCharArray()
    block.render(view, rendered)
    results = {}
    for algorithm in ("slic", "direct-send"):
        compositer = pv.make_compositer(algorithm, controller, block)
        image.DeepCopy(rendered)
        compositer.CompositeBuffer(image, None, scratch, None)
        results[algorithm] = as_rgb(image)
        status, reason = compositer.GetLastFrameStatus(), compositer.GetLastFallbackReason()
        expected = compositer.FELL_BACK if algorithm == "slic" else compositer.COMPOSITED
        if compositer.GetLastError() or status != expected or (algorithm == "slic" and "visible prop" not in reason):
            failures.append(f"rank {comm.Get_rank()}, {algorithm} with an outline on rank 0: status {status}, "
                            f"'{reason or compositer.GetLastError()}'")
    if comm.Get_rank() == 0:
        block.renderer.RemoveActor(outline)
        if (results["slic"] != results["direct-send"]).any():
            failures.append("with an outline on rank 0, SLIC's image differs from direct send's")
    return failures


def main():
    args = parse_arguments(with_views=True)
    width, height = args.width, args.height
    comm = MPI.COMM_WORLD
    rank, ranks = comm.Get_rank(), comm.Get_size()
    if not environment_ready(args, comm, "check_parallel_volume"):
        return 1
    path = args.volume
    controller = pv.start_controller()
    block = pv.BlockRenderer(path, "ct", rank, ranks, width, height)
    serial = pv.BlockRenderer(path, "ct", 0, 1, width, height) if rank == 0 else None
    compositers = {a: pv.make_compositer(a, controller, block) for a in ALGORITHMS}
    for compositer in compositers.values():
        compositer.FootprintCheckOn()  # every test proves the bounds hold what each rank drew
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
            if compositer.GetPixelsOutsideFootprint():
                failures.append(f"{algorithm}: {compositer.GetPixelsOutsideFootprint()} drawn pixels outside footprints")
            if compositer.GetLastFrameStatus() != compositer.COMPOSITED:
                failures.append(f"{algorithm}: fell back: {compositer.GetLastFallbackReason()}")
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
            compare(f"view {view}, {algorithm}", result,
                    [("serial render", reference, SERIAL_LIMITS), ("baseline", expected, BASELINE_LIMITS)], failures)
        if "slic" in results and "direct-send" in results and (results["slic"] != results["direct-send"]).any():
            failures.append(f"view {view}: SLIC's image differs from direct send's, so a footprint lost pixels")
    failures += check_geometry_beside_the_volume(comm, controller, block, int(args.views.split(",")[0]))
    # A volume writes no depth: compositing it by depth must be refused, on every rank, not
    # turned into a wrong image.
    depth = vtkFloatArray()
    block.window.GetZbufferData(0, 0, width - 1, height - 1, depth)
    image.DeepCopy(rendered)
    by_depth = pv.COMPOSITERS["slic"]()
    by_depth.SetController(controller)
    by_depth.SetGlobalWarningDisplay(0)
    by_depth.CompositeBuffer(image, depth, scratch, vtkFloatArray())
    if "turn OrderedCompositing on" not in by_depth.GetLastError():
        failures.append(f"rank {rank}: a volume composited by depth gave '{by_depth.GetLastError()}', not the error")
    failures = comm.gather(failures, root=0)
    failures = comm.bcast([f for part in failures for f in part] if rank == 0 else None, root=0)
    if rank == 0:
        for failure in failures:
            print("check_parallel_volume: error: " + failure, file=sys.stderr)
        if not failures and not args.generate:
            print(f"{ranks} ranks: every compositer matches the baseline and the serial render")
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
