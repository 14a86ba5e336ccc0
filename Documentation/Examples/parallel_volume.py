#!/usr/bin/python3
"""Sort-last parallel volume rendering of the CT (or MRI) volume, composited by SLIC or a baseline.

    mpiexec -n 4 /usr/bin/python3 parallel_volume.py --algorithm slic --size 1024x1024 --output out.png

Each rank loads the volume, extracts its block of a regular decomposition, renders it offscreen
with vtkSmartVolumeMapper over a transparent background, and hands the premultiplied RGBA image to
the compositer, which leaves the final image on rank 0. Rank 0 writes it (over black) as a PNG and
every frame's statistics are printed. With one rank the whole volume is rendered serially: the
reference the composited images are compared with.

Needs the build's Python package on PYTHONPATH (build/lib/python3/dist-packages) or SLIC
installed, the volumes extracted by `./slic build` (build/Data), and an X display
(xvfb-run -a -s -noreset).
"""
import argparse
import math
import os
import sys

from mpi4py import MPI  # noqa: F401  (initialises MPI before VTK's controller)

import slic
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkParallelMPI import vtkMPIController
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper
from vtkmodules.vtkCommonDataModel import vtkImageData
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)

COMPOSITERS = {
    "slic": slic.vtkSLICCompositer,
    "direct-send": slic.vtkDirectSendCompositer,
    "binary-swap": slic.vtkBinarySwapCompositer,
    "radix-k": slic.vtkRadixKCompositer,
}
COMPRESSIONS = {
    "off": slic.vtkSLICStrategyCompositer.COMPRESSION_OFF,
    "lz4": slic.vtkSLICStrategyCompositer.COMPRESSION_LZ4,
    "zstd": slic.vtkSLICStrategyCompositer.COMPRESSION_ZSTD,
    "auto": slic.vtkSLICStrategyCompositer.COMPRESSION_AUTO,
}
DEFAULT_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "Data")


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--algorithm", choices=sorted(COMPOSITERS), default="slic")
    parser.add_argument("--size", default="512x512", help="WxH")
    parser.add_argument("--output", help="PNG written by rank 0")
    parser.add_argument("--volume", choices=["ct", "mri"], default="ct")
    parser.add_argument("--data", default=os.environ.get("SLIC_DATA", DEFAULT_DATA), help="directory of ct.vti, mri.vti")
    parser.add_argument("--view", type=int, default=0, help="which of the fixed views (0-5)")
    parser.add_argument("--rle", action="store_true", help="active-pixel encoding")
    parser.add_argument("--compression", choices=list(COMPRESSIONS), default="auto",
                        help="lossless compression of every message")
    parser.add_argument("--frames", type=int, default=1)
    args = parser.parse_args()
    try:
        args.width, args.height = (int(v) for v in args.size.split("x"))
    except ValueError:
        parser.error(f"--size must be WxH, not {args.size}")
    return args


def split(extent, blocks):
    """A k-d decomposition of a point extent: halve the longest axis, blocks sharing a plane."""
    if blocks == 1:
        return [extent]
    lengths = [extent[2 * a + 1] - extent[2 * a] for a in range(3)]
    axis = lengths.index(max(lengths))
    lower = blocks // 2
    cut = extent[2 * axis] + (lengths[axis] * lower) // blocks
    first, second = list(extent), list(extent)
    first[2 * axis + 1] = cut
    second[2 * axis] = cut
    return split(first, lower) + split(second, blocks - lower)


def transfer_functions(volume, scalar_range):
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    if volume == "ct":  # soft tissue faint, bone bright
        for value, rgb, alpha in [(-1024, (0, 0, 0), 0.0), (-300, (0.55, 0.25, 0.15), 0.0),
                                  (100, (0.88, 0.60, 0.50), 0.08), (400, (1.0, 0.95, 0.85), 0.4),
                                  (2986, (1.0, 1.0, 1.0), 0.9)]:
            color.AddRGBPoint(value, *rgb)
            opacity.AddPoint(value, alpha)
    else:
        low, high = scalar_range
        for t, rgb, alpha in [(0.0, (0, 0, 0), 0.0), (0.25, (0.6, 0.3, 0.2), 0.02), (0.6, (0.9, 0.8, 0.7), 0.15),
                              (1.0, (1, 1, 1), 0.5)]:
            color.AddRGBPoint(low + t * (high - low), *rgb)
            opacity.AddPoint(low + t * (high - low), alpha)
    return color, opacity


def place_camera(renderer, bounds, view):
    """One of six fixed views of the whole volume, the same on every rank."""
    center = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    azimuth, elevation = [(30, 20), (120, -15), (210, 40), (300, 5), (75, 70), (165, -60)][view % 6]
    a, e = math.radians(azimuth), math.radians(elevation)
    direction = (math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e))
    camera = renderer.GetActiveCamera()
    camera.SetViewAngle(30)
    distance = radius / math.sin(math.radians(15)) * 1.05
    camera.SetFocalPoint(*center)
    camera.SetPosition(*[center[i] + distance * direction[i] for i in range(3)])
    camera.SetViewUp(0, 0, 1) if abs(direction[2]) < 0.9 else camera.SetViewUp(0, 1, 0)
    renderer.ResetCameraClippingRange(bounds)  # the whole volume's, so that every rank agrees


