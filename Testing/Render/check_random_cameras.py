#!/usr/bin/python3
"""Randomized cameras for the VTK compositers, against the one-rank serial render.

    xvfb-run -a -s -noreset mpiexec -n 4 --oversubscribe /usr/bin/python3 \
        Testing/Render/check_random_cameras.py --data build/Data [--seed S [--case K]] [--out DIR]

What is tested: the compositers take their schedule from each rank's own vtkCamera
(GetCompositeProjectionTransformMatrix). In ParaView, rank 0's camera is moved by vtkCamera
operations, and every other rank's is rebuilt from what vtkSynchronizedRenderers::RendererInfo
sends. After Elevation or Pitch vtkCamera keeps a view transform computed from a temporarily
rotated view-up, so the rebuilt cameras agree with rank 0's only to rounding (about 1e-13 in the
matrix). The composited image must still be right, and no compositer may report an error.

How: for each seed (two fixed, one new per run, all printed; --seed replays one, --case one case
of it) the cases cycle through KINDS, one in four at a random size. Rank 0 places a camera
(parallel_volume.place_camera's views, or inside the bounds), applies 1 to 3 random
Azimuth/Elevation/Roll/Pitch/Yaw/Dolly/Zoom, and broadcasts the RendererInfo fields
(renderer_info); the other ranks apply them as RendererInfo::CopyTo does (apply_renderer_info).
What RendererInfo does not carry (the off-axis screen) is applied alike on every rank. Every rank
renders its block with its own camera; each compositer (slic, slic with active-pixel encoding,
direct-send, binary-swap, radix-k; footprint checks on where the compositer has them) composites;
rank 0 compares with its serial render of the whole volume through rank 0's camera (LIMITS), and
each image with direct send's (TREE_LEVELS). A failing case writes the images and their
differences as PNGs under --out and prints the line that replays it. Last, the negative cases
(STALE): one rank's camera really stale must make every compositer report the same camera error on
every rank.

Exit status 0 when everything holds, 1 otherwise (reasons printed by rank 0).
"""
import argparse
import math
import os
import random
import sys
import time

import numpy
from mpi4py import MPI

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Documentation", "Examples"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parallel_volume as pv  # noqa: E402
from image_difference import difference  # noqa: E402
from render_check import as_rgb, environment_ready  # noqa: E402
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer  # noqa: E402

FIXED_SEEDS = (1, 20240607)
KINDS = ["moves", "elevation-last", "view-up", "view-angle", "parallel", "clipping-per-rank", "window-center",
         "off-axis", "inside"]
ALGORITHMS = [("slic", False), ("slic", True), ("direct-send", False), ("binary-swap", False), ("radix-k", False)]
MOVES = ["Azimuth", "Elevation", "Roll", "Pitch", "Yaw", "Dolly", "Zoom"]
# Against the serial render. check_parallel_volume.py measured the block seams at 0.014% of pixels
# beyond 16 levels (mean 0.18) at 512x512 from afar; random cameras come closer and images are
# smaller, so seams are a larger share: measured over 432 cases (8 seeds x 27, 3 and 4 ranks), at
# most 0.19% beyond 16 (a 157x267 image, the headrest along a seam) and a mean of at most 1.03 (a
# view from inside the bounds, every pixel covered). A parallel view along a seam through the
# headrest later gave 0.334% (seed 1792048120, case 13, 4 ranks), every compositer alike: the seam
# seen edge-on is a bright line. Allowed: 0.1% beyond 16 plus 0.5% for the seams, and a mean of
# 1.5. A lost footprint or a wrong order costs far more, and the direct-send comparison below,
# which must match exactly, catches what the seams could hide.
LIMITS = {"mean": 1.5, "beyond": 0.001 + 0.005}
# Against direct send's image: SLIC's must be identical; binary swap and radix-k round RGBA8 in a
# tree (measured: at most 2 levels).
TREE_LEVELS = 4


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="directory of ct.vti")
    parser.add_argument("--size", default="333x251", help="WxH (odd by default)")
    parser.add_argument("--cases", type=int, default=2 * len(KINDS), help="cameras per seed")
    parser.add_argument("--seed", type=int, help="replay this seed only")
    parser.add_argument("--case", type=int, help="with --seed: replay this case only")
    parser.add_argument("--out", default="out/random_cameras", help="where a failing case writes its PNGs")
    parser.add_argument("--no-negative", action="store_true", help="skip the stale-camera cases")
    args = parser.parse_args()
    args.width, args.height = (int(v) for v in args.size.split("x"))
    args.volume = os.path.join(args.data, "ct.vti")
    return args


