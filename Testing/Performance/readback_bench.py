"""What a rank pays to read its image back: whole-window depth and RGBA8, and RGBA8 of centred
rectangles of 50%, 25% and 10% of the window, at 1024x1024 and 2048x2048 (Benchmarks.md,
"Readback in the SLIC views"). Medians of 21 reads, in ms, one row per size.

    xvfb-run -a -s -noreset /usr/bin/python3 Testing/Performance/readback_bench.py
"""
import time
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkActor, vtkPolyDataMapper
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401


def median_ms(f, runs=21):
    f()
    times = []
    for _ in range(runs):
        t = time.perf_counter(); f(); times.append(time.perf_counter() - t)
    return 1000 * sorted(times)[runs // 2]


for size in (1024, 2048):
    w = vtkRenderWindow(); w.SetOffScreenRendering(1); w.SetSize(size, size); w.SetAlphaBitPlanes(1)
    r = vtkRenderer(); w.AddRenderer(r)
    s = vtkSphereSource(); m = vtkPolyDataMapper(); m.SetInputConnection(s.GetOutputPort())
    a = vtkActor(); a.SetMapper(m); r.AddActor(a)
    w.Render()
    z, c = vtkFloatArray(), vtkUnsignedCharArray()
    row = [f"{size}x{size}", f"{median_ms(lambda: w.GetZbufferData(0, 0, size - 1, size - 1, z)):.2f}",
           f"{median_ms(lambda: w.GetRGBACharPixelData(0, 0, size - 1, size - 1, 0, c)):.2f}"]
    for share in (0.5, 0.25, 0.1):
        side = int(size * share ** 0.5)
        lo = (size - side) // 2
        row.append(f"{median_ms(lambda: w.GetRGBACharPixelData(lo, lo, lo + side - 1, lo + side - 1, 0, c)):.2f}")
    print(" | ".join(row))
