"""SLICRenderView in pvbatch against ParaView's RenderView (IceT) and a baseline.

    mpiexec -n N pvbatch --force-offscreen-rendering check_pvbatch.py --plugin SLIC.so \
        --data ct.vti --baselines DIR --out DIR [--make-baseline]

The CT volume (ordered compositing) in SLICRenderView with each algorithm, with and without
active-pixel encoding, must match the same scene in RenderView and the baseline
pv-ct-np<N>.png, also with a still-render image reduction factor of 3; the opaque bone
isosurface (z-buffer compositing) must match RenderView. The view's statistics must show a
composited frame on every run. Every compositing option is set in its domain and past it.
"""
import argparse
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from paraview import simple  # noqa: E402
from paraview.modules.vtkRemotingCore import vtkProcessModule  # noqa: E402


def render(kind, reader, show, path, configure=lambda view: None):
    view = pv_scene.new_view(kind)
    configure(view)
    show(view, reader)
    pv_scene.place_camera(view, reader)
    pv_scene.save(view, path)
    return view


def check_statistics(checks, view, what, ranks):
    stats = pv_scene.statistics(view)
    checks.expect(stats["error"] == "", f"{what}: no compositing error ({stats['error']!r})")
    checks.expect(stats["parallel"] == 1, f"{what}: the view composites in parallel")
    checks.expect(stats["status"] == 0 and stats["outside_footprint"] == 0,
                  f"{what}: composited by the chosen strategy (status {stats['status']}), "
                  f"{stats['outside_footprint']} drawn pixels outside the footprints")
    checks.expect(stats["bytes"] > 0 and stats["into_host"] > 0 and stats["time"] > 0,
                  f"{what}: {stats['bytes']} bytes sent, {stats['into_host']} into the host on {ranks} ranks"
                  f" in {stats['time']:.4f} s")
    pv_scene.check_phases(checks, stats, what)
    return stats


def check_volume(checks, reader, args, ranks):
    icet = render("RenderView", reader, pv_scene.show_volume, os.path.join(args.out, f"icet-ct-np{ranks}.png"))
    simple.Delete(icet)
    baseline = os.path.join(args.baselines, f"pv-ct-np{ranks}.png")
    view = render("SLICRenderView", reader, pv_scene.show_volume, os.path.join(args.out, "unused.png"))
    bytes_sent = {}
    for algorithm in pv_scene.ALGORITHMS:
        for encoding in (1, 0):
            what = f"volume, {algorithm}, encoding {encoding}, {ranks} ranks"
            view.CompositingAlgorithm = algorithm
            view.ActivePixelEncoding = encoding
            path = pv_scene.save(view, os.path.join(args.out, f"slic-ct-np{ranks}-{algorithm}-rle{encoding}.png"))
            if args.make_baseline and algorithm == "SLIC" and encoding == 1:
                shutil.copyfile(path, baseline)
            checks.same_image(path, os.path.join(args.out, f"icet-ct-np{ranks}.png"), what + " against RenderView")
            checks.same_image(path, baseline, what + " against the baseline")
            bytes_sent[(algorithm, encoding)] = check_statistics(checks, view, what, ranks)["bytes"]
    # Bytes are reported, not asserted: which algorithm sends least depends on the view and the rank count.
    print("bytes sent (encoded, dense):", ", ".join(
        f"{a} {bytes_sent[(a, 1)]}, {bytes_sent[(a, 0)]}" for a in pv_scene.ALGORITHMS), flush=True)
    simple.Delete(view)


def check_reduced_image(checks, reader, args, ranks):
    """Still renders with an image reduction factor. At 3, which does not divide the view, the
    captured image is a pixel smaller than the renderer's rounded size and the compositer must
    take the captured one; IceT pastes its own, rounded, size, so against IceT only factor 2 is
    held to the usual thresholds, and factor 3 is held to them against another strategy."""
    for factor in (2, 3):
        reduce = lambda view: setattr(view, "StillRenderImageReductionFactor", factor)
        icet_path = os.path.join(args.out, f"icet-ct-np{ranks}-reduced{factor}.png")
        simple.Delete(render("RenderView", reader, pv_scene.show_volume, icet_path, reduce))
        paths = {}
        for algorithm in ("SLIC", "DirectSend"):
            what = f"volume, {algorithm}, image reduced {factor}x, {ranks} ranks"
            paths[algorithm] = os.path.join(args.out, f"slic-ct-np{ranks}-{algorithm}-reduced{factor}.png")
            view = render("SLICRenderView", reader, pv_scene.show_volume, paths[algorithm],
                          lambda v: (reduce(v), setattr(v, "CompositingAlgorithm", algorithm)))
            check_statistics(checks, view, what, ranks)
            simple.Delete(view)
        what = f"volume, SLIC, image reduced {factor}x, {ranks} ranks"
        if factor == 2:
            checks.same_image(paths["SLIC"], icet_path, what + " against RenderView")
        else:
            checks.same_image(paths["SLIC"], paths["DirectSend"], what + " against DirectSend")
            checks.same_image(paths["SLIC"], icet_path, what + " against RenderView (a pixel's resampling)",
                              mean=4.0, beyond=0.06)