def choose_seeds(args, comm):
    """The seeds every rank runs: --seed alone, or the fixed ones and a new one from rank 0."""
    if args.seed is not None:
        return [args.seed]
    fresh = random.SystemRandom().randrange(1, 2 ** 31) if comm.Get_rank() == 0 else None
    return list(FIXED_SEEDS) + [comm.bcast(fresh, root=0)]


# -- the camera on rank 0 -------------------------------------------------------------------------

def sphere(bounds):
    center = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    return center, radius


def random_direction(rng):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if 0.2 < n <= 1:
            return [c / n for c in v]


def random_view_up(rng, direction):
    """A view-up neither orthogonal to direction (SetViewUp keeps it as given) nor near it."""
    while True:
        up = random_direction(rng)
        if 0.05 < abs(sum(u * d for u, d in zip(up, direction))) < 0.9:
            return up


def random_moves(rng, kind):
    """1 to 3 (name, argument) camera operations; elevation-last ends with Elevation or Pitch."""
    count = rng.randint(1, 3)
    names = [rng.choice(MOVES) for _ in range(count)]
    if kind == "elevation-last":
        names[-1] = rng.choice(["Elevation", "Pitch"])
    if kind == "inside":  # stay inside: turn the camera, don't swing it round the focal point
        names = [n if n not in ("Azimuth", "Dolly") else "Yaw" for n in names]
    ranges = {"Azimuth": (-180, 180), "Elevation": (-75, 75), "Roll": (-180, 180), "Pitch": (-9, 9),
              "Yaw": (-9, 9), "Dolly": (0.7, 1.6), "Zoom": (0.7, 1.8)}
    if kind == "inside":
        ranges.update(Elevation=(-20, 20), Pitch=(-30, 30), Yaw=(-30, 30))
    return [(n, round(rng.uniform(*ranges[n]), 3)) for n in names]


def off_axis_screen(camera, aspect, rng):
    """An off-axis screen, the same on every rank: RendererInfo carries the eye (its matrix) but
    not UseOffAxisProjection, the screen or the eye separation. vtkCamera applies them after the
    view transform, so they are in the camera's coordinates (looking down -z): the screen is in
    the plane of the focal point, shifted and scaled. The eye stays at the camera, and the eye
    separation at 0: vtkGPUVolumeRayCastMapper casts its rays from the camera's position, so
    with the eye elsewhere the blocks' images do not tile (measured: 9.8% of pixels beyond 16
    levels for every compositer, direct send included; 0.03% with the eye at the camera)."""
    distance = camera.GetDistance()
    half = distance * math.tan(math.radians(camera.GetViewAngle() / 2)) * rng.uniform(0.7, 1.3)
    cx, cy = (rng.uniform(-0.4, 0.4) * half for _ in range(2))
    corners = [(cx - aspect * half, cy - half, -distance), (cx + aspect * half, cy - half, -distance),
               (cx + aspect * half, cy + half, -distance)]
    return {"corners": corners, "eye": [0.0, 0.0, 0.0]}


def apply_screen(camera, screen):
    """What RendererInfo does not carry: the off-axis screen, alike on every rank."""
    camera.SetUseOffAxisProjection(screen is not None)
    camera.SetEyeSeparation(0.0 if screen is not None else 0.06)  # 0.06: vtkCamera's default
    if screen is not None:
        camera.SetScreenBottomLeft(*screen["corners"][0])
        camera.SetScreenBottomRight(*screen["corners"][1])
        camera.SetScreenTopRight(*screen["corners"][2])
        camera.SetEyePosition(screen["eye"])
    else:
        camera.GetEyeTransformMatrix().Identity()


