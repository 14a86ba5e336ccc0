"""The CT scenes the ParaView tests render, identically in SLICRenderView and RenderView.

Imported by the pvbatch and pvpython test scripts; needs paraview.simple, so it runs inside
ParaView's own Python.
"""
import math
import os
import sys

from paraview import simple
from paraview.modules.vtkRemotingCore import vtkProcessModule
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Render"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Common"))
import checks  # noqa: E402
import image_difference  # noqa: E402

SIZE = [320, 320]
ALGORITHMS = ["SLIC", "BinarySwap", "DirectSend", "RadixK"]
# The view's settable properties, whose values the server's view reports as <name>Info.
SETTINGS = ("CompositingAlgorithm", "ActivePixelEncoding", "FootprintCheck", "AssignmentRule", "RadixK",
            "MarginPixels", "Compression")
# What check_refused_values leaves set: DirectSend, encoded, checked, the other options' defaults.
SETTINGS_AFTER_REFUSALS = dict(zip(SETTINGS, (2, 1, 1, 1, 8, 1, 0)))
# The last frame's phases on its slowest rank, as LastScheduleTime, ...
PHASES = ("Schedule", "Exchange", "Blend", "Collect")

# Soft tissue faint, bone bright: the transfer function of Documentation/Examples/parallel_volume.py.
CT_POINTS = [(-1024, (0, 0, 0), 0.0), (-300, (0.55, 0.25, 0.15), 0.0), (100, (0.88, 0.60, 0.50), 0.08),
             (400, (1.0, 0.95, 0.85), 0.4), (2986, (1.0, 1.0, 1.0), 0.9)]


def open_ct(path):
    reader = simple.XMLImageDataReader(FileName=[path])
    reader.PointArrayStatus = ["density"]
    reader.UpdatePipeline()
    return reader


def connect(port, plugin):
    """A pvpython client's connection to the test's pvserver on port, with the plugin loaded on
    both sides and every render on the server."""
    simple.Connect("localhost", port)
    simple.LoadPlugin(plugin, remote=True)
    simple.LoadPlugin(plugin, remote=False)
    simple.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0


def new_view(kind, reference=True):
    """A view of the tests' size; RenderView is their IceT reference unless reference is False."""
    if kind == "RenderView" and reference:
        settings = simple.GetSettingsProxy("SLIC")
        if settings is not None and settings.CompositeEveryRenderViewWithSLIC:
            raise RuntimeError("RenderView is the tests' IceT reference, but the SLIC settings composite every"
                               " render view with SLIC (the user's settings? pvbatch --dr skips them)")
    view = simple.CreateView(kind)
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.Background = [0.32, 0.34, 0.43]
    if view.GetProperty("FootprintCheck") is not None:
        view.FootprintCheck = 1  # every test proves the cuts hold what each rank drew
    return view


def show_volume(view, reader):
    display = simple.Show(reader, view)
    display.Representation = "Volume"
    simple.ColorBy(display, ("POINTS", "density"))
    color = simple.GetColorTransferFunction("density")
    color.RGBPoints = [v for value, rgb, _ in CT_POINTS for v in (value, *rgb)]
    opacity = simple.GetOpacityTransferFunction("density")
    opacity.Points = [v for value, _, alpha in CT_POINTS for v in (value, alpha, 0.5, 0.0)]
    return display


def show_bone_surface(view, reader):
    """An opaque isosurface: no ordered compositing, so the view composites by depth."""
    contour = simple.Contour(Input=reader, ContourBy=["POINTS", "density"], Isosurfaces=[400.0])
    display = simple.Show(contour, view)
    display.Representation = "Surface"
    simple.ColorBy(display, None)
    display.DiffuseColor = [0.95, 0.9, 0.8]
    return display


def all_reduce(values, op):
    """values (floats) reduced element by element over every rank with op (vtkCommunicator.MIN_OP,
    MAX_OP, SUM_OP); collective over the global controller."""
    send, receive = vtkDoubleArray(), vtkDoubleArray()
    for value in values:
        send.InsertNextValue(value)
    receive.SetNumberOfTuples(len(values))
    vtkMultiProcessController.GetGlobalController().AllReduce(send, receive, op)
    return [receive.GetValue(i) for i in range(len(values))]


def whole_bounds(source):
    """The bounds of the source's data on every rank. With pvbatch --symmetric every rank runs the
    script and a proxy's data information is that rank's piece only, so the pieces' bounds are
    reduced over the ranks; otherwise the data information is already gathered from all of them."""
    bounds = list(source.GetDataInformation().GetBounds())
    module = vtkProcessModule.GetProcessModule()
    controller = vtkMultiProcessController.GetGlobalController()
    if not module.GetSymmetricMPIMode() or controller is None or controller.GetNumberOfProcesses() < 2:
        return bounds
    # The high ends negated, so that one MIN reduction gives both; a rank without data (its
    # bounds uninitialized, low above high) gives +inf to both.
    empty = any(bounds[2 * a] > bounds[2 * a + 1] for a in range(3))
    local = [math.inf if empty else value if i % 2 == 0 else -value for i, value in enumerate(bounds)]
    whole = all_reduce(local, vtkCommunicator.MIN_OP)
    return [value if i % 2 == 0 else -value for i, value in enumerate(whole)]