class BlockRenderer:
    """One rank's block of a volume, rendered offscreen over a transparent background."""

    def __init__(self, path, volume_kind, rank, ranks, width, height):
        reader = vtkXMLImageDataReader()
        reader.SetFileName(path)
        reader.Update()
        self.whole = reader.GetOutput()
        voi = vtkExtractVOI()
        voi.SetInputData(self.whole)
        voi.SetVOI(*split(list(self.whole.GetExtent()), ranks)[rank])
        voi.Update()
        self.piece = vtkImageData()
        self.piece.ShallowCopy(voi.GetOutput())
        self.width, self.height = width, height
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetAlphaBitPlanes(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(width, height)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.renderer.SetBackgroundAlpha(0.0)
        self.window.AddRenderer(self.renderer)
        mapper = vtkSmartVolumeMapper()
        mapper.SetInputData(self.piece)
        mapper.SetSampleDistance(0.5)
        mapper.SetAutoAdjustSampleDistances(0)
        prop = vtkVolumeProperty()
        color, opacity = transfer_functions(volume_kind, self.whole.GetScalarRange())
        prop.SetColor(color)
        prop.SetScalarOpacity(opacity)
        prop.SetInterpolationTypeToLinear()
        prop.ShadeOff()
        self.volume = vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)

    def bounds(self):
        return self.piece.GetBounds()

    def render(self, view, image):
        """Renders one of the fixed views into image (premultiplied RGBA, bottom row first)."""
        place_camera(self.renderer, self.whole.GetBounds(), view)
        self.window.Render()
        self.window.GetRGBACharPixelData(0, 0, self.width - 1, self.height - 1, 0, image)


def make_compositer(algorithm, controller, block, rle=False, compression="auto"):
    compositer = COMPOSITERS[algorithm]()
    compositer.SetController(controller)
    compositer.SetRenderer(block.renderer)
    compositer.SetLocalBounds(*block.bounds())
    compositer.OrderedCompositingOn()
    compositer.SetActivePixelEncoding(rle)
    compositer.SetCompression(COMPRESSIONS[compression])
    return compositer


def start_controller():
    controller = vtkMPIController()
    controller.Initialize()  # MPI is already initialised (mpi4py)
    controller.SetGlobalController(controller)
    return controller


def main():
    args = parse()
    controller = start_controller()
    rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    path = os.path.join(args.data, args.volume + ".vti")
    if not os.path.isfile(path) or not os.environ.get("DISPLAY"):
        if rank == 0:
            print(f"parallel_volume: error: needs {path} (./slic build extracts it) and an X display "
                  "(run under xvfb-run -a -s -noreset)", file=sys.stderr)
        return 1
    block = BlockRenderer(path, args.volume, rank, ranks, args.width, args.height)
    compositer = make_compositer(args.algorithm, controller, block, args.rle, args.compression)
    image, scratch = vtkUnsignedCharArray(), vtkUnsignedCharArray()
    for frame in range(args.frames):
        block.render(args.view, image)
        if ranks > 1:
            compositer.CompositeBuffer(image, None, scratch, None)
            if compositer.GetLastError():
                return 1
        if rank == 0:
            options = ("+rle" if args.rle else "") + ("" if args.compression == "off" else "+" + args.compression)
            print(f"frame {frame + 1}/{args.frames}: {args.algorithm}{options} on {ranks} ranks, "
                  f"{compositer.GetCompositeTime():.4f} s, {compositer.GetBytesSentTotal()} bytes sent, "
                  f"{compositer.GetBytesIntoHost()} into the host, {compositer.GetMessagesTotal()} messages",
                  flush=True)
    if rank == 0 and args.output:
        write_png(image, args.width, args.height, args.output)
    controller.Finalize(1)
    return 0


def write_png_rgb(pixels, width, height, path):
    """Writes an (N, 3) integer array of pixels, bottom row first, as a PNG."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    import numpy
    out = vtkImageData()
    out.SetDimensions(width, height, 1)
    out.GetPointData().SetScalars(numpy_to_vtk(numpy.ascontiguousarray(pixels, dtype=numpy.uint8), deep=True))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(out)
    writer.Write()


def write_png(rgba, width, height, path):
    """The premultiplied image over black, as RGB."""
    out = vtkImageData()
    out.SetDimensions(width, height, 1)
    rgb = vtkUnsignedCharArray()
    rgb.SetNumberOfComponents(3)
    rgb.SetNumberOfTuples(width * height)
    for c in range(3):
        rgb.CopyComponent(c, rgba, c)
    out.GetPointData().SetScalars(rgb)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(out)
    writer.Write()


if __name__ == "__main__":
    sys.exit(main())
