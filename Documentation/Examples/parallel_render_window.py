#!/usr/bin/python3
"""A VTK parallel render window for the CT volume, composited by SLIC; rank 0 is interactive.

    mpiexec -n 3 /usr/bin/python3 parallel_render_window.py [--size 600x600] [--view V]

Built the way VTK's own parallel applications are. Every rank renders its k-d block of the volume
(parallel_volume.py's BlockRenderer) in its own vtkRenderWindow. vtkSynchronizedRenderWindows
ties the windows together: a render of rank 0's window makes every other rank render through the
controller's RMI loop (ProcessRMIs), with rank 0's window size. vtkSLICSynchronizedRenderers (a
vtkCompositedSynchronizedRenderers that reads back no depth for ordered compositing and allocates
nothing per frame) sends rank 0's camera to the others before each render and, after it, hands
every rank's image to a vtkSLICCompositer in ordered mode, which blends them front to back into
rank 0's window. Rank 0
takes the mouse and keyboard through a vtkRenderWindowInteractor (trackball camera); 'q' or
closing the window ends it, and rank 0 then breaks every rank's RMI loop.

Needs the build's Python package on PYTHONPATH (build/lib/python3/dist-packages) or SLIC
installed, the CT extracted by `./slic build` (build/Data), and an X display
(xvfb-run -a -s -noreset for a window nobody sees).
"""
import argparse
import os
import sys

from mpi4py import MPI  # noqa: F401  (initialises MPI before VTK's controller)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parallel_volume as pv  # noqa: E402
from vtkmodules.vtkCommonCore import vtkCommand  # noqa: E402
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkRenderWindowInteractor  # noqa: E402
import slic  # noqa: E402
from vtkmodules.vtkRenderingParallel import vtkSynchronizedRenderWindows  # noqa: E402
import vtkmodules.vtkRenderingUI  # noqa: E402,F401  (the X interactor)

WINDOW_IDENTIFIER = 1  # any id but 0, the same on every rank: it names the window in the RMI


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", default="600x600", help="WxH of rank 0's window")
    parser.add_argument("--data", default=os.environ.get("SLIC_DATA", pv.DEFAULT_DATA), help="directory of ct.vti")
    parser.add_argument("--view", type=int, default=0, help="the first camera: one of parallel_volume's views (0-5)")
    args = parser.parse_args()
    try:
        args.width, args.height = (int(v) for v in args.size.split("x"))
    except ValueError:
        parser.error(f"--size must be WxH, not {args.size}")
    args.volume = os.path.join(args.data, "ct.vti")
    return args


class ParallelWindow:
    """One rank's part of the parallel render window: its block, the synchronizers, the compositer."""

    def __init__(self, controller, path, width, height):
        rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
        self.controller = controller
        self.block = pv.BlockRenderer(path, "ct", rank, ranks, width, height)
        self.window, self.renderer = self.block.window, self.block.renderer
        self.window.SetOffScreenRendering(rank != 0)  # only rank 0's window is seen
        self.compositer = pv.make_compositer("slic", controller, self.block)
        self.windows = synchronize_windows(controller, self.window)
        self.renderers = synchronize_renderers(controller, self.renderer, self.compositer)
        if rank == 0:
            clip_to(self.renderer, self.block.whole.GetBounds())

    def is_root(self):
        return self.controller.GetLocalProcessId() == 0

    def serve(self):
        """A satellite: renders whenever rank 0 does, until rank 0 breaks the loop."""
        self.controller.ProcessRMIs()

    def stop(self):
        """Rank 0: ends every satellite's serve()."""
        self.controller.TriggerBreakRMIs()


def synchronize_windows(controller, window):
    """Rank 0's Render triggers every rank's, through the RMI that the identifier names."""
    windows = vtkSynchronizedRenderWindows()
    windows.SetRenderWindow(window)
    windows.SetParallelController(controller)
    windows.SetIdentifier(WINDOW_IDENTIFIER)
    return windows


def synchronize_renderers(controller, renderer, compositer):
    """Rank 0's camera to every rank before each render; every image to the compositer after it."""
    renderers = slic.vtkSLICSynchronizedRenderers()
    renderers.SetRenderer(renderer)
    renderers.SetParallelController(controller)
    renderers.SetCompositer(compositer)
    return renderers


def clip_to(renderer, bounds):
    """Before each render, rank 0's clipping range from the whole volume's bounds (the interactor
    style sets it from rank 0's block alone, and the other ranks receive it)."""
    def reset(caller, event):
        caller.ResetCameraClippingRange(bounds)
    # Above vtkSynchronizedRenderers' own StartEvent observer (priority 0), which sends the camera.
    renderer.AddObserver(vtkCommand.StartEvent, reset, 1.0)


def start(parallel, view):
    """Rank 0: the first view rendered, and the interactor (trackball camera) that moves it; its
    events render from now on."""
    pv.place_camera(parallel.renderer, parallel.block.whole.GetBounds(), view)
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(parallel.window)
    interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())
    interactor.Initialize()
    parallel.window.Render()
    return interactor


def main():
    args = parse()
    controller = pv.start_controller()
    if not os.path.isfile(args.volume) or not os.environ.get("DISPLAY"):
        if controller.GetLocalProcessId() == 0:
            print(f"parallel_render_window: error: needs {args.volume} (./slic build extracts it) and an X "
                  "display (xvfb-run -a -s -noreset)", file=sys.stderr)
        return 1
    parallel = ParallelWindow(controller, args.volume, args.width, args.height)
    if parallel.is_root():
        try:
            start(parallel, args.view).Start()
        finally:
            parallel.stop()  # even when rank 0 fails, so that no satellite waits forever
    else:
        parallel.serve()
    controller.Finalize(1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
