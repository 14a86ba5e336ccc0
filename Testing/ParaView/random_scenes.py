"""Random cameras and the scenes they look at, for check_random_cameras.py (pvbatch) and
check_client_server_cameras.py (pvpython client).

A camera case is a plain dict made from its own random generator, so a case replays from its seed
alone. make_camera() builds it on a view's vtkCamera (view.GetActiveCamera()) the way a script
would: a start direction, view.ResetCamera() and one Render, then the case's vtkCamera operations.
Applied to two views from the same start, it gives both bit-identical cameras.

Needs paraview.simple: it runs inside ParaView's own Python.
"""
import math
import random

from paraview import simple
from vtkmodules.vtkRenderingCore import vtkCamera

import pv_scene

MOVES = ["Azimuth", "Elevation", "Roll", "Pitch", "Yaw", "Dolly", "Zoom"]
# Pitch and Yaw turn the camera about its own eye: beyond about 15 degrees the data leaves a
# 30-degree view, and a case that shows only background tests nothing.
RANGES = {"Azimuth": (-60, 60), "Elevation": (-60, 60), "Roll": (-60, 60), "Pitch": (-15, 15),
          "Yaw": (-15, 15), "Dolly": (0.7, 1.4), "Zoom": (0.8, 1.5)}
# "moves": 1 to 3 operations; the others set one more thing on the camera, then 0 to 2 operations.
KINDS = ["moves", "view-up", "moves", "view-angle", "parallel", "moves", "inside"]
ODD_SIZE = [333, 251]
SQUARE_SIZE = [1024, 1024]
# A view transform that far (rotation, or shift per unit of distance) from the one the other
# ranks rebuild is another view, not rounding; settle() then draws a variant of the case.
REBUILT_LIMIT = 1e-6
MAX_VARIANTS = 20


# -- camera cases ---------------------------------------------------------------------------------

def random_moves(rng, low, high, moves=MOVES):
    names = [rng.choice(moves) for _ in range(rng.randint(low, high))]
    return [(name, round(rng.uniform(*RANGES[name]), 3)) for name in names]


def camera_case(seed, scene, index, kind, size, variant=0):
    """The case index of scene under seed: its generator depends on those three only (and the
    variant settle() may ask for)."""
    rng = random.Random(f"{seed}:{scene}:{index}" + (f":{variant}" if variant else ""))
    case = {"seed": seed, "scene": scene, "index": index, "kind": kind, "size": list(size), "variant": variant,
            "azimuth": round(rng.uniform(0, 360), 3), "elevation": round(rng.uniform(-50, 50), 3),
            "parallel": int(kind == "parallel")}
    if kind == "view-up":
        # Angle from the direction of projection: neither orthogonal (90) nor parallel (0, 180).
        case["up_angle"] = round(rng.choice([rng.uniform(25, 70), rng.uniform(110, 155)]), 3)
        case["up_turn"] = round(rng.uniform(0, 360), 3)
    elif kind == "view-angle":
        case["view_angle"] = round(rng.uniform(10, 90), 3)
    elif kind == "inside":
        case["inside"] = [round(rng.uniform(-0.45, 0.45), 3) for _ in range(3)]
    if kind == "inside":  # operations that keep the eye where it is, inside the volume
        case["moves"] = random_moves(rng, 0, 2, ["Roll", "Pitch", "Yaw", "Zoom"])
    else:
        case["moves"] = random_moves(rng, 1, 3) if kind in ("moves", "parallel") else random_moves(rng, 0, 2)
    case["resolution"] = screenshot_resolution(rng, size)
    return case


def screenshot_resolution(rng, size):
    """The screenshot's ImageResolution: often the view's size; else larger (ParaView renders it in
    tiles, each with its own camera), smaller, or of another aspect. Views of 1024 only shrink, to
    keep the renders short."""
    draw = rng.random()
    grow = max(size) < 1024
    factors = [0.55, 0.8, 1.5, 2.0, 2.6] if grow else [0.55, 0.8]
    if draw < 0.55:
        return list(size)
    if draw < 0.85:
        factor = rng.choice(factors)
        return [max(16, round(factor * s)) for s in size]
    return [max(16, round(rng.choice(factors) * s)) for s in size]


