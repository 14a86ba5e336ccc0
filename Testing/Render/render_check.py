"""What the render checks share: their arguments, the environment they need, pixel conversion."""
import argparse
import os
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy


def parse_arguments(with_views):
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True, help="directory of ct.vti")
    parser.add_argument("--baselines", required=True)
    parser.add_argument("--size", default="256x256")
    if with_views:
        parser.add_argument("--views", default="0,1,2")
    parser.add_argument("--generate", action="store_true", help="write the baselines instead")
    args = parser.parse_args()
    args.width, args.height = (int(v) for v in args.size.split("x"))
    args.volume = os.path.join(args.data, "ct.vti")
    return args


def environment_ready(args, comm, name):
    """Collective: False, with the reasons printed by rank 0, without an X display or the CT."""
    problems = []
    if not os.environ.get("DISPLAY"):
        problems.append("no X display: run under xvfb-run -a -s -noreset")
    if not os.path.isfile(args.volume):
        problems.append(f"{args.volume} is missing: ./slic build extracts it from invesalius-examples")
    problems = comm.bcast(problems, root=0)
    if problems and comm.Get_rank() == 0:
        print(f"{name}: error: " + "; ".join(problems), file=sys.stderr)
    return not problems


def compare(label, result, references, failures):
    """Appends to failures each (what, image, limits) in references that result differs from
    beyond limits ({"mean": levels, "beyond": share of pixels off by more than 16}); an image of
    None is skipped."""
    from image_difference import difference

    for what, other, limits in references:
        if other is None:
            continue
        mean, beyond = difference(result, other)
        if mean > limits["mean"] or beyond > limits["beyond"]:
            failures.append(f"{label} against the {what}: mean difference {mean:.3f}, "
                            f"{100 * beyond:.3f}% of pixels beyond 16 levels")


def as_rgb(rgba):
    """An RGBA vtkUnsignedCharArray as an (N, 3) integer array."""
    return vtk_to_numpy(rgba).reshape(-1, 4)[:, :3].astype(int)
