#!/usr/bin/python3
"""A small MPI simulation that hands its volume to ParaView Catalyst (the legacy API of 5.11).

    xvfb-run -a -s -noreset mpiexec -n 3 --oversubscribe /usr/bin/python3 catalyst_simulation.py \
        --plugin build/lib/paraview-5.11/plugins/SLIC/SLIC.so --view SLICRenderView --out out/catalyst

The domain is the unit cube sampled on --points^3 points. Rank r of N owns the r-th slab along z:
a vtkImageData piece whose point extent shares its first and last z plane with the ranks below
and above, so that the pieces' cells tile the domain exactly (the way ParaView's readers split a
volume). The field, "blobs", is two Gaussian blobs that spiral three quarters of a turn around
the cube's axis in opposite directions, one upwards and one downwards, across the ranks'
boundaries, breathing in size, through a faint travelling wave that fills the whole domain.

Every step, each rank computes its piece and calls paraview.catalyst.bridge.coprocess with the
whole extent; the Catalyst pipeline (--pipeline, by default catalyst_slic_pipeline.py beside this
file) renders every --every steps. The options below reach the pipeline script through
environment variables (SLIC_CATALYST_*), since the legacy adaptor passes no arguments to a
"script v2" pipeline (paraview.catalyst.get_args() is empty there).

Needs ParaView's Python (/usr/bin/python3 on Debian), mpi4py, numpy and an X display.
"""
import argparse
import math
import os
import sys

from mpi4py import MPI  # first: MPI is initialised here, before ParaView's controller

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

HERE = os.path.dirname(os.path.abspath(__file__))


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pipeline", default=os.path.join(HERE, "catalyst_slic_pipeline.py"))
    parser.add_argument("--view", default="SLICRenderView", help="SLICRenderView or RenderView (IceT)")
    parser.add_argument("--plugin", help="SLIC.so, for --view SLICRenderView (the pipeline loads it on every"
                        " rank; without it, PV_PLUGIN_PATH must name its directory)")
    parser.add_argument("--algorithm", default="SLIC", help="the SLIC view's CompositingAlgorithm")
    parser.add_argument("--out", required=True, help="directory for the images (and statistics)")
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--every", type=int, default=5, help="render every N steps (0, N, 2N, ...)")
    parser.add_argument("--points", type=int, default=64, help="points along each axis of the domain")
    parser.add_argument("--size", default="320x320", help="image size, WxH")
    parser.add_argument("--footprint-check", action="store_true", help="the SLIC view's FootprintCheck")
    return parser.parse_args()


def slab(rank, ranks, points):
    """This rank's point extent: z planes split as evenly as cells allow, neighbours sharing one."""
    cells = points - 1
    first, last = rank * cells // ranks, (rank + 1) * cells // ranks
    return [0, points - 1, 0, points - 1, first, last]


def field(x, y, z, t):
    """Two Gaussian blobs spiralling in opposite directions through a travelling wave; t runs
    from 0 towards 1. Values from 0 to about 1.2."""
    values = 0.1 * (1 + numpy.sin(2 * math.pi * (1.5 * (x + y + z) - 2 * t)))
    sigma = 0.11 + 0.03 * math.sin(2 * math.pi * t)
    for sign, height in ((1, 0.2 + 0.6 * t), (-1, 0.8 - 0.6 * t)):
        angle = sign * 1.5 * math.pi * t
        cx, cy = 0.5 + 0.25 * math.cos(angle), 0.5 + 0.25 * math.sin(angle)
        values = values + numpy.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - height) ** 2) / (2 * sigma ** 2))
    return values


def piece(extent, spacing, t):
    """This rank's vtkImageData: the field "blobs" on its points, origin at the domain's corner."""
    axes = [numpy.arange(extent[2 * a], extent[2 * a + 1] + 1) * spacing for a in range(3)]
    z, y, x = numpy.meshgrid(axes[2], axes[1], axes[0], indexing="ij")  # x varies fastest, as VTK's
    image = vtkImageData()
    image.SetExtent(extent)
    image.SetOrigin(0.0, 0.0, 0.0)
    image.SetSpacing(spacing, spacing, spacing)
    values = numpy_to_vtk(numpy.ascontiguousarray(field(x, y, z, t).ravel()).astype(numpy.float32), deep=True)
    values.SetName("blobs")
    image.GetPointData().SetScalars(values)
    return image


def main():
    args = parse()
    preloaded = os.environ.get("PV_PLUGIN_PATH") or os.environ.get("PV_PLUGIN_CONFIG_FILE")
    if args.view == "SLICRenderView" and not args.plugin and not preloaded:
        sys.exit("--view SLICRenderView needs --plugin SLIC.so (or PV_PLUGIN_PATH naming its directory)")
    comm = MPI.COMM_WORLD
    os.environ.update({
        "SLIC_CATALYST_VIEW": args.view,
        "SLIC_CATALYST_PLUGIN": os.path.abspath(args.plugin) if args.plugin else "",
        "SLIC_CATALYST_ALGORITHM": args.algorithm,
        "SLIC_CATALYST_OUT": os.path.abspath(args.out),
        "SLIC_CATALYST_EVERY": str(args.every),
        "SLIC_CATALYST_SIZE": args.size,
        "SLIC_CATALYST_FOOTPRINT_CHECK": "1" if args.footprint_check else "0",
    })
    if comm.rank == 0:
        os.makedirs(args.out, exist_ok=True)

    from paraview.catalyst import bridge  # after mpi4py; ParaView initialises in bridge.initialize()
    bridge.initialize()
    bridge.add_pipeline(args.pipeline, 2)

    points = args.points
    spacing = 1.0 / (points - 1)
    whole = [0, points - 1] * 3
    extent = slab(comm.rank, comm.size, points)
    for step in range(args.steps):
        t = step / args.steps
        image = piece(extent, spacing, t)
        bridge.coprocess(t, step, image, name="input", wholeExtent=whole)
    bridge.finalize()
    if comm.rank == 0:
        print(f"simulation: {args.steps} steps on {comm.size} ranks, {args.view}, images in {args.out}", flush=True)


if __name__ == "__main__":
    main()
