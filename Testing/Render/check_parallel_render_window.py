#!/usr/bin/python3
"""The parallel render window (Documentation/Examples/parallel_render_window.py) driven by
interactor events on rank 0, against the one-rank serial render. Under mpiexec and an X server.

    xvfb-run -a -s -noreset mpiexec -n 3 --oversubscribe /usr/bin/python3 \
        Testing/Render/check_parallel_render_window.py --data build/Data [--out DIR]

Every rank builds the example's window: its block of the CT, vtkSynchronizedRenderWindows,
vtkSLICSynchronizedRenderers (a vtkCompositedSynchronizedRenderers) with a vtkSLICCompositer in
ordered mode, with the footprint check on, or off (--footprint-check off), when each rank reads
back only the rectangle of its footprint. The other ranks serve rank 0's renders in the controller's RMI loop. Rank 0 drives a
vtkRenderWindowInteractor (trackball camera) with the events a user's mouse makes: GESTURES, ten
camera changes (drags that rotate, pan and spin, wheel clicks that zoom), each rendering at every
move. After each one rank 0 reads its window, the composited image, and compares it with its own
serial render of the whole volume through the same camera (LIMITS); a failing one writes the
serial render, the window and their difference as PNGs under --out. Every rank records each
frame's compositer status: all must be composited, with no drawn pixel outside a footprint, and
every rank must have rendered every frame rank 0 did. Rank 0 then breaks the RMI loop; a watchdog
(--timeout) ends a rank that hangs, printing where.

Exit status 0 on every rank when everything holds, 1 otherwise (reasons printed by rank 0).
"""
import argparse
import faulthandler
import os
import sys
import time
import traceback

import numpy
from mpi4py import MPI

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Documentation", "Examples"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parallel_render_window as prw  # noqa: E402
import parallel_volume as pv  # noqa: E402
import slic  # noqa: E402
from check_random_cameras import LIMITS  # noqa: E402  (moved cameras against the serial render, measured there)
from image_difference import difference  # noqa: E402
from render_check import as_rgb, environment_ready  # noqa: E402
from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray  # noqa: E402

# Ten camera changes: (kind, dx, dy) drags from the window's centre (a spin starts off it, since
# it turns about the centre), (zoom, clicks, 0) wheel clicks, forward when positive.
GESTURES = [("rotate", 60, 0), ("rotate", 0, 45), ("zoom", 2, 0), ("rotate", -40, 35), ("pan", 25, -15),
            ("spin", 0, 60), ("zoom", -1, 0), ("rotate", -110, 30), ("zoom", 1, 0), ("rotate", 35, -70)]
MODIFIERS = {"rotate": (0, 0), "pan": (0, 1), "spin": (1, 0)}  # (control, shift), as the style reads them
STEPS = 3  # mouse moves per drag, each a render


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="directory of ct.vti")
    parser.add_argument("--size", default="320x240", help="WxH of rank 0's window")
    parser.add_argument("--out", default="out/parallel_render_window", help="where a failing gesture writes PNGs")
    parser.add_argument("--timeout", type=int, default=480, help="seconds before a rank gives up as hung")
    parser.add_argument("--footprint-check", choices=("on", "off"), default="on",
                        help="on: prove the bounds hold what each rank drew; off: each rank reads back only"
                             " its footprint's rectangle (vtkSLICSynchronizedRenderers)")
    args = parser.parse_args()
    args.width, args.height = (int(v) for v in args.size.split("x"))
    args.volume = os.path.join(args.data, "ct.vti")
    return args


# -- what every rank records ----------------------------------------------------------------------

def record_frames(parallel):
    """Every rank: after each render of its window, the compositer's (status, error, pixels
    outside the footprints), appended to the list returned."""
    frames = []
    compositer = parallel.compositer

    def after_render(caller, event):
        frames.append((compositer.GetLastFrameStatus(), compositer.GetLastError(),
                       compositer.GetPixelsOutsideFootprint()))
    # The window's EndEvent follows its renderer's, where vtkCompositedSynchronizedRenderers composites.
    parallel.window.AddObserver(vtkCommand.EndEvent, after_render)
    return frames


