"""Random cameras: SLICRenderView against ParaView's RenderView (IceT) in pvbatch.

    xvfb-run -a -s -noreset mpiexec -n N --oversubscribe pvbatch --force-offscreen-rendering \
        check_random_cameras.py --plugin SLIC.so --data ct.vti --out DIR \
        [--cameras C] [--seed S [--scene NAME [--case K]]]

What is tested: cameras made the way a pvbatch script makes them, on rank 0's vtkCamera
(view.GetActiveCamera()) after a ResetCamera and one Render: 1 to 3 random Azimuth, Elevation,
Roll, Pitch, Yaw, Dolly or Zoom; a view up that is not orthogonal to the view direction; view
angles from 10 to 90 degrees; parallel projection; the eye inside the volume (random_scenes.py
makes them). The other ranks get rank 0's camera only through vtkSynchronizedRenderers, which
rebuilds it from position, focal point and view up; after Elevation rank 0 keeps a view transform
that agrees with the rebuilt ones only to rounding, and that must not break the compositing.

How: every case builds the same camera in a RenderView and in a SLICRenderView showing the same
scene (the same start, the same operations: both cameras must come out bit-identical), saves both
screenshots and compares them. Nearly half the cases save at another resolution than the view's
(random_scenes.screenshot_resolution): magnified, which ParaView renders in tiles with a camera of
their own, shrunk, or of another aspect. The comparison: at most 0.1% of pixels may differ by more than
16 levels, and the SLIC view must report no compositing error (nor, where the plugin has its
FootprintCheck, any pixel outside the footprints). Odd cases of the single-pair scenes run with
the check off, where each rank reads back only its footprint's rectangle. A camera the other ranks would rebuild as
another view (elevations past the view up) has no right image, RenderView's included: such a
case is replaced by a variant drawn from its own seed (random_scenes.settle).

Scenes: the CT volume, with an outline, with a slice, with points and lines wider than the
footprint margin, an opaque isosurface, translucent surfaces, an unstructured volume, a multiblock
dataset, data on fewer ranks than processes, two SLIC views
in one layout rendered alternately, and interactive renders with LOD and an image reduction
factor of 2 (there against the same SLIC view with DirectSend, since IceT pastes a rounded size).
Most views are 333x251; two cases are 1024x1024. At the end a table gives, per scene, the cases,
the failures, the worst share beyond 16 levels and the worst mean.

Seeds: two fixed ones and one new per run, printed ("seed N"); case K of a scene alternates
between them. --seed S runs every case with S, so a failure printed as "replay: --seed S --scene
NAME --case K" replays alone. A failing case writes both images and their difference (x8) under
--out. pvbatch runs this script on rank 0 only (the other ranks serve it), so only rank 0 draws
random numbers; with --symmetric every rank runs it and the new seed is broadcast.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
import random_scenes as rs  # noqa: E402
from paraview import simple  # noqa: E402
from paraview.modules.vtkRemotingCore import vtkProcessModule  # noqa: E402
from vtkmodules.vtkCommonCore import vtkIdTypeArray  # noqa: E402
from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402

FIXED_SEEDS = (1, 20240607)
BEYOND = 0.001  # the share of pixels that may differ by more than 16 levels
# Cases per scene in the default run (--cameras N scales them by N / 36, rounded, at least one
# each). A two_views case places two cameras, one in each SLIC view: 43 cameras in 39 cases.
WEIGHTS = {"volume": 6, "outline": 3, "slice": 3, "contour": 4, "translucent": 3, "unstructured": 3,
           "multiblock": 3, "fewer_ranks": 3, "glyphs": 3, "two_views": 4, "interactive": 4}
SQUARE = {("volume", 1), ("contour", 2)}  # the few 1024x1024 cases


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    parser.add_argument("--out", required=True)
    parser.add_argument("--cameras", type=int, default=36, help="36 runs each scene's weight in cases (CI); more scales them up")
    parser.add_argument("--seed", type=int, help="run every case with this seed")
    parser.add_argument("--scene", choices=sorted(WEIGHTS), help="only this scene")
    parser.add_argument("--case", type=int, help="with --scene: only this case")
    return parser.parse_args()


def choose_seeds(args):
    if args.seed is not None:
        return [args.seed]
    fresh = int(time.time() * 1000) % (2 ** 31 - 1) + 1
    if vtkProcessModule.GetProcessModule().GetSymmetricMPIMode():
        fresh = broadcast(fresh)
    return list(FIXED_SEEDS) + [fresh]


def broadcast(value):
    """Rank 0's value on every rank (only needed when every rank runs this script)."""
    array = vtkIdTypeArray()
    array.InsertNextValue(value)
    vtkMultiProcessController.GetGlobalController().Broadcast(array, 0)
    return int(array.GetValue(0))