def place(renderer, bounds, kind, rng):
    """The base placement of a case, before the random moves."""
    camera = renderer.GetActiveCamera()
    center, radius = sphere(bounds)
    if kind == "inside":  # in the air near a corner of the bounds, inside a block, looking inwards
        inner = []
        for a in range(3):
            low, high = bounds[2 * a], bounds[2 * a + 1]
            inset = rng.uniform(0.04, 0.2) * (high - low)
            inner.append(low + inset if rng.random() < 0.5 else high - inset)
        target = [center[i] + rng.uniform(-0.3, 0.3) * radius - inner[i] for i in range(3)]
        norm = math.sqrt(sum(t * t for t in target))
        camera.SetPosition(*inner)
        camera.SetFocalPoint(*[inner[i] + 0.1 * radius * target[i] / norm for i in range(3)])
        camera.SetViewUp(*random_view_up(rng, camera.GetDirectionOfProjection()))
        camera.SetViewAngle(rng.uniform(40, 80))
        return
    pv.place_camera(renderer, bounds, rng.randrange(6))
    if kind == "view-up":
        camera.SetViewUp(*random_view_up(rng, camera.GetDirectionOfProjection()))
    elif kind == "view-angle":
        angle = rng.uniform(10, 90)
        camera.SetViewAngle(angle)
        camera.Dolly(math.tan(math.radians(angle / 2)) / math.tan(math.radians(15)) * rng.uniform(0.8, 1.3))
    elif kind == "parallel":
        camera.ParallelProjectionOn()
        camera.SetParallelScale(radius * rng.uniform(0.5, 1.1))
    elif kind == "window-center":
        camera.SetWindowCenter(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6))


def make_case(seed, index, size):
    """Rank 0: the description of case index of seed (its own generator, so --case replays it).
    One case in four gets a random size (either parity) instead of size."""
    rng = random.Random(f"{seed}:{index}")
    kind = KINDS[index % len(KINDS)]
    width, height = (rng.randint(64, 400), rng.randint(64, 400)) if rng.random() < 0.25 else size
    return {"seed": seed, "index": index, "kind": kind, "moves": random_moves(rng, kind), "screen": None,
            "width": width, "height": height}


def build_camera(renderer, bounds, case):
    """Rank 0: a fresh camera placed and moved as the case says; returns it."""
    renderer.SetActiveCamera(vtkCamera())
    rng = random.Random(f"{case['seed']}:{case['index']}:place")
    camera = renderer.GetActiveCamera()
    place(renderer, bounds, case["kind"], rng)
    if case["kind"] == "off-axis":
        case["screen"] = off_axis_screen(camera, case["width"] / case["height"], rng)
        apply_screen(camera, case["screen"])
    for name, value in case["moves"]:
        getattr(camera, name)(value)
    renderer.ResetCameraClippingRange(bounds)  # the whole volume's, as ParaView's render view does
    if rebuilt_spread(renderer, case, bounds) > 1e-6:
        # Elevation or Pitch past the view-up: the view-up kept is on the wrong side, and a camera
        # rebuilt from it looks the other way up. ParaView's interaction orthogonalises after
        # each move; so does this case, to test rounding, not a different camera.
        camera.OrthogonalizeViewUp()
        case["moves"].append(("OrthogonalizeViewUp", None))
    return camera


def rebuilt_spread(renderer, case, bounds):
    """How far (pixels) a camera rebuilt from renderer's RendererInfo projects bounds from it."""
    scratch = vtkRenderer()
    apply_screen(scratch.GetActiveCamera(), case["screen"])
    apply_renderer_info(scratch, renderer_info(renderer))
    aspect = case["width"] / case["height"]
    matrices = [matrix(r.GetActiveCamera(), aspect) for r in (renderer, scratch)]
    return pixel_spread(matrices, bounds, case["width"], case["height"])


# -- RendererInfo ---------------------------------------------------------------------------------

def renderer_info(renderer):
    """What vtkSynchronizedRenderers::RendererInfo::CopyFrom takes from the root's renderer."""
    cam = renderer.GetActiveCamera()
    eye, model = cam.GetEyeTransformMatrix(), cam.GetModelTransformMatrix()
    return {
        "Draw": renderer.GetDraw(),
        "CameraParallelProjection": cam.GetParallelProjection(),
        "Viewport": renderer.GetViewport(),
        "CameraPosition": cam.GetPosition(),
        "CameraFocalPoint": cam.GetFocalPoint(),
        "CameraViewUp": cam.GetViewUp(),
        "CameraWindowCenter": cam.GetWindowCenter(),
        "CameraClippingRange": cam.GetClippingRange(),
        "CameraViewAngle": cam.GetViewAngle(),
        "CameraParallelScale": cam.GetParallelScale(),
        "EyeTransformMatrix": [eye.GetElement(i, j) for i in range(4) for j in range(4)],
        "ModelTransformMatrix": [model.GetElement(i, j) for i in range(4) for j in range(4)],
    }