def frame_failures(per_rank):
    """From the gathered frame lists, per rank: a line if its frames differ in number from rank
    0's, and one for its frames not composited or with pixels outside a footprint (the first
    such frame's error)."""
    failures = []
    for rank, frames in enumerate(per_rank):
        if len(frames) != len(per_rank[0]):
            failures.append(f"rank {rank} rendered {len(frames)} frames, rank 0 {len(per_rank[0])}")
        bad = [(i, f) for i, f in enumerate(frames) if f[0] != slic.vtkSLICStrategyCompositer.COMPOSITED or f[2]]
        if bad:
            first, (status, error, outside) = bad[0]
            failures.append(f"rank {rank}: {len(bad)} of {len(frames)} frames not composited or with pixels outside "
                            f"a footprint; the first, frame {first}: status {status} '{error}', {outside} outside")
    return failures


# -- rank 0: the user -----------------------------------------------------------------------------

def drag(interactor, kind, dx, dy, width, height):
    """A left-button drag of (dx, dy) pixels in STEPS moves, with kind's modifier keys."""
    control, shift = MODIFIERS[kind]
    x, y = width // 2 + (width // 4 if kind == "spin" else 0), height // 2
    interactor.SetEventInformation(x, y, control, shift)
    interactor.InvokeEvent("LeftButtonPressEvent")
    for step in range(1, STEPS + 1):
        interactor.SetEventInformation(x + dx * step // STEPS, y + dy * step // STEPS, control, shift)
        interactor.InvokeEvent("MouseMoveEvent")
    interactor.InvokeEvent("LeftButtonReleaseEvent")


def wheel(interactor, clicks, width, height):
    interactor.SetEventInformation(width // 2, height // 2, 0, 0)
    for _ in range(abs(clicks)):
        interactor.InvokeEvent("MouseWheelForwardEvent" if clicks > 0 else "MouseWheelBackwardEvent")


def perform(interactor, gesture, width, height):
    kind, a, b = gesture
    if kind == "zoom":
        wheel(interactor, a, width, height)
    else:
        drag(interactor, kind, a, b, width, height)


def capture(window, width, height):
    rgba = vtkUnsignedCharArray()
    window.GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, rgba)
    return as_rgb(rgba)


def serial_render(serial, camera, width, height):
    """The whole volume rendered in one process through a copy of camera (rank 0's), clipped by
    the volume's own bounds: the window's clipping range is under test too."""
    copy = serial.renderer.GetActiveCamera()
    copy.DeepCopy(camera)
    copy.Modified()  # DeepCopy keeps the MTime: after a bare Roll the renderer kept its old matrices
    serial.renderer.ResetCameraClippingRange(serial.bounds())
    serial.window.SetSize(width, height)
    serial.window.Render()
    return capture(serial.window, width, height)


def write_images(out, index, images, width, height):
    """images: {suffix: (N, 3) pixels}; returns the PNGs' common stem."""
    os.makedirs(out, exist_ok=True)
    stem = os.path.join(out, f"gesture{index}")
    for suffix, pixels in images.items():
        pv.write_png_rgb(numpy.clip(pixels, 0, 255), width, height, f"{stem}-{suffix}.png")
    return stem


def check_image(label, index, result, reference, args):
    """The window's image against the serial render; returns (failures, mean, beyond)."""
    mean, beyond = difference(result, reference)
    if mean <= LIMITS["mean"] and beyond <= LIMITS["beyond"]:
        return [], mean, beyond
    images = {"serial": reference, "window": result, "difference-x8": 8 * numpy.abs(result - reference)}
    stem = write_images(args.out, index, images, args.width, args.height)
    return [f"{label}: against the serial render mean {mean:.3f}, {100 * beyond:.3f}% of pixels beyond "
            f"16 levels (limits {LIMITS['mean']}, {100 * LIMITS['beyond']:.1f}%); images: {stem}-*.png"], mean, beyond


def view_change(label, previous, reference):
    """How far a gesture moved the view (mean levels between the serial renders before and after
    it), and a failure if not beyond LIMITS: a window left showing the last view would pass."""
    if previous is None:
        return 0.0, []
    change = difference(previous, reference)[0]
    return change, [] if change > LIMITS["mean"] else [f"{label} did not change the view (mean {change:.3f})"]


def check_view(label, index, parallel, serial, previous, args):
    """After a gesture: rank 0's window against the serial render through its camera, and the view
    against the last one (previous, a serial render). Returns (failures, this serial render, mean,
    beyond)."""
    width, height = args.width, args.height
    reference = serial_render(serial, parallel.renderer.GetActiveCamera(), width, height)
    change, found = view_change(label, previous, reference)
    image_failures, mean, beyond = check_image(label, index, capture(parallel.window, width, height), reference, args)
    found += image_failures
    print(f"{label}: {'FAIL' if found else 'ok'}; against the serial render mean {mean:.3f}, "
          f"{100 * beyond:.3f}% beyond 16; the view moved by mean {change:.1f}; covers "
          f"{100 * (reference.max(axis=1) > 0).mean():.0f}%", flush=True)
    return found, reference, mean, beyond


def drive(parallel, args):
    """Rank 0: the first view, then each gesture; returns the failures."""
    serial = pv.BlockRenderer(args.volume, "ct", 0, 1, args.width, args.height)
    interactor = prw.start(parallel, 0)
    failures, worst, previous = [], [0.0, 0.0], None
    for index, gesture in enumerate([("start", 0, 0)] + GESTURES):
        if index:
            perform(interactor, gesture, args.width, args.height)
        found, previous, mean, beyond = check_view(f"gesture {index} {gesture}", index, parallel, serial, previous,
                                                   args)
        failures += found
        worst = [max(worst[0], mean), max(worst[1], beyond)]
    print(f"worst against the serial render: mean {worst[0]:.3f}, {100 * worst[1]:.3f}% beyond 16", flush=True)
    return failures


# -- main -----------------------------------------------------------------------------------------

def run(parallel, args):
    """Rank 0 drives and then breaks the satellites' loop, whatever happened; they serve."""
    if not parallel.is_root():
        parallel.serve()
        return []
    try:
        return drive(parallel, args)
    except Exception:  # a failure like any other, so that every rank still reaches the end
        return ["rank 0 raised " + traceback.format_exc()]
    finally:
        parallel.stop()


def main():
    args = parse()
    faulthandler.dump_traceback_later(args.timeout, exit=True)  # a hung rank says where and exits 1
    comm = MPI.COMM_WORLD
    rank, ranks = comm.Get_rank(), comm.Get_size()
    if not environment_ready(args, comm, "check_parallel_render_window"):
        return 1
    started = time.time()
    controller = pv.start_controller()
    parallel = prw.ParallelWindow(controller, args.volume, args.width, args.height)
    # On, the check proves the bounds hold what each rank drew; off, each rank reads back only its
    # footprint's rectangle, which the serial render then proves.
    parallel.compositer.SetFootprintCheck(args.footprint_check == "on")
    frames = record_frames(parallel)
    failures = run(parallel, args)
    per_rank = comm.gather(frames, root=0)
    if rank == 0:
        failures += frame_failures(per_rank)
        for failure in failures:
            print("check_parallel_render_window: error: " + failure, file=sys.stderr)
        print(f"{'FAILED' if failures else 'passed'}: {ranks} ranks, {len(GESTURES)} gestures, "
              f"{len(per_rank[0])} frames on every rank, {time.time() - started:.0f} s", flush=True)
    failures = comm.bcast(failures, root=0)
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