def plan(args, seeds):
    """{scene: [camera case, ...]}: case k of a scene uses seeds[k % len(seeds)] and its kind
    cycles through random_scenes.KINDS from an offset per scene."""
    scale = args.cameras / 36
    cases = {}
    for offset, (scene, weight) in enumerate(WEIGHTS.items()):
        if args.scene and scene != args.scene:
            continue
        count = max(1, round(weight * scale))
        indices = [args.case] if args.case is not None else range(count)
        cases[scene] = [make_case(seeds[k % len(seeds)], scene, k, offset) for k in indices]
    return cases


def make_case(seed, scene, index, offset):
    kind = rs.KINDS[(index + offset) % len(rs.KINDS)]
    size = rs.SQUARE_SIZE if (scene, index) in SQUARE else rs.ODD_SIZE
    return rs.camera_case(seed, scene, index, kind, size)


# -- images ---------------------------------------------------------------------------------------

def save(view, path, case):
    """The view at the case's size, saved at its resolution (random_scenes.screenshot_resolution)."""
    view.ViewSize = case["size"]
    simple.SaveScreenshot(path, view, ImageResolution=case.get("resolution", case["size"]))
    return path


# -- checking -------------------------------------------------------------------------------------

BACKGROUND = [round(255 * c) for c in (0.32, 0.34, 0.43)]  # pv_scene.new_view's


def coverage(pixels):
    """The share of pixels that show something other than the background."""
    return float((abs(pixels - BACKGROUND).max(axis=1) > 3).mean())


class Results:
    """Every case's outcome, the failures, and the per-scene worst numbers."""

    def __init__(self, out, ranks, root):
        self.out, self.ranks = out, ranks
        self.root = root  # False only on the other ranks of a --symmetric run: they render, rank 0 judges
        self.checks = pv_scene.Checks()
        self.worst = {}  # scene: {"cases", "share", "mean", "failed", "coverage"}
        self.clock = time.time()

    def compare(self, case, slic_path, reference_path, problems, against="RenderView", beyond=BEYOND):
        """One comparison: the images, and what the SLIC view's statistics said."""
        if not self.root:
            return
        (_, a), (_, b) = rs.read_png(slic_path), rs.read_png(reference_path)
        mean, share = pv_scene.image_difference.difference(a, b)
        ok = share <= beyond and not problems
        self.note(case["scene"], share, mean, ok, coverage(b))
        text = (f"{rs.describe(case)} on {self.ranks} ranks against {against}: {100 * share:.3f}% of pixels"
                f" beyond 16 levels (at most {100 * beyond:.1f}%), mean {mean:.3f}; data on"
                f" {100 * coverage(b):.0f}% of the image; {time.time() - self.clock:.1f} s"
                + "".join("; " + p for p in problems))
        if not ok:
            difference = rs.write_difference(slic_path, reference_path, slic_path[:-4] + "-difference.png")
            text += (f"; images {slic_path}, {reference_path}, {difference}; replay: --seed {case['seed']}"
                     f" --scene {case['scene']} --case {case['index']}")
        else:
            os.remove(slic_path)
            os.remove(reference_path)
        self.checks.expect(ok, text)
        self.clock = time.time()

    def settle(self, view, case, bounds):
        """random_scenes.settle, counting the variants it refused."""
        settled, refused = rs.settle(view, case, bounds)
        self.entry(case["scene"])["refused"] += refused
        return settled

    def entry(self, scene):
        return self.worst.setdefault(scene, {"cases": 0, "share": 0.0, "mean": 0.0, "failed": 0, "coverage": 1.0,
                                             "refused": 0})

    def note(self, scene, share, mean, ok, covered):
        worst = self.entry(scene)
        worst["cases"] += 1
        worst["failed"] += 0 if ok else 1
        worst["share"], worst["mean"] = max(worst["share"], share), max(worst["mean"], mean)
        worst["coverage"] = min(worst["coverage"], covered)

    def same_cameras(self, case, a, b):
        """The two views' cameras must be the same: else the comparison would mean nothing."""
        differs = [key for key in a if a[key] != b[key]]
        if differs:
            self.checks.expect(False, f"{rs.describe(case)}: the two views' cameras differ in {differs}")
        return not differs

    def summary(self):
        print(f"per scene on {self.ranks} ranks: cases, failed, worst share of pixels beyond 16 levels,"
              " worst mean, least share of the image showing data, cameras refused by settle()", flush=True)
        for scene, w in self.worst.items():
            print(f"  {scene:13s} {w['cases']:3d} {w['failed']:3d}  {100 * w['share']:7.3f}%  {w['mean']:7.3f}"
                  f"  {100 * w['coverage']:3.0f}%  {w['refused']:2d}", flush=True)


