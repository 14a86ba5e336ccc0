#!/usr/bin/python3
"""The VTK compositers' own checks and their z-buffer drop-in use, without rendering.

Under mpiexec: every rank makes a synthetic RGBA image with depth. Bad calls (an array of the
wrong kind, a zBuf of two components, ordered compositing or bounds without a renderer, ordered
compositing on a background other than transparent black) must fail on every rank with the same
message, status FAILED, and an image on rank 0 that cannot pass for a rendering (the magenta and
black checkerboard), leaving the other ranks' pBuf alone. An out-of-range option leaves a sound
frame, so it must fall back to the reference strategy on every rank (status FELL_BACK, the reason
given) and still give the right image. Every valid call must give, on rank 0, the nearest-depth
merge that numpy computes from every rank's image.
"""
import sys

import numpy
from mpi4py import MPI

import slic
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray
from vtkmodules.vtkParallelMPI import vtkMPIController
from vtkmodules.vtkFiltersSources import vtkLineSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow, vtkSkybox
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window's implementation)

WIDTH, HEIGHT = 37, 23


def synthetic(rank, width=WIDTH, height=HEIGHT):
    """Rank r draws a disc of its own colour at its own depths; the rest is background. Other sizes
    than WIDTH x HEIGHT scale the disc."""
    sx, sy = width / WIDTH, height / HEIGHT
    y, x = numpy.mgrid[0:height, 0:width]
    inside = ((x - sx * (8 + 5 * rank)) / sx) ** 2 + ((y - sy * 11) / sy) ** 2 < 60
    color = numpy.zeros((height * width, 4), numpy.uint8)
    color[inside.ravel()] = (40 * rank + 20, 200 - 30 * rank, 90, 255)
    depth = numpy.ones(height * width, numpy.float32)
    depth[inside.ravel()] = (0.3 + 0.05 * rank + 0.001 * x.ravel()[inside.ravel()] / sx).astype(numpy.float32)
    return color, depth


def nearest_depth(images):
    """The z-buffer merge of (colour, depth) images: each pixel from the image nearest there."""
    depths = numpy.stack([d for _, d in images])
    colors = numpy.stack([c for c, _ in images])
    nearest = depths.argmin(axis=0)
    return colors[nearest, numpy.arange(depths.shape[1])], depths.min(axis=0)


def arrays(color, depth):
    pbuf = numpy_to_vtk(color, deep=True, array_type=None)
    zbuf = numpy_to_vtk(depth, deep=True)
    return pbuf, zbuf