def apply_renderer_info(renderer, info):
    """RendererInfo::CopyTo, in its order (the viewport is sent but not applied)."""
    cam = renderer.GetActiveCamera()
    renderer.SetDraw(info["Draw"])
    cam.SetParallelProjection(info["CameraParallelProjection"])
    cam.SetPosition(*info["CameraPosition"])
    cam.SetFocalPoint(*info["CameraFocalPoint"])
    cam.SetViewUp(*info["CameraViewUp"])
    cam.SetWindowCenter(*info["CameraWindowCenter"])
    cam.SetClippingRange(*info["CameraClippingRange"])
    cam.SetViewAngle(info["CameraViewAngle"])
    cam.SetParallelScale(info["CameraParallelScale"])
    eye, model = cam.GetEyeTransformMatrix(), cam.GetModelTransformMatrix()
    for i in range(4):
        for j in range(4):
            eye.SetElement(i, j, info["EyeTransformMatrix"][4 * i + j])
            model.SetElement(i, j, info["ModelTransformMatrix"][4 * i + j])


def synchronize_camera(comm, block, case, skip=None):
    """Rank 0 builds the case's camera; the others rebuild it from the broadcast RendererInfo
    (rank skip keeps the camera it had). Returns the case as rank 0 completed it (with its
    off-axis screen, if any)."""
    whole = block.whole.GetBounds()
    info = None
    if comm.Get_rank() == 0:
        build_camera(block.renderer, whole, case)
        info = renderer_info(block.renderer)
    case, info = comm.bcast((case, info) if comm.Get_rank() == 0 else None, root=0)
    if comm.Get_rank() not in (0, skip):
        apply_screen(block.renderer.GetActiveCamera(), case["screen"])  # before CopyTo, as a view setup would
        apply_renderer_info(block.renderer, info)
    if case["kind"] == "clipping-per-rank":
        block.renderer.ResetCameraClippingRange(block.bounds())
    return case


# -- one case -------------------------------------------------------------------------------------

def render(block, case):
    """block's image at the case's size (premultiplied RGBA, bottom row first)."""
    block.width, block.height = case["width"], case["height"]
    block.window.SetSize(block.width, block.height)
    block.window.Render()
    image = vtkUnsignedCharArray()
    block.window.GetRGBACharPixelData(0, 0, block.width - 1, block.height - 1, 0, image)
    return image


def matrix(camera, aspect):
    m = camera.GetCompositeProjectionTransformMatrix(aspect, -1, 1)
    return numpy.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])


def projection(block):
    """What the compositers take from this rank's camera."""
    return matrix(block.renderer.GetActiveCamera(), block.width / block.height)