def path_for(results, case, what):
    return os.path.join(results.out, f"seed{case['seed']}-{case['scene']}-{case['index']}-{what}.png")


# -- scenes ---------------------------------------------------------------------------------------

class Pair:
    """A RenderView and a SLIC view showing the same scene. The pair is kept from scene to scene:
    on this machine a new view costs seconds before its first image."""

    def __init__(self):
        self.icet, self.slic = rs.new_view("RenderView"), rs.new_view("SLICRenderView")
        self.bounds = None

    def show(self, scene, sources):
        for view in (self.icet, self.slic):
            clear(view)
            self.bounds = rs.SCENES[scene](view, sources)
            simple.Render(view)  # ResetCamera then knows the data's bounds
        return self

    def delete(self):
        for view in (self.icet, self.slic):
            clear(view)
            simple.Delete(view)


def clear(view):
    for representation in list(view.Representations):
        simple.Delete(representation)


def run_pair(results, pair, sources, scene, cases):
    pair.show(scene, sources)
    for case in cases:
        check_against_twin(results, case, pair.icet, pair.slic, pair.bounds)


def check_against_twin(results, case, icet, slic, bounds):
    case = results.settle(icet, case, bounds)
    # Odd cases leave the check off: each rank then reads back only its footprint's rectangle
    # (vtkSLICSynchronizedRenderers), and the comparison with RenderView proves nothing was lost.
    slic.FootprintCheck = 0 if case["index"] % 2 else 1
    reference = rs.make_camera(icet, case, bounds)
    reference_path = save(icet, path_for(results, case, "icet"), case)
    state = rs.make_camera(slic, case, bounds)
    slic_path = save(slic, path_for(results, case, "slic"), case)
    if results.same_cameras(case, reference, state):
        results.compare(case, slic_path, reference_path, rs.statistics_problems(slic))


def run_two_views(results, pair, sources, cases):
    """Two SLIC views in one layout, each with its own scene and camera, rendered alternately
    (ordered compositing in one, depth in the other); each is compared with its RenderView twin."""
    layout = simple.CreateLayout("two SLIC views")
    pairs = [pair.show("volume", sources), Pair().show("contour", sources)]
    for hint, other in enumerate(pairs):
        simple.AssignViewToLayout(view=other.slic, layout=layout, hint=hint)
    for case in cases:
        second = rs.camera_case(case["seed"], "two_views-second", case["index"], case["kind"], case["size"])
        cameras = [results.settle(p.icet, camera, p.bounds) for p, camera in zip(pairs, [case, second])]
        cameras[1]["scene"] = "two_views"
        states = [(rs.make_camera(p.icet, camera, p.bounds), rs.make_camera(p.slic, camera, p.bounds))
                  for p, camera in zip(pairs, cameras)]
        for which, (p, camera) in enumerate(zip(pairs, cameras)):
            slic_path = save(p.slic, path_for(results, camera, f"slic{which}"), camera)
            problems = rs.statistics_problems(p.slic)
            icet_path = save(p.icet, path_for(results, camera, f"icet{which}"), camera)
            if results.same_cameras(camera, *states[which]):
                results.compare(camera, slic_path, icet_path, problems)
    simple.RemoveLayout(layout)
    pairs[1].delete()


