#!/usr/bin/python3
"""Z-buffer regression: an opaque scene through vtkCompositedSynchronizedRenderers and through
vtkCompositeRenderManager, both unchanged, with each SLIC compositer set by SetCompositer, and
through SLIC's own vtkSLICSynchronizedRenderers (which reads the depth back into an array it
keeps). Under mpiexec and an X server.

Every rank extracts its block of the CT volume and contours the bone (an opaque isosurface that
writes depth). Rank 0 drives the synchronized render windows; each render composites by depth
with the compositer under test. Rank 0 compares the composited image with the baseline
(Data/Baseline/ct-bone-np<N>.png) and with its own serial render of the whole isosurface.
--generate writes the baseline instead.
"""
import os
import sys

from mpi4py import MPI

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Documentation", "Examples"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parallel_volume as pv  # noqa: E402
import slic  # noqa: E402
from image_difference import load_png  # noqa: E402
from render_check import as_rgb, compare, environment_ready, parse_arguments  # noqa: E402
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer  # noqa: E402
from vtkmodules.vtkRenderingParallel import (vtkCompositedSynchronizedRenderers,  # noqa: E402
                                             vtkCompositeRenderManager, vtkSynchronizedRenderWindows)

# slic+bounds also knows the renderer and each rank's bounds, so its footprints prune; the others
# are dropped in as vtkCompositedSynchronizedRenderers expects, knowing nothing of the scene.
ALGORITHMS = ["slic", "slic+bounds", "direct-send", "binary-swap", "radix-k"]
LIMITS = {"mean": 0.5, "beyond": 0.003}


def bone_scene(block, width, height):
    contour = vtkFlyingEdges3D()
    contour.SetInputData(block.piece)
    contour.SetValue(0, 400.0)
    contour.ComputeNormalsOn()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(contour.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.95, 0.9, 0.8)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.2)
    renderer.AddActor(actor)
    window.AddRenderer(renderer)
    return window, renderer


# The two ways VTK composites a parallel render window, each given our compositer unchanged, and
# SLIC's subclass of the first.
DRIVERS = ["vtkCompositedSynchronizedRenderers", "vtkCompositeRenderManager", "vtkSLICSynchronizedRenderers"]


class Driver:
    """Keeps a driver's objects alive; rank 0 stops the satellites, which serve until then."""

    def __init__(self, objects, stop, serve):
        self.objects, self.stop, self.serve = objects, stop, serve


def drive(driver, identifier, window, renderer, compositer, controller):
    if driver == "vtkCompositeRenderManager":
        manager = vtkCompositeRenderManager()
        manager.SetRenderWindow(window)
        manager.SetController(controller)
        manager.SetCompositer(compositer)
        return Driver([manager], manager.StopServices, manager.StartServices)
    windows = vtkSynchronizedRenderWindows()
    windows.SetRenderWindow(window)
    windows.SetParallelController(controller)
    windows.SetIdentifier(identifier)
    synchronized = (slic.vtkSLICSynchronizedRenderers() if driver == "vtkSLICSynchronizedRenderers"
                    else vtkCompositedSynchronizedRenderers())
    synchronized.SetRenderer(renderer)
    synchronized.SetParallelController(controller)
    synchronized.SetCompositer(compositer)
    return Driver([windows, synchronized], controller.TriggerBreakRMIs, controller.ProcessRMIs)


def capture(window, width, height):
    rgba = vtkUnsignedCharArray()
    window.GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, rgba)
    return as_rgb(rgba)


def main():
    args = parse_arguments(with_views=False)
    width, height = args.width, args.height
    comm = MPI.COMM_WORLD
    rank, ranks = comm.Get_rank(), comm.Get_size()
    if not environment_ready(args, comm, "check_zbuffer"):
        return 1
    path = args.volume
    controller = pv.start_controller()
    block = pv.BlockRenderer(path, "ct", rank, ranks, width, height)
    failures = []
    results = {}
    for index, algorithm in enumerate(ALGORITHMS):
        for driver in DRIVERS:
            window, renderer = bone_scene(block, width, height)
            compositer = pv.COMPOSITERS[algorithm.split("+")[0]]()
            compositer.SetController(controller)
            compositer.FootprintCheckOn()  # every test proves the bounds hold what each rank drew
            if algorithm.endswith("+bounds"):
                compositer.SetRenderer(renderer)
                compositer.SetLocalBounds(*block.bounds())
            label = f"{algorithm} in {driver}"
            keep = drive(driver, 400 + index, window, renderer, compositer, controller)
            if rank == 0:
                pv.place_camera(renderer, block.whole.GetBounds(), 1)
                window.Render()
                results[label] = capture(window, width, height)
                if compositer.GetLastError():
                    failures.append(f"{label}: {compositer.GetLastError()}")
                if compositer.GetPixelsOutsideFootprint():
                    failures.append(f"{label}: {compositer.GetPixelsOutsideFootprint()} drawn pixels outside footprints")
                print(f"{label}: {compositer.GetBytesSentTotal()} bytes sent, {compositer.GetBytesIntoHost()} "
                      f"into the host", flush=True)
                keep.stop()
            else:
                keep.serve()
            comm.Barrier()

    if rank == 0:
        baseline = os.path.join(args.baselines, f"ct-bone-np{ranks}.png")
        if args.generate:
            pv.write_png_rgb(results["slic in " + DRIVERS[0]], width, height, baseline)
            print(f"wrote {baseline}")
        else:
            serial = pv.BlockRenderer(path, "ct", 0, 1, width, height)
            window, renderer = bone_scene(serial, width, height)
            pv.place_camera(renderer, serial.whole.GetBounds(), 1)
            window.Render()
            reference = capture(window, width, height)
            expected = load_png(baseline) if os.path.isfile(baseline) else None
            if expected is None:
                failures.append(f"{baseline} is missing (run with --generate)")
            for algorithm, result in results.items():
                compare(algorithm, result, [("serial render", reference, LIMITS), ("baseline", expected, LIMITS)],
                        failures)
        for failure in failures:
            print("check_zbuffer: error: " + failure, file=sys.stderr)
        if not failures and not args.generate:
            print(f"{ranks} ranks: every compositer's z-buffer image matches the baseline and the serial render")
    failures = comm.bcast(failures, root=0)
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