def tiled(case):
    """Whether ParaView renders the case's screenshot in tiles: larger than the view on some axis."""
    return any(r > s for r, s in zip(case.get("resolution", case["size"]), case["size"]))


def describe(case):
    extra = {"view-up": lambda: f"view up {case['up_angle']} deg off the view direction",
             "view-angle": lambda: f"view angle {case['view_angle']}",
             "inside": lambda: f"eye at {case['inside']} of the half extents from the centre"}
    detail = extra.get(case["kind"], lambda: "")()
    moves = ", ".join(f"{name}({value})" for name, value in case["moves"]) or "no moves"
    variant = f", variant {case['variant']}" if case.get("variant") else ""
    resolution = case.get("resolution", case["size"])
    saved = f" saved at {resolution[0]}x{resolution[1]}" if resolution != case["size"] else ""
    return (f"seed {case['seed']} {case['scene']} case {case['index']}{variant} ({case['kind']}, "
            f"{case['size'][0]}x{case['size'][1]}{saved}, from azimuth {case['azimuth']} elevation {case['elevation']}"
            f"{'; ' + detail if detail else ''}; {moves})")


def sphere(bounds):
    center = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    return center, radius


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def start_direction(case):
    """From the focal point towards the eye, with z up."""
    a, e = math.radians(case["azimuth"]), math.radians(case["elevation"])
    return [math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)]


def tilted_up(case, direction_of_projection):
    """A unit view up at up_angle degrees from the direction of projection, turned up_turn
    degrees round it: SetViewUp keeps it as it is (vtkCamera does not orthogonalise it)."""
    d = unit(direction_of_projection)
    side = unit(cross(d, [0, 0, 1]))
    up = cross(side, d)
    t, a = math.radians(case["up_turn"]), math.radians(case["up_angle"])
    perpendicular = [math.cos(t) * up[i] + math.sin(t) * side[i] for i in range(3)]
    return [math.cos(a) * d[i] + math.sin(a) * perpendicular[i] for i in range(3)]


def start_camera(view, case, bounds, render=True):
    """The case's start on view: its direction, ResetCamera and one Render."""
    center, radius = sphere(bounds)
    view.CameraParallelProjection = case["parallel"]
    cam = view.GetActiveCamera()
    direction = start_direction(case)
    cam.SetFocalPoint(*center)
    cam.SetPosition(*[center[i] + 3 * radius * direction[i] for i in range(3)])
    cam.SetViewUp(0, 0, 1)
    cam.SetViewAngle(30)
    view.ResetCamera()
    if render:
        simple.Render(view)
    return cam


def finish_camera(cam, case, bounds):
    """The case's own settings and operations, on any vtkCamera."""
    if case["kind"] == "view-up":
        cam.SetViewUp(*tilted_up(case, cam.GetDirectionOfProjection()))
    elif case["kind"] == "view-angle":
        cam.SetViewAngle(case["view_angle"])
    elif case["kind"] == "inside":
        center, _ = sphere(bounds)
        half = [(bounds[2 * a + 1] - bounds[2 * a]) / 2 for a in range(3)]
        cam.SetFocalPoint(*center)
        cam.SetPosition(*[center[a] + case["inside"][a] * half[a] for a in range(3)])
        cam.SetViewAngle(60)
    for name, value in case["moves"]:
        getattr(cam, name)(value)


def make_camera(view, case, bounds):
    """Builds the case's camera on view's vtkCamera; returns the camera's state."""
    cam = start_camera(view, case, bounds)
    finish_camera(cam, case, bounds)
    return camera_state(cam)


