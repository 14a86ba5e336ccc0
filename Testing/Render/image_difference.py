#!/usr/bin/python3
"""Thresholded image difference, a difference image, and a command that compares two PNGs.

    image_difference.py RESULT.png BASELINE.png [--mean M] [--beyond F]

Exit 0 when the mean per-pixel difference (largest channel, levels) is at most M and at most a
fraction F of pixels differ by more than 16 levels.
"""
import argparse
import sys

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def read_png(path):
    """((width, height, 1), pixels as an N x 3 int array, bottom row first)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise OSError(f"cannot read {path}")
    pixels = vtk_to_numpy(scalars)
    return image.GetDimensions(), pixels.reshape(pixels.shape[0], -1)[:, :3].astype(int)


def load_png(path):
    return read_png(path)[1]


def write_png(dims, pixels, path):
    """Pixels as read_png gives them (an N x 3 array, bottom row first) into a PNG."""
    image = vtkImageData()
    image.SetDimensions(dims)
    image.GetPointData().SetScalars(numpy_to_vtk(pixels.astype("uint8"), deep=True))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    return path


def write_difference(a_path, b_path, path, gain=8):
    """|a - b| x gain as a PNG, to see where two images differ."""
    (dims, a), (_, b) = read_png(a_path), read_png(b_path)
    return write_png(dims, (abs(a - b) * gain).clip(0, 255), path)


def difference(a, b):
    """Mean of each pixel's largest channel difference, and the share of pixels beyond 16."""
    if a.shape != b.shape:
        return float("inf"), 1.0
    per_pixel = abs(a - b).max(axis=1)
    return float(per_pixel.mean()), float((per_pixel > 16).mean())


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("result")
    parser.add_argument("baseline")
    parser.add_argument("--mean", type=float, default=0.5)
    parser.add_argument("--beyond", type=float, default=0.002)
    args = parser.parse_args()
    mean, beyond = difference(load_png(args.result), load_png(args.baseline))
    ok = mean <= args.mean and beyond <= args.beyond
    print(f"{args.result} against {args.baseline}: mean difference {mean:.3f}, {100 * beyond:.3f}% of pixels beyond"
          f" 16 levels: {'ok' if ok else 'error: too different'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