def run_interactive(results, pair, sources, cases):
    """Interactive renders with LOD and an image reduction factor of 2: SLIC against DirectSend
    in the same view and camera. Surfaces only: interactive volume renders differ from frame to
    frame (random_scenes.lod_surfaces)."""
    view = pair.slic
    clear(view)
    bounds = rs.lod_surfaces(view, sources)
    view.LODThreshold = 0
    view.ImageReductionFactor = 2  # the interactive one (vtkPVRenderView's InteractiveRenderImageReductionFactor)
    view.UseInteractiveRenderingForScreenshots = 1
    simple.Render(view)
    for case in cases:
        # At the view's size: a magnified screenshot renders its tiles on the driving rank with an
        # aspect from the tile and the reduced viewport that the other ranks do not share, which
        # SLIC reports as a camera that differs (Design.md, Known gaps).
        case = dict(results.settle(view, case, bounds), resolution=case["size"])
        compare_with_direct_send(results, view, case, bounds, view.InteractiveRender)
    view.UseInteractiveRenderingForScreenshots = 0


def compare_with_direct_send(results, view, case, bounds, render, beyond=BEYOND):
    """The case's camera on view, saved after render() with DirectSend and with SLIC, which
    blend in the same visibility order: DirectSend sends every pixel, SLIC only its footprints'."""
    rs.make_camera(view, case, bounds)
    paths, problems = {}, []
    for algorithm in ("DirectSend", "SLIC"):
        view.CompositingAlgorithm = algorithm
        render()
        paths[algorithm] = save(view, path_for(results, case, algorithm), case)
        problems += [f"{algorithm}: {p}" for p in rs.statistics_problems(view)]
    results.compare(case, paths["SLIC"], paths["DirectSend"], problems, against="DirectSend", beyond=beyond)
    view.CompositingAlgorithm = "SLIC"


def run_glyphs(results, pair, sources, cases):
    """Points and lines wider than the footprint margin beside the volume (random_scenes.glyphs):
    SLIC against DirectSend in the same view. Against RenderView the pixels where two blocks' wide
    points spill over each other would differ by order alone: blocks side by side may be blended
    in either order, and IceT's k-d order need not be SLIC's."""
    view = pair.slic
    clear(view)
    bounds = rs.SCENES["glyphs"](view, sources)
    simple.Render(view)
    for case in cases:
        view.FootprintCheck = 0 if case["index"] % 2 else 1
        # Half the widest (8 pixels) holds them, and SLIC composites; the default margin falls back.
        # In a magnified screenshot's tiles the widths count times the tile scale: either may come.
        held = case["index"] % 4 >= 2
        view.MarginPixels = rs.GLYPH_WIDTH // 2 if held else 1
        # The same order and blend, so no pixel may be off by more than rounding: a lost sprite is.
        case = results.settle(view, case, bounds)
        compare_with_direct_send(results, view, case, bounds, lambda: simple.Render(view), beyond=0.0)
        status = pv_scene.statistics(view)["status"]
        if results.root and status != (0 if held else 1) and not (held and rs.tiled(case)):
            results.checks.expect(False, f"{rs.describe(case)}: margin {view.MarginPixels}, status {status}"
                                         " (0 composited, 1 fell back)")
    view.MarginPixels = 1


def main():
    args = parse()
    os.makedirs(args.out, exist_ok=True)
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    simple.LoadPlugin(args.plugin, remote=False)
    seeds = choose_seeds(args)
    for seed in seeds:
        print(f"seed {seed}", flush=True)
    module = vtkProcessModule.GetProcessModule()
    results = Results(args.out, ranks, module.GetPartitionId() == 0 or not module.GetSymmetricMPIMode())
    sources = rs.Sources(args.data)
    pair = Pair()  # its first Render takes paraview.simple's camera reset, before any case
    for scene, cases in plan(args, seeds).items():
        started = time.time()
        if scene == "two_views":
            run_two_views(results, pair, sources, cases)
        elif scene == "interactive":
            run_interactive(results, pair, sources, cases)
        elif scene == "glyphs":
            run_glyphs(results, pair, sources, cases)
        else:
            run_pair(results, pair, sources, scene, cases)
        print(f"{scene}: {len(cases)} case(s) in {time.time() - started:.1f} s", flush=True)
    if results.root:
        results.summary()
        results.checks.finish()


if __name__ == "__main__":
    # ParaView's ProgrammableFilter (the fewer_ranks scene) runs "from numpy import *" and
    # numpy_interface's "algorithms import *" in __main__, which in pvbatch is this script's own
    # namespace on rank 0: it would rebind save, max, abs... So run the functions from a module,
    # loaded by path (Testing/Render, on sys.path, has a check_random_cameras.py of its own).
    import importlib.util
    spec = importlib.util.spec_from_file_location("pv_random_cameras", os.path.abspath(__file__))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main()