def rebuilt(cam):
    """The camera the other ranks make of cam: vtkSynchronizedRenderers::RendererInfo::CopyTo."""
    other = vtkCamera()
    other.SetParallelProjection(cam.GetParallelProjection())
    other.SetPosition(cam.GetPosition())
    other.SetFocalPoint(cam.GetFocalPoint())
    other.SetViewUp(cam.GetViewUp())
    other.SetViewAngle(cam.GetViewAngle())
    other.SetParallelScale(cam.GetParallelScale())
    return other


def rebuilt_mismatch(cam):
    """How far the other ranks' view transform is from rank 0's: rounding (1e-15) after most
    operations; but Elevation leaves a view transform made from a view up it then puts back, and
    once the elevations pass the view up the rebuilt camera looks another way."""
    a, b = cam.GetViewTransformMatrix(), rebuilt(cam).GetViewTransformMatrix()
    rotation = max(abs(a.GetElement(i, j) - b.GetElement(i, j)) for i in range(3) for j in range(3))
    shift = max(abs(a.GetElement(i, 3) - b.GetElement(i, 3)) for i in range(3)) / max(cam.GetDistance(), 1e-12)
    return max(rotation, shift)


def settle(view, case, bounds):
    """The case, or the first of its variants, whose camera the other ranks rebuild as rank 0
    has it (to REBUILT_LIMIT). Otherwise ParaView's ranks render different views, RenderView
    composites blocks seen from two cameras, and no image is right to compare with. Returns
    (case, how many variants were refused)."""
    for variant in range(MAX_VARIANTS):
        candidate = case if variant == 0 else camera_case(case["seed"], case["scene"], case["index"], case["kind"],
                                                          case["size"], variant)
        probe = rebuilt(start_camera(view, candidate, bounds, render=False))
        finish_camera(probe, candidate, bounds)
        if rebuilt_mismatch(probe) <= REBUILT_LIMIT:
            return candidate, variant
    raise RuntimeError(f"{describe(case)}: no variant in {MAX_VARIANTS} has a camera the ranks agree on")


def camera_state(cam):
    """Everything vtkSynchronizedRenderers sends of a camera, and the view transform rank 0 keeps."""
    view = cam.GetViewTransformMatrix()
    return {"position": cam.GetPosition(), "focal_point": cam.GetFocalPoint(), "view_up": cam.GetViewUp(),
            "view_angle": cam.GetViewAngle(), "parallel_scale": cam.GetParallelScale(),
            "parallel": cam.GetParallelProjection(),
            "view_transform": tuple(view.GetElement(i, j) for i in range(4) for j in range(4))}


# -- views ----------------------------------------------------------------------------------------

def new_view(kind):
    """pv_scene's view; a SLIC view gets the footprint check where the plugin has it."""
    view = pv_scene.new_view(kind)
    view.ViewSize = ODD_SIZE
    enable_footprint_check(view)
    return view


def enable_footprint_check(view):
    if view.GetProperty("FootprintCheck") is not None:
        view.FootprintCheck = 1


def statistics_problems(view):
    """What the SLIC view's statistics say went wrong in its last frame ([] when nothing)."""
    stats = pv_scene.statistics(view)
    problems = []
    if stats["error"] != "":
        problems.append(f"compositing error {stats['error']!r}")
    outside = stats.get("outside_footprint")  # None where the plugin has no footprint check
    # Pixels outside the footprints must make the frame fall back to whole images (status 1),
    # which composites them; composited by the chosen strategy (status 0) they would be lost.
    if outside and stats.get("status") != 1:
        problems.append(f"{outside} pixels outside the footprint, status {stats.get('status')}")
    return problems


# -- images ---------------------------------------------------------------------------------------

# The PNG helpers live in Testing/Render/image_difference.py (which pv_scene puts on the path).
read_png = pv_scene.image_difference.read_png
write_difference = pv_scene.image_difference.write_difference


# -- scenes: each shows its pipeline in one view and returns the bounds its cameras use ------------