def place_camera(view, reader):
    """An oblique view of the whole volume, so that the ranks' blocks overlap on screen."""
    bounds = whole_bounds(reader)
    center = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    a, e = math.radians(30), math.radians(20)
    direction = (math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e))
    distance = radius / math.sin(math.radians(15))
    view.CameraFocalPoint = center
    view.CameraPosition = [center[i] + distance * direction[i] for i in range(3)]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30
    view.CameraParallelProjection = 0


def save(view, path):
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=SIZE)
    return path


def statistics(view):
    """The SLIC view's information properties, fetched from the server's root."""
    view.UpdatePropertyInformation()
    return {
        "time": view.GetPropertyValue("LastCompositeTime"),
        "bytes": view.GetPropertyValue("LastBytesSent"),
        "into_host": view.GetPropertyValue("LastBytesIntoHost"),
        "error": view.GetPropertyValue("LastCompositingError"),
        "parallel": view.GetPropertyValue("CompositesInParallel"),
        "status": view.GetPropertyValue("LastFrameStatus"),
        "fallbacks": view.GetPropertyValue("FallbackCount"),
        "outside_footprint": view.GetPropertyValue("LastPixelsOutsideFootprint"),
        "property_error": view.GetPropertyValue("LastPropertyError"),
        "settings": {name: view.GetPropertyValue(name + "Info") for name in SETTINGS},
        "phases": {name: view.GetPropertyValue(f"Last{name}Time") for name in PHASES},
    }


def check_phases(checks, stats, what):
    """The slowest rank's phases: none negative, some time spent, and together no more than the
    frame's compositing time, which holds them and the agreement (1 microsecond for rounding)."""
    phases = stats["phases"]
    total = sum(phases.values())
    checks.expect(min(phases.values()) >= 0 and 0 < total <= stats["time"] + 1e-6,
                  f"{what}: phases {phases} add up to {total:.6f} s, within the {stats['time']:.6f} s composite")


def radix_k_rounds(ranks, k):
    """Radix-k's rounds, as the compositor factors the ranks (Compositor/strategy/RadixKStrategy.cxx)."""
    primes, n, p = [], ranks, 2
    while p * p <= n:
        while n % p == 0:
            primes.append(p)
            n //= p
        p += 1
    if n > 1:
        primes.append(n)
    rounds = []
    for prime in sorted(primes, reverse=True):
        fits = next((i for i, r in enumerate(rounds) if r * prime <= k), None)
        if fits is None:
            rounds.append(prime)
        else:
            rounds[fits] *= prime
    return rounds


def check_compositing_options(checks, view, reference, out, what, ranks):
    """Each compositing option set to values in its domain: the server's view must hold it
    (<name>Info), the frame must composite (status 0, no error, sound phases) into RenderView's
    image, and the bytes must move as the option says: the host-aware rule changes the traffic and
    sends no more into the host than the paper's (in total it may send more: 4 ranks here); radix-k's
    k changes the encoded bytes exactly when it changes the rounds, and never the dense bytes (every
    factorization sends 1 - 1/P of each image); compression sends fewer dense bytes; a wider margin
    sends more dense bytes."""

    def frame(label, **settings):
        for name, value in settings.items():
            setattr(view, name, value)
        path = save(view, os.path.join(out, f"option-{label}.png"))
        stats = statistics(view)
        held = {name: view.SMProxy.GetProperty(name).GetElement(0) for name in settings}  # enums as numbers
        label = f"{what}: {label}"
        checks.expect(all(stats["settings"][name] == value for name, value in held.items()),
                      f"{label}: the server's view holds {stats['settings']}")
        checks.expect(stats["status"] == 0 and stats["error"] == "" and stats["property_error"] == "" and
                      stats["bytes"] > 0, f"{label}: composited (status {stats['status']}, error {stats['error']!r},"
                      f" {stats['bytes']} bytes, refusal {stats['property_error']!r})")
        check_phases(checks, stats, label)
        checks.same_image(path, reference, label + " against RenderView")
        return stats

    # Uncompressed while bytes are compared: Auto, the default, may choose a codec from frame to frame.
    paper = frame("slic-paper", CompositingAlgorithm="SLIC", ActivePixelEncoding=1, AssignmentRule="Paper",
                  Compression="Off")
    host_aware = frame("slic-host-aware", AssignmentRule="HostAware")
    checks.expect((host_aware["bytes"], host_aware["into_host"]) != (paper["bytes"], paper["into_host"]) and
                  host_aware["into_host"] <= paper["into_host"],
                  f"{what}: host-aware sends {host_aware['bytes']} bytes, {host_aware['into_host']} into the host;"
                  f" the paper's rule {paper['bytes']}, {paper['into_host']}")

    rounds = {k: radix_k_rounds(ranks, k) for k in (2, 8)}
    for encoding in (1, 0):
        radix = {k: frame(f"radix-k{k}-rle{encoding}", CompositingAlgorithm="RadixK", ActivePixelEncoding=encoding,
                          RadixK=k) for k in rounds}
        differ = rounds[2] != rounds[8] and encoding == 1
        checks.expect((radix[2]["bytes"] != radix[8]["bytes"]) == differ,
                      f"{what}: radix-k, encoding {encoding}: rounds {rounds[2]} sent {radix[2]['bytes']} bytes,"
                      f" rounds {rounds[8]} {radix[8]['bytes']} ({'different' if differ else 'the same'} expected)")

    dense = frame("slic-dense", CompositingAlgorithm="SLIC", ActivePixelEncoding=0)
    for codec in ("LZ4", "Zstd"):
        compressed = frame(f"slic-{codec}", Compression=codec)
        checks.expect(compressed["bytes"] < dense["bytes"],
                      f"{what}: {codec} sent {compressed['bytes']} bytes, {dense['bytes']} uncompressed")
    frame("slic-auto", Compression="Auto")
    wide = frame("slic-margin4", Compression="Off", MarginPixels=4)
    checks.expect(wide["bytes"] > dense["bytes"],
                  f"{what}: a 4-pixel margin sent {wide['bytes']} dense bytes, 1 pixel {dense['bytes']}")
    frame("defaults", ActivePixelEncoding=0, AssignmentRule="HostAware", RadixK=8, MarginPixels=1, Compression="Auto")