def pixel_spread(matrices, bounds, width, height):
    """The largest distance, in pixels, between where rank 0's matrix and another rank's put a
    corner of the volume's bounds (corners behind the eye skipped)."""
    corners = numpy.array([[bounds[i], bounds[2 + j], bounds[4 + k], 1.0]
                           for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    scale = numpy.array([width / 2, height / 2])
    worst = 0.0
    host = corners @ matrices[0].T
    for m in matrices[1:]:
        other = corners @ m.T
        ok = (host[:, 3] > 1e-9) & (other[:, 3] > 1e-9)
        if ok.any():
            a = host[ok, :2] / host[ok, 3:] * scale
            b = other[ok, :2] / other[ok, 3:] * scale
            worst = max(worst, float(numpy.abs(a - b).max()))
    return worst


def make_compositers(controller, block):
    compositers = []
    for algorithm, rle in ALGORITHMS:
        compositer = pv.make_compositer(algorithm, controller, block, rle)
        compositer.SetGlobalWarningDisplay(0)
        if hasattr(compositer, "SetFootprintCheck"):
            compositer.SetFootprintCheck(1)
        compositers.append((algorithm + ("+rle" if rle else ""), compositer))
    return compositers


def composite_all(compositers, rendered):
    """Every compositer on a copy of rendered: {name: (error, rgb or None, pixels outside)}."""
    results = {}
    image, scratch = vtkUnsignedCharArray(), vtkUnsignedCharArray()
    for name, compositer in compositers:
        image.DeepCopy(rendered)
        compositer.CompositeBuffer(image, None, scratch, None)
        outside = compositer.GetPixelsOutsideFootprint() if hasattr(compositer, "GetPixelsOutsideFootprint") else 0
        error = compositer.GetLastError()
        results[name] = (error, None if error else as_rgb(image), outside)
    return results


def describe(case):
    moves = ", ".join(f"{n}({'' if v is None else v})" for n, v in case["moves"])
    return f"seed {case['seed']} case {case['index']} ({case['kind']}, {case['width']}x{case['height']}: {moves})"


def error_failures(label, errors):
    """From the gathered per-rank {name: (error, pixels outside)}: one line per compositer that
    reported an error (which ranks, which texts), one per rank with pixels outside a footprint."""
    failures = []
    for name in errors[0]:
        reported = [(r, per_rank[name][0]) for r, per_rank in enumerate(errors) if per_rank[name][0]]
        if reported:
            where = "every rank" if len(reported) == len(errors) else "ranks " + str([r for r, _ in reported])
            texts = sorted(set(t for _, t in reported))
            failures.append(f"{label}, {name}: error on {where}: " + " | ".join(f"'{t}'" for t in texts))
        for r, per_rank in enumerate(errors):
            if per_rank[name][1]:
                failures.append(f"{label}, {name}, rank {r}: {per_rank[name][1]} pixels outside the footprint")
    return failures


def write_images(out, case, images):
    """images: {suffix: (N, 3) pixels}; PNGs named after the case; returns their common stem."""
    os.makedirs(out, exist_ok=True)
    stem = os.path.join(out, f"seed{case['seed']}-case{case['index']}")
    for suffix, pixels in images.items():
        pv.write_png_rgb(numpy.clip(pixels, 0, 255), case["width"], case["height"], f"{stem}-{suffix}.png")
    return stem


def compare_images(label, case, results, reference, out):
    """Every compositer's image against the serial render (LIMITS); SLIC's, with and without
    active-pixel encoding, against direct send's pixel for pixel (direct send ships every pixel,
    so a difference is a footprint that lost pixels); the tree compositers' against direct send's
    within TREE_LEVELS (their RGBA8 roundings differ). Returns failures and the worst figures."""
    failures, worst = [], {"beyond": 0.0, "mean": 0.0, "levels": 0}
    images = {"serial": reference}
    direct = results["direct-send"][1]
    for name, (_, result, _) in results.items():
        if result is None:
            continue
        mean, beyond = difference(result, reference)
        worst["beyond"], worst["mean"] = max(worst["beyond"], beyond), max(worst["mean"], mean)
        if mean > LIMITS["mean"] or beyond > LIMITS["beyond"]:
            images[name] = result
            images[name + "-difference-x8"] = 8 * numpy.abs(result - reference)
            failures.append(f"{label}, {name}: against the serial render mean {mean:.3f}, "
                            f"{100 * beyond:.3f}% of pixels beyond 16 levels")
        if direct is None or name == "direct-send":
            continue
        levels = int(numpy.abs(result - direct).max())
        worst["levels"] = max(worst["levels"], levels)
        allowed = 0 if name.startswith("slic") else TREE_LEVELS
        if levels > allowed:
            images[name] = result
            images[name + "-minus-direct-send-x8"] = 8 * numpy.abs(result - direct)
            count = int((numpy.abs(result - direct).max(axis=1) > allowed).sum())
            failures.append(f"{label}, {name}: differs from direct send's image by up to {levels} levels "
                            f"({count} pixels beyond {allowed})")
    if failures:
        if direct is not None:
            images.setdefault("direct-send", direct)
        failures.append(f"images: {write_images(out, case, images)}-*.png")
    return failures, worst


def check_case(comm, block, serial, compositers, case, args):
    """Runs one case on every rank; returns (failures, statistics) on rank 0, ([], None) elsewhere."""
    case = synchronize_camera(comm, block, case)
    rendered = render(block, case)
    matrices = comm.gather(projection(block), root=0)
    results = composite_all(compositers, rendered)
    errors = comm.gather({n: (e, o) for n, (e, _, o) in results.items()}, root=0)
    if comm.Get_rank() != 0:
        return [], None
    label = describe(case)
    serial.renderer.SetActiveCamera(block.renderer.GetActiveCamera())
    if case["kind"] == "clipping-per-rank":  # rank 0's range is its block's: the whole needs its own
        serial.renderer.ResetCameraClippingRange(serial.bounds())
    reference = as_rgb(render(serial, case))
    failures = error_failures(label, errors)
    if failures:
        failures.append(f"images: {write_images(args.out, case, {'serial': reference})}-serial.png")
    image_failures, stats = compare_images(label, case, results, reference, args.out)
    failures += image_failures
    stats["matrix"] = max(float(numpy.abs(m - matrices[0]).max()) for m in matrices)
    stats["pixels"] = pixel_spread(matrices, serial.bounds(), case["width"], case["height"])
    stats["covered"] = float((reference.max(axis=1) > 0).mean())
    if failures:
        failures.append(f"replay: --seed {case['seed']} --case {case['index']}")
    return failures, stats


# -- the negative cases ---------------------------------------------------------------------------

STALE = {"turned its camera 2 degrees": 0, "kept the previous case's camera": 1}


def check_stale_cameras(comm, block, compositers, args, seed):
    """Negative cases: one rank's camera really stale (turned 2 degrees after the update, or not
    updated from the previous case). Every compositer must report the camera error, the same text
    on every rank."""
    rank, ranks = comm.Get_rank(), comm.Get_size()
    failures = []
    for how, index in STALE.items():
        stale = 1 if index else ranks - 1
        case = make_case(seed, index, (args.width, args.height)) if rank == 0 else None
        case = synchronize_camera(comm, block, case, skip=stale if index else None)
        if rank == stale and not index:
            block.renderer.GetActiveCamera().Azimuth(2.0)
        rendered = render(block, case)
        matrices = comm.gather(projection(block), root=0)
        results = composite_all(compositers, rendered)
        errors = comm.gather({n: e for n, (e, _, _) in results.items()}, root=0)
        if rank == 0:
            spread = pixel_spread(matrices, block.whole.GetBounds(), case["width"], case["height"])
            failures += stale_failures(f"rank {stale} {how} ({spread:.1f} px off)", errors)
    return failures


def stale_failures(label, errors):
    failures = []
    for name in errors[0]:
        texts = [per_rank[name] for per_rank in errors]
        if not all(texts):
            failures.append(f"{label}, {name}: no error on ranks {[r for r, t in enumerate(texts) if not t]}")
        elif len(set(texts)) != 1:
            failures.append(f"{label}, {name}: ranks report different errors: {texts}")
        elif "camera differs from the host's" not in texts[0]:
            failures.append(f"{label}, {name}: the error does not name the stale camera: '{texts[0]}'")
        else:
            print(f"{label}, {name}: every rank reports '{texts[0]}'", flush=True)
    return failures


# -- main -----------------------------------------------------------------------------------------

def run_seed(comm, block, serial, compositers, seed, args):
    failures = []
    indices = [args.case] if args.case is not None else range(args.cases)
    for index in indices:
        started = time.time()
        case = make_case(seed, index, (args.width, args.height)) if comm.Get_rank() == 0 else None
        case_failures, stats = check_case(comm, block, serial, compositers, case, args)
        failures += case_failures
        if comm.Get_rank() == 0:
            print(f"{describe(case)}: {'FAIL' if case_failures else 'ok'}; {summary(stats)}; "
                  f"{time.time() - started:.1f} s", flush=True)
    return failures


def summary(stats):
    return (f"ranks' matrices within {stats['matrix']:.1e} ({stats['pixels']:.1e} px); "
            f"covers {100 * stats['covered']:.0f}%; against the serial render at worst "
            f"{100 * stats['beyond']:.3f}% beyond 16, mean {stats['mean']:.3f}; against direct send within "
            f"{stats['levels']} levels")


def main():
    args = parse()
    comm = MPI.COMM_WORLD
    rank, ranks = comm.Get_rank(), comm.Get_size()
    if not environment_ready(args, comm, "check_random_cameras"):
        return 1
    started = time.time()
    controller = pv.start_controller()
    block = pv.BlockRenderer(args.volume, "ct", rank, ranks, args.width, args.height)
    serial = pv.BlockRenderer(args.volume, "ct", 0, 1, args.width, args.height) if rank == 0 else None
    compositers = make_compositers(controller, block)
    seeds = choose_seeds(args, comm)
    if rank == 0:
        print(f"{ranks} ranks, {args.width}x{args.height}, seeds {seeds} (replay one with --seed S)", flush=True)
    failures = []
    for seed in seeds:
        failures += run_seed(comm, block, serial, compositers, seed, args)
    if not args.no_negative and ranks > 1:
        failures += check_stale_cameras(comm, block, compositers, args, seeds[0])
    failures = comm.bcast(failures, root=0)
    if rank == 0:
        for failure in failures:
            print("check_random_cameras: error: " + failure, file=sys.stderr)
        print(f"{'FAILED' if failures else 'passed'}: {ranks} ranks, seeds {seeds}, {time.time() - started:.0f} s")
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