class Sources:
    """The pipeline objects the scenes share, made once on first use."""

    def __init__(self, ct_path):
        self.ct_path = ct_path
        self.made = {}

    def get(self, name, make):
        if name not in self.made:
            self.made[name] = make()
        return self.made[name]

    @property
    def ct(self):
        return self.get("ct", lambda: pv_scene.open_ct(self.ct_path))


def bounds_of(source):
    return pv_scene.whole_bounds(source)


def show_solid(view, source, color, opacity=1.0):
    display = simple.Show(source, view)
    display.Representation = "Surface"
    display.ColorArrayName = ["POINTS", ""]  # solid (ColorBy(display, None) fails on an outline)
    display.DiffuseColor = color
    display.AmbientColor = color
    display.Opacity = opacity
    return display


def ct_volume(view, sources):
    pv_scene.show_volume(view, sources.ct)
    return bounds_of(sources.ct)


def ct_outline(view, sources):
    outline = sources.get("outline", lambda: simple.Outline(Input=sources.ct))
    show_solid(view, outline, [1.0, 1.0, 0.3])
    return ct_volume(view, sources)


def ct_slice(view, sources):
    def make():
        center, _ = sphere(bounds_of(sources.ct))
        cut = simple.Slice(Input=sources.ct)
        cut.SliceType = "Plane"
        cut.SliceType.Origin = center
        cut.SliceType.Normal = [0.3, 1.0, 0.5]
        return cut
    display = simple.Show(sources.get("slice", make), view)
    simple.ColorBy(display, ("POINTS", "density"))
    return ct_volume(view, sources)


def small_ct(sources):
    """The CT resampled coarsely: its isosurface is small enough for translucent rendering."""
    return sources.get("small_ct", lambda: simple.ResampleToImage(Input=sources.ct,
                                                                 SamplingDimensions=[96, 96, 48]))


def small_bone(sources):
    return sources.get("small_bone", lambda: simple.Contour(Input=small_ct(sources),
                                                            ContourBy=["POINTS", "density"], Isosurfaces=[400.0]))


def bone(sources):
    return sources.get("bone", lambda: simple.Contour(Input=sources.ct, ContourBy=["POINTS", "density"],
                                                      Isosurfaces=[400.0]))


def ct_contour(view, sources):
    """Opaque: the view composites by depth."""
    show_solid(view, bone(sources), [0.95, 0.9, 0.8])
    return bounds_of(sources.ct)


def translucent(view, sources):
    """A translucent isosurface and a translucent sphere through it: ordered compositing of
    geometry, which ParaView redistributes over the ranks."""
    def make_ball():
        center, radius = sphere(bounds_of(sources.ct))
        return simple.Sphere(Center=center, Radius=0.45 * radius, ThetaResolution=48, PhiResolution=24)
    show_solid(view, small_bone(sources), [0.95, 0.9, 0.8], opacity=0.4)
    show_solid(view, sources.get("ball", make_ball), [0.3, 0.6, 1.0], opacity=0.3)
    return bounds_of(sources.ct)


def unstructured(view, sources):
    """The wavelet as tetrahedra, volume rendered."""
    tets = sources.get("tets", lambda: simple.Tetrahedralize(Input=simple.Wavelet()))
    display = simple.Show(tets, view)
    display.Representation = "Volume"
    simple.ColorBy(display, ("POINTS", "RTData"))
    color = simple.GetColorTransferFunction("RTData")
    color.RGBPoints = [40, 0.1, 0.2, 0.8, 160, 0.9, 0.9, 0.4, 280, 1.0, 0.3, 0.1]
    opacity = simple.GetOpacityTransferFunction("RTData")
    opacity.Points = [40, 0.0, 0.5, 0.0, 120, 0.05, 0.5, 0.0, 280, 0.6, 0.5, 0.0]
    return bounds_of(tets)


