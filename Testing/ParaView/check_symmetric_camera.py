"""pv_scene's camera in pvbatch --symmetric, where every rank runs the script.

    mpiexec -n N pvbatch --symmetric --force-offscreen-rendering check_symmetric_camera.py --data ct.vti

In symmetric mode a proxy's data information is the rank's own piece, so a camera placed from it
frames one block, not the volume. What is tested, on every rank:
- the pieces are not the whole volume (so the case means something), and pv_scene.whole_bounds
  is the bounds of the whole file, read here independently of ParaView's pipeline;
- pv_scene.place_camera puts the focal point at the whole volume's centre and the eye outside it,
  on the same spot on every rank.
Rank 0 prints "all checks passed" only when every rank's checks passed; the test passes on that line.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkDataObject  # noqa: E402
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLImageDataReader  # noqa: E402
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController  # noqa: E402


def file_bounds(path):
    """The whole image's bounds from the file's header alone: origin + spacing * whole extent."""
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    info = reader.GetOutputInformation(0)
    extent = info.Get(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
    origin, spacing = info.Get(vtkDataObject.ORIGIN()), info.Get(vtkDataObject.SPACING())
    return [origin[a // 2] + spacing[a // 2] * extent[a] for a in range(6)]


def close(a, b, tolerance):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True, help="ct.vti")
    args = parser.parse_args()
    controller = vtkMultiProcessController.GetGlobalController()
    rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    checks = pv_scene.Checks()
    reader = pv_scene.open_ct(args.data)
    expected = file_bounds(args.data)
    diagonal = sum((expected[2 * a + 1] - expected[2 * a]) ** 2 for a in range(3)) ** 0.5
    piece = list(reader.GetDataInformation().GetBounds())
    checks.expect(ranks < 2 or not close(piece, expected, 1e-3 * diagonal),
                  f"rank {rank}: its piece {piece} is not the whole volume {expected}")
    whole = pv_scene.whole_bounds(reader)
    checks.expect(close(whole, expected, 1e-9 * diagonal), f"rank {rank}: whole_bounds {whole} == the file's {expected}")

    view = pv_scene.new_view("RenderView", reference=False)
    pv_scene.place_camera(view, reader)
    camera = view.GetActiveCamera()
    center = [(expected[2 * a] + expected[2 * a + 1]) / 2 for a in range(3)]
    focal, eye = list(camera.GetFocalPoint()), list(camera.GetPosition())
    checks.expect(close(focal, center, 1e-9 * diagonal), f"rank {rank}: focal point {focal} == the volume's centre")
    distance = sum((e - c) ** 2 for e, c in zip(eye, center)) ** 0.5
    checks.expect(distance > diagonal / 2, f"rank {rank}: the eye is {distance:.1f} from the centre, outside the volume")
    # Every rank placed the same camera: the eye's spread over ranks is zero.
    low = pv_scene.all_reduce(eye, vtkCommunicator.MIN_OP)
    high = pv_scene.all_reduce(eye, vtkCommunicator.MAX_OP)
    spread = max(h - l for l, h in zip(low, high))
    checks.expect(spread <= 1e-9 * diagonal, f"rank {rank}: the eye's spread over the {ranks} ranks is {spread}")

    failed = int(pv_scene.all_reduce([len(checks.failures)], vtkCommunicator.SUM_OP)[0])
    if rank == 0:
        print("all checks passed" if failed == 0 else f"{failed} checks failed", flush=True)


if __name__ == "__main__":
    main()  # no sys.exit: pvbatch finalizes MPI on its own way out; ctest reads rank 0's verdict