def check_refused_values(checks, view, refused, reference, out, what):
    """Each (property, value) in refused, set through the raw property past its domain, must be
    refused by the view (LastPropertyError, from the server's root) and change nothing: the
    server's settings, the bytes (DirectSend's, dense, depend only on the size: ActivePixelEncoding
    taken as true would send fewer) and the image, against reference. Values the domain accepts
    must then take and clear the refusal."""
    view.CompositingAlgorithm = "DirectSend"
    view.ActivePixelEncoding = 0
    view.Compression = "Off"  # so that the bytes say what was sent: Auto may choose a codec per frame
    view.FootprintCheck = 0  # so that 3 taken as true would show
    simple.Render(view)
    before = statistics(view)
    for name, value in refused:
        label = f"{what}: raw {name} {value}"
        view.GetProperty(name).SetElement(0, value)
        view.UpdateVTKObjects()
        path = save(view, os.path.join(out, f"refused-{name}-{value}.png"))
        stats = statistics(view)
        checks.expect(f"{name} {value} is not one of" in stats["property_error"],
                      f"{label}: refused ({stats['property_error']!r})")
        checks.expect(stats["settings"] == before["settings"], f"{label}: the server's view kept {stats['settings']}")
        checks.expect(stats["bytes"] == before["bytes"] and stats["status"] == 0 and stats["error"] == "",
                      f"{label}: composited as before ({stats['bytes']} bytes, {before['bytes']} before;"
                      f" status {stats['status']}, error {stats['error']!r})")
        checks.same_image(path, reference, label + " against RenderView")
    view.CompositingAlgorithm = "DirectSend"
    view.FootprintCheck = 1
    view.ActivePixelEncoding = 1
    view.AssignmentRule = "HostAware"
    view.RadixK = 8
    view.MarginPixels = 1
    view.Compression = "Off"
    simple.Render(view)
    stats = statistics(view)
    checks.expect(stats["property_error"] == "" and stats["settings"] == SETTINGS_AFTER_REFUSALS,
                  f"{what}: values in the domain take ({stats['settings']}) and clear the refusal"
                  f" ({stats['property_error']!r})")
    checks.expect(0 < stats["bytes"] < before["bytes"], f"{what}: encoded, {stats['bytes']} bytes")


class Checks(checks.Checks):
    """With the image comparison against RenderView or a baseline."""

    def same_image(self, result, reference, what, mean=0.5, beyond=0.002):
        if not os.path.exists(reference):
            self.expect(False, f"{what}: no reference image {reference}")
            return
        difference, share = image_difference.difference(image_difference.load_png(result),
                                                        image_difference.load_png(reference))
        ok = difference <= mean and share <= beyond
        message = (f"{what}: mean difference {difference:.3f} (at most {mean}), "
                   f"{100 * share:.3f}% of pixels beyond 16 levels (at most {100 * beyond:.1f}%)")
        if not ok and difference != float("inf"):
            import random_scenes  # imported here: it imports this module
            message += "; images {}, {}, {}".format(result, reference, random_scenes.write_difference(
                result, reference, result[:-4] + "-difference.png"))
        self.expect(ok, message)

    def finish(self):
        """Raises on any failure. pvbatch must not call sys.exit: it would skip MPI_Finalize, and
        mpiexec would report the run as failed whatever its status."""
        if self.failures:
            raise RuntimeError(f"{len(self.failures)} check(s) failed: " + "; ".join(self.failures))
        print("all checks passed", flush=True)