def multiblock(view, sources):
    """Two blocks, the bone isosurface and a box through it, translucent."""
    def make():
        center, radius = sphere(bounds_of(sources.ct))
        box = simple.Box(Center=center, XLength=radius, YLength=0.6 * radius, ZLength=0.4 * radius)
        return simple.GroupDatasets(Input=[small_bone(sources), box])
    group = sources.get("group", make)
    show_solid(view, group, [0.8, 0.85, 0.6], opacity=0.6)
    return bounds_of(group)


# Keeps the input on the lower half of the ranks (at least rank 0) and leaves the others empty.
# (The filter's namespace has numpy_interface's max and min: no builtin max here.)
LOWER_RANKS_ONLY = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
ranks = controller.GetNumberOfProcesses() if controller else 1
rank = controller.GetLocalProcessId() if controller else 0
if rank == 0 or rank < ranks // 2:
    self.GetOutputDataObject(0).ShallowCopy(self.GetInputDataObject(0, 0))
"""


def fewer_ranks(view, sources):
    """The coarse CT only on the lower half of the ranks (the others hold nothing), with a
    translucent sphere from a Sphere source (which itself is spread over all ranks)."""
    def make():
        keep = simple.ProgrammableFilter(Input=small_ct(sources))
        keep.OutputDataSetType = "Same as Input"
        keep.Script = LOWER_RANKS_ONLY
        keep.CopyArrays = 0
        return keep
    def make_ball():
        center, radius = sphere(bounds_of(sources.ct))
        return simple.Sphere(Center=[center[0], center[1] + 0.6 * radius, center[2]], Radius=0.3 * radius)
    kept = sources.get("kept", make)
    pv_scene.show_volume(view, kept)
    show_solid(view, sources.get("small_ball", make_ball), [0.4, 1.0, 0.5], opacity=0.5)
    return bounds_of(sources.ct)


def lod_surfaces(view, sources):
    """Translucent surfaces and the CT's outline, no volume: for interactive renders, where
    vtkSmartVolumeMapper adjusts its sample distances to the frame time
    (InteractiveAdjustSampleDistances), so that two interactive renders of a volume differ."""
    outline = sources.get("outline", lambda: simple.Outline(Input=sources.ct))
    show_solid(view, outline, [1.0, 1.0, 0.3])
    return translucent(view, sources)


GLYPH_WIDTH = 8  # pixels: the glyphs scene's PointSize, wider than any margin but the widest


def glyphs(view, sources):
    """The CT's volume with points and lines wider than the footprint's margin: points sampled
    through the volume drawn as spheres GLYPH_WIDTH pixels wide, and the coarse bone isosurface as a
    wireframe 3 pixels wide. ParaView keeps the vertices inside the ranks' cuts, not the pixels
    around them. Where VTK widens the lines itself (a pvbatch offscreen window reported 1 pixel as
    the widest line it draws) they reach 3 * (1/2 + sqrt(1 + a^2) / 4), 2.75 pixels at the view's
    aspect: within a margin of GLYPH_WIDTH / 2, as the spheres are, and past a margin of 1."""
    def make_points():
        return simple.MaskPoints(Input=small_ct(sources), OnRatio=499, MaximumNumberofPoints=100000,
                                 GenerateVertices=1, SingleVertexPerCell=1)
    points = show_solid(view, sources.get("points", make_points), [1.0, 0.45, 0.2])
    points.Representation = "Points"
    points.PointSize = GLYPH_WIDTH
    points.RenderPointsAsSpheres = 1
    wireframe = show_solid(view, small_bone(sources), [0.3, 0.9, 1.0])
    wireframe.Representation = "Wireframe"
    wireframe.LineWidth = 3
    return ct_volume(view, sources)


SCENES = {"volume": ct_volume, "outline": ct_outline, "slice": ct_slice, "contour": ct_contour,
          "translucent": translucent, "unstructured": unstructured, "multiblock": multiblock,
          "fewer_ranks": fewer_ranks, "glyphs": glyphs}