def main():
    comm = MPI.COMM_WORLD
    rank, ranks = comm.Get_rank(), comm.Get_size()
    controller = vtkMPIController()
    controller.Initialize()  # not the global controller: each compositer is given it
    failures = []
    color, depth = synthetic(rank)

    everyone = comm.gather((color, depth), root=0)

    def expect_merge(name, compositer, pbuf, zbuf):
        if rank != 0:
            return
        expected_color, expected_depth = nearest_depth(everyone)
        if not numpy.array_equal(vtk_to_numpy(pbuf), expected_color):
            failures.append(f"{name}: the composited colour is not the nearest-depth merge")
        if not numpy.array_equal(vtk_to_numpy(zbuf), expected_depth):
            failures.append(f"{name}: the composited depth is not the nearest depth")
        if ranks > 1 and compositer.GetBytesIntoHost() == 0:
            failures.append(f"{name}: no bytes reached the host")

    def expect_error(name, compositer, pbuf, zbuf, text, marked_on_every_rank=False):
        host = rank == 0 or marked_on_every_rank
        before = vtk_to_numpy(pbuf).copy()
        compositer.SetGlobalWarningDisplay(0)
        compositer.CompositeBuffer(pbuf, zbuf, vtkUnsignedCharArray(), vtkFloatArray())
        error = compositer.GetLastError()
        if text not in error:
            failures.append(f"rank {rank}, {name}: expected '{text}', got '{error}'")
        if compositer.GetLastFrameStatus() != compositer.FAILED:
            failures.append(f"rank {rank}, {name}: status {compositer.GetLastFrameStatus()}, not FAILED")
        after = vtk_to_numpy(pbuf)
        if not host and not numpy.array_equal(before, after):
            failures.append(f"rank {rank}, {name}: the failed call changed a non-host pBuf")
        if host and after.shape[-1] >= 3 and not (tuple(after[0][:3]) == (255, 0, 255)
                                                       and tuple(after[16][:3]) == (0, 0, 0)):
            failures.append(f"{name}: the host's pBuf is not the error checkerboard: {after[0]}, {after[16]}")
        messages = comm.allgather(error)
        if len(set(messages)) != 1:
            failures.append(f"{name}: ranks report different errors: {messages}")

    def expect_status(name, compositer, pbuf, status, reason):
        compositer.SetGlobalWarningDisplay(0)
        compositer.CompositeBuffer(pbuf, vtkFloatArray(), vtkUnsignedCharArray(), vtkFloatArray())
        if compositer.GetLastFrameStatus() != status or compositer.GetLastError() or \
                reason not in compositer.GetLastFallbackReason():
            failures.append(f"rank {rank}, {name}: expected status {status}, got {compositer.GetLastFrameStatus()}, "
                            f"error '{compositer.GetLastError()}', reason '{compositer.GetLastFallbackReason()}'")

    radix = slic.vtkRadixKCompositer()
    radix.SetController(controller)
    radix.SetRadixK(1)
    radix.SetGlobalWarningDisplay(0)
    pbuf, zbuf = arrays(color, depth)
    radix.CompositeBuffer(pbuf, zbuf, vtkUnsignedCharArray(), vtkFloatArray())
    if radix.GetLastFrameStatus() != radix.FELL_BACK or radix.GetLastError() or \
            "RadixK must be at least 2" not in radix.GetLastFallbackReason() or radix.GetFallbackCount() != 1:
        failures.append(f"rank {rank}, RadixK 1: expected a fallback, got status {radix.GetLastFrameStatus()}, "
                        f"error '{radix.GetLastError()}', reason '{radix.GetLastFallbackReason()}'")
    expect_merge("RadixK 1, by the reference", radix, pbuf, zbuf)
    two = numpy_to_vtk(color[:, :2].copy(), deep=True)
    by_components = slic.vtkSLICCompositer()
    by_components.SetController(controller)
    expect_error("two components", by_components, two, numpy_to_vtk(depth, deep=True), "RGBA")
    # Two components read as one depth each were the wrong depths: a float or RGB image merged by
    # them without an error (this RGBA one was refused, but as a volume without depth).
    pairs = numpy_to_vtk(numpy.repeat(depth, 2).reshape(-1, 2), deep=True)
    expect_error("a zBuf of two components", by_components, arrays(color, depth)[0], pairs, "one depth per pixel")
    expect_error("no controller", slic.vtkBinarySwapCompositer(), *arrays(color, depth), "need a vtkMPIController",
                 marked_on_every_rank=True)
    # A renderer far larger than pBuf: the host must not try to allocate the final image at the
    # renderer's size (it did, and failed alone with std::bad_alloc while the others waited).
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    window.SetSize(300000, 300000)
    huge = slic.vtkSLICCompositer()
    huge.SetController(controller)
    huge.SetRenderer(renderer)
    huge.OrderedCompositingOn()
    huge.SetLocalBounds(rank, rank + 1, 0, 1, 0, 1)
    expect_error("a renderer larger than pBuf", huge, *arrays(color, depth), "pixel count differs from the renderer's size")

    def ordered_slic(renderer):
        """SLIC in ordered mode for the renderer, this rank's block [rank, rank + 1] x [0, 1]^2."""
        compositer = slic.vtkSLICCompositer()
        compositer.SetController(controller)
        compositer.SetRenderer(renderer)
        compositer.OrderedCompositingOn()
        compositer.SetLocalBounds(rank, rank + 1, 0, 1, 0, 1)
        return compositer

    # Ordered compositing on another background than transparent black blends it once per rank: a
    # white one came out as the sum of the ranks' backgrounds, with no error.
    for name, background in (("a white background", lambda r: r.SetBackground(1, 1, 1)),
                             ("an opaque black background", lambda r: r.SetBackgroundAlpha(1.0)),
                             ("a gradient background", lambda r: r.GradientBackgroundOn())):
        window.SetSize(WIDTH, HEIGHT)
        painted = vtkRenderer()
        background(painted)
        window.AddRenderer(painted)
        over = ordered_slic(painted)
        expect_error(name, over, *arrays(color, depth), "blends every rank's background")
        window.RemoveRenderer(painted)
    # What the image lies on is cleared by the layer-0 renderer beneath the compositer's, and a
    # skybox draws a background of its own; a layer-1 renderer's colour is never drawn.
    window.SetNumberOfLayers(2)
    for name, base_color, top_color, skybox, fails in (
            ("a white layer-0 renderer beneath", (1, 1, 1), (0, 0, 0), False, True),
            ("a skybox", (0, 0, 0), (0, 0, 0), True, True),
            ("a layer-1 renderer's own colour", (0, 0, 0), (1, 1, 1), False, False)):
        base, top = vtkRenderer(), vtkRenderer()
        base.SetBackground(*base_color)
        top.SetBackground(*top_color)
        top.SetLayer(1)
        if skybox:
            top.AddActor(vtkSkybox())
        window.AddRenderer(base)
        window.AddRenderer(top)
        over = ordered_slic(top)
        if fails:
            expect_error(name, over, *arrays(color, depth), "blends every rank's background")
        else:
            expect_status(name, over, arrays(color, depth)[0], over.COMPOSITED, "")
        window.RemoveRenderer(base)
        window.RemoveRenderer(top)
    window.SetNumberOfLayers(1)
    # Lines VTK widens itself (tubes here; also lines wider than the hardware draws, as in a window
    # that has not rendered) reach past their ends in short segments: LineWidth 2 in this 37x23
    # view reaches 2 * (1/2 + sqrt(1 + (37/23)^2) / 4) = 1.95 pixels, past a margin of 1. A
    # margin of 1 once held such lines, as "twice the margin wide".
    for margin, falls_back in ((1, True), (2, False)):
        lined = vtkRenderer()
        window.AddRenderer(lined)
        segment = vtkLineSource()
        segment.SetPoint1(rank + 0.4, 0.5, 0.5)
        segment.SetPoint2(rank + 0.6, 0.5, 0.5)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(segment.GetOutputPort())
        mapper.Update()
        tube = vtkActor()
        tube.SetMapper(mapper)
        tube.GetProperty().SetLineWidth(2)
        tube.GetProperty().RenderLinesAsTubesOn()
        lined.AddActor(tube)
        over = ordered_slic(lined)
        over.SetMarginPixels(margin)
        expect_status(f"tubes 2 pixels wide at margin {margin}", over, arrays(color, depth)[0],
                      over.FELL_BACK if falls_back else over.COMPOSITED,
                      "reach more than MarginPixels past their vertices" if falls_back else "")
        window.RemoveRenderer(lined)
    ordered = slic.vtkDirectSendCompositer()
    ordered.SetController(controller)
    ordered.OrderedCompositingOn()
    expect_error("ordered without a renderer", ordered, *arrays(color, depth), "need SetRenderer")
    # Bounds in z-buffer mode without a renderer have no camera to project them: SLIC once took the
    # identity for one and sent only the pixels its footprints covered there, with no error.
    bounded = slic.vtkSLICCompositer()
    bounded.SetController(controller)
    bounded.SetLocalBounds(rank, rank + 1, 0, 1, 0, 1)
    expect_error("bounds without a renderer", bounded, *arrays(color, depth), "and LocalBounds, need SetRenderer")

    for name in ["vtkSLICCompositer", "vtkDirectSendCompositer", "vtkBinarySwapCompositer", "vtkRadixKCompositer"]:
        compositer = getattr(slic, name)()
        compositer.SetController(controller)
        radix_after_error = name == "vtkRadixKCompositer"
        if radix_after_error:
            radix.SetRadixK(3)
            compositer = radix  # the one that failed before must work now
        pbuf, zbuf = arrays(color, depth)
        compositer.FootprintCheckOn()
        compositer.CompositeBuffer(pbuf, zbuf, vtkUnsignedCharArray(), vtkFloatArray())
        if compositer.GetLastError() or compositer.GetLastFrameStatus() != compositer.COMPOSITED:
            failures.append(f"rank {rank}, {name}: {compositer.GetLastError()} (status {compositer.GetLastFrameStatus()})")
        elif compositer.GetPixelsOutsideFootprint() != 0:
            failures.append(f"rank {rank}, {name}: {compositer.GetPixelsOutsideFootprint()} pixels outside footprints")
        else:
            expect_merge(name, compositer, pbuf, zbuf)

    failures = [f for part in comm.allgather(failures) for f in part]
    if rank == 0:
        for failure in failures:
            print("check_compositer_errors: error: " + failure, file=sys.stderr)
        if not failures:
            print(f"{ranks} ranks: errors agreed on every rank, z-buffer merges exact")
    controller.Finalize(1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
