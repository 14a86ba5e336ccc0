# script-version: 2.0
"""A ParaView 5.11 Catalyst pipeline ("script v2"): the simulation's volume rendered with SLIC.

Loaded by the simulation's adaptor (catalyst_simulation.py: paraview.catalyst.bridge.add_pipeline
with version 2). Every rank imports this module (Catalyst runs ParaView in symmetric batch mode).

Set through the environment (catalyst_simulation.py sets them from its own options):
  SLIC_CATALYST_VIEW       SLICRenderView (default) or RenderView (ParaView's, composited by IceT)
  SLIC_CATALYST_PLUGIN     the path of SLIC.so, which every rank loads here for SLICRenderView
                           (unset: PV_PLUGIN_PATH must have loaded it)
  SLIC_CATALYST_ALGORITHM  the SLIC view's CompositingAlgorithm (default SLIC)
  SLIC_CATALYST_OUT        the directory the images go to (default: the working directory)
  SLIC_CATALYST_EVERY      render every N time steps (default 5)
  SLIC_CATALYST_SIZE       the image size, WxH (default 320x320)
  SLIC_CATALYST_FOOTPRINT_CHECK  1: the SLIC view's FootprintCheck

The images are written by a PNG extractor (what SaveExtracts and a Catalyst run use), named
view_<timestep>.png. For the SLIC view, rank 0 also appends each rendered step's compositing
statistics to slic_statistics.csv in the same directory.
"""
import csv
import math
import os

import paraview
from paraview import catalyst, servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

paraview.simple._DisableFirstRenderCameraReset()  # the camera below is the one every image uses

VIEW = os.environ.get("SLIC_CATALYST_VIEW", "SLICRenderView")
PLUGIN = os.environ.get("SLIC_CATALYST_PLUGIN", "")
OUT = os.environ.get("SLIC_CATALYST_OUT", os.getcwd())
EVERY = int(os.environ.get("SLIC_CATALYST_EVERY", "5"))
SIZE = [int(v) for v in os.environ.get("SLIC_CATALYST_SIZE", "320x320").split("x")]

if VIEW == "SLICRenderView":
    # SLICRenderView comes from the SLIC plugin. Every rank runs this script, and LoadPlugin with
    # remote=False loads the plugin into the rank that calls it: so every rank loads it. Without
    # SLIC_CATALYST_PLUGIN the plugin must already be loaded: Catalyst loads the plugins that
    # PV_PLUGIN_PATH or PV_PLUGIN_CONFIG_FILE name when the adaptor initialises.
    if PLUGIN:
        LoadPlugin(PLUGIN, remote=False, ns=globals())
    if not servermanager.ProxyManager().GetProxyDefinitionManager().HasDefinition("views", VIEW):
        raise RuntimeError("SLICRenderView is not defined: set SLIC_CATALYST_PLUGIN to the path of SLIC.so, "
                           "or PV_PLUGIN_PATH to its directory")

# The simulation's grid, by the name the adaptor gave it (bridge.coprocess(..., name="input")).
producer = TrivialProducer(registrationName="input")

view = CreateView(VIEW)
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.Background = [0.32, 0.34, 0.43]
if VIEW == "SLICRenderView":
    view.CompositingAlgorithm = os.environ.get("SLIC_CATALYST_ALGORITHM", "SLIC")
    view.FootprintCheck = int(os.environ.get("SLIC_CATALYST_FOOTPRINT_CHECK", "0"))

display = Show(producer, view)
display.Representation = "Volume"
ColorBy(display, ("POINTS", "blobs"))
color = GetColorTransferFunction("blobs")
color.AutomaticRescaleRangeMode = "Never"  # the same colours for every time step
color.RGBPoints = [0.0, 0.10, 0.20, 0.60, 0.2, 0.20, 0.65, 0.75, 0.6, 0.95, 0.55, 0.20, 1.2, 1.0, 0.95, 0.70]
opacity = GetOpacityTransferFunction("blobs")
opacity.Points = [0.0, 0.0, 0.5, 0.0, 0.2, 0.02, 0.5, 0.0, 0.5, 0.15, 0.5, 0.0, 1.2, 0.7, 0.5, 0.0]
display.ScalarOpacityUnitDistance = 0.02

png = CreateExtractor("PNG", view, registrationName="PNG")
png.Trigger = "TimeStep"
png.Trigger.Frequency = EVERY
png.Writer.FileName = "view_{timestep:06d}.png"
png.Writer.ImageResolution = SIZE

options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY
options.ExtractsOutputDirectory = OUT


def domain_bounds():
    """The bounds of the whole domain. In Catalyst (symmetric batch mode) a proxy's data
    information is this rank's piece only, not gathered from every rank as in pvbatch: reduce it."""
    local = producer.GetDataInformation().GetBounds()
    controller = vtkMultiProcessController.GetGlobalController()
    low, high = vtkDoubleArray(), vtkDoubleArray()
    mins, maxs = vtkDoubleArray(), vtkDoubleArray()
    for array, values in ((low, local[0::2]), (high, local[1::2])):
        array.SetNumberOfTuples(3)
        for i, value in enumerate(values):
            array.SetValue(i, value)
    controller.AllReduce(low, mins, vtkCommunicator.MIN_OP)
    controller.AllReduce(high, maxs, vtkCommunicator.MAX_OP)
    return [b for a in range(3) for b in (mins.GetValue(a), maxs.GetValue(a))]


def place_camera():
    """An oblique view of the domain, so that the ranks' slabs overlap on screen."""
    bounds = domain_bounds()
    center = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    a, e = math.radians(30), math.radians(25)
    direction = (math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e))
    distance = radius / math.sin(math.radians(14))
    view.CameraFocalPoint = center
    view.CameraPosition = [center[i] + distance * direction[i] for i in range(3)]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30
    view.CameraParallelProjection = 0


_rendered = []  # the time step whose image the extractor wrote, its statistics not yet recorded
_written = []  # the time steps recorded in slic_statistics.csv
STATISTICS = ["LastCompositeTime", "LastBytesSent", "LastBytesIntoHost", "LastFrameStatus", "CompositesInParallel",
              "LastPixelsOutsideFootprint", "FallbackCount", "LastCompositingError"]


def record_statistics():
    """The SLIC view's statistics of its last frame: printed, and a row of slic_statistics.csv
    per rendered step (rank 0; the file is rewritten by each run)."""
    if VIEW != "SLICRenderView" or not _rendered:
        return
    view.UpdatePropertyInformation()
    row = [_rendered.pop()] + [view.GetPropertyValue(name) for name in STATISTICS]
    if vtkMultiProcessController.GetGlobalController().GetLocalProcessId() == 0:
        first = not _written
        with open(os.path.join(OUT, "slic_statistics.csv"), "w" if first else "a", newline="") as stream:
            writer = csv.writer(stream)
            if first:
                writer.writerow(["timestep"] + STATISTICS)
            writer.writerow(row)
        _written.append(row[0])
        print("catalyst: " + ", ".join(f"{n} {v}" for n, v in zip(["timestep"] + STATISTICS, row)), flush=True)


def catalyst_execute(info):
    # Called on the steps the global trigger selects, before the extractor renders and writes.
    # The previous image's statistics are read here: by now that frame has been composited.
    record_statistics()
    place_camera()
    _rendered.append(info.timestep)


def catalyst_finalize():
    record_statistics()