def check_opaque(checks, reader, args, ranks):
    icet_path = os.path.join(args.out, f"icet-bone-np{ranks}.png")
    simple.Delete(render("RenderView", reader, pv_scene.show_bone_surface, icet_path))
    for algorithm in pv_scene.ALGORITHMS:
        what = f"opaque isosurface, {algorithm}, {ranks} ranks"
        path = os.path.join(args.out, f"slic-bone-np{ranks}-{algorithm}.png")
        view = render("SLICRenderView", reader, pv_scene.show_bone_surface, path,
                      lambda v: setattr(v, "CompositingAlgorithm", algorithm))
        checks.same_image(path, icet_path, what + " against RenderView")
        check_statistics(checks, view, what, ranks)
        simple.Delete(view)


def check_past_the_pole(checks, reader, args, ranks):
    """Elevation(60) twice on the vtkCamera passes the pole: the view-up vtkCamera keeps is then on
    the wrong side of the view it renders, and the ranks that rebuild the camera from it render
    another view (RenderView composites those as they are). SLICRenderView sends the view-up the
    root renders with, so its image must be RenderView's after OrthogonalizeViewUp."""
    def moved(kind, orthogonalize):
        view = pv_scene.new_view(kind)
        pv_scene.show_volume(view, reader)
        simple.Render(view)
        pv_scene.place_camera(view, reader)
        simple.Render(view)
        camera = view.GetActiveCamera()
        camera.Elevation(60)
        camera.Elevation(60)
        if orthogonalize:
            camera.OrthogonalizeViewUp()
        return view
    icet_path = os.path.join(args.out, f"icet-ct-np{ranks}-pole.png")
    view = moved("RenderView", True)
    pv_scene.save(view, icet_path)
    simple.Delete(view)
    view = moved("SLICRenderView", False)
    path = pv_scene.save(view, os.path.join(args.out, f"slic-ct-np{ranks}-pole.png"))
    check_statistics(checks, view, "volume past the pole", ranks)
    checks.same_image(path, icet_path, "volume past the pole against RenderView with the view-up orthogonalized")
    simple.Delete(view)


def check_compositing_options(checks, reader, args, ranks):
    """AssignmentRule, RadixK, Compression and MarginPixels in their domains: each held, each frame
    RenderView's image, the bytes as each option says (pv_scene.check_compositing_options); on 4
    ranks radix-k's k = 2 makes two rounds where 8 makes one, and must change the bytes."""
    view = render("SLICRenderView", reader, pv_scene.show_volume, os.path.join(args.out, "unused.png"))
    pv_scene.check_compositing_options(checks, view, os.path.join(args.out, f"icet-ct-np{ranks}.png"), args.out,
                                       f"volume, {ranks} ranks", ranks)
    simple.Delete(view)


def check_refused_values(checks, reader, args, ranks):
    """CompositingAlgorithm 7, ActivePixelEncoding 5, FootprintCheck 3, AssignmentRule 5, RadixK 1,
    MarginPixels -1 and Compression 7 through the raw properties: each refused (the root's
    LastPropertyError), the view's settings kept, and the image RenderView's.
    check_client_server_properties.py reads every server rank's errors."""
    from check_client_server_properties import REFUSED  # the client-server test sets the same values
    view = render("SLICRenderView", reader, pv_scene.show_volume, os.path.join(args.out, "unused.png"))
    pv_scene.check_refused_values(checks, view, REFUSED, os.path.join(args.out, f"icet-ct-np{ranks}.png"), args.out,
                                  f"volume, {ranks} ranks")
    simple.Delete(view)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    parser.add_argument("--baselines", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--make-baseline", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = pv_scene.open_ct(args.data)
    checks = pv_scene.Checks()
    check_volume(checks, reader, args, ranks)
    check_reduced_image(checks, reader, args, ranks)
    check_opaque(checks, reader, args, ranks)
    check_past_the_pole(checks, reader, args, ranks)
    check_compositing_options(checks, reader, args, ranks)
    check_refused_values(checks, reader, args, ranks)
    checks.finish()


if __name__ == "__main__":
    main()
