"""A long ParaView session: SLIC Render View through many renders that change what a user changes.

    xvfb-run -a -s -noreset mpiexec -n 4 --oversubscribe pvbatch --force-offscreen-rendering \
        Testing/Performance/pv_long_session.py --plugin build/lib/paraview-5.11/plugins/SLIC/SLIC.so \
        --data build/Data/ct.vti [--renders 1000] [--seed 1]

The CT volume in one SLICRenderView; before each render a random change: the camera (Azimuth,
Elevation, Roll, Dolly on the vtkCamera), the algorithm, active-pixel encoding, or the view size.
Every 100 renders it prints the resident memory of every pvbatch process of this job (read from
/proc), and at the end the growth from render 100 to the last and the number of renders that
reported a compositing error or did not composite (status other than 0). A benchmark, not a test:
the figures go to Documentation/Benchmarks.md.
"""
import argparse
import os
import random
import sys
import time

from paraview import simple

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "ParaView"))
import pv_scene  # noqa: E402

SIZES = [[333, 251], [320, 320], [480, 400], [257, 511]]


def job_resident_bytes():
    """Resident bytes of every pvbatch process whose parent is this process's parent (the ranks)."""
    parent = os.getppid()
    total = 0
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat") as stat:
                fields = stat.read().rsplit(")", 1)[1].split()
            if int(fields[1]) != parent:
                continue
            with open(f"/proc/{pid}/statm") as statm:
                total += int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
        except (OSError, IndexError, ValueError):
            continue
    return total


def random_change(view, rng):
    change = rng.choice(["camera", "camera", "algorithm", "encoding", "size"])
    if change == "camera":
        camera = view.GetActiveCamera()
        getattr(camera, rng.choice(["Azimuth", "Elevation", "Roll"]))(rng.uniform(-30, 30))
        if rng.random() < 0.2:
            camera.Dolly(rng.uniform(0.8, 1.25))
        view.ResetCamera(False) if rng.random() < 0.1 else None
    elif change == "algorithm":
        view.CompositingAlgorithm = rng.choice(pv_scene.ALGORITHMS)
    elif change == "encoding":
        view.ActivePixelEncoding = 1 - view.ActivePixelEncoding
    else:
        view.ViewSize = rng.choice(SIZES)
    return change


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--renders", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = pv_scene.open_ct(args.data)
    view = pv_scene.new_view("SLICRenderView")
    pv_scene.show_volume(view, reader)
    simple.Render(view)
    pv_scene.place_camera(view, reader)
    rng = random.Random(args.seed)
    errors, resident_at_100, start = 0, None, time.monotonic()
    for render in range(1, args.renders + 1):
        random_change(view, rng)
        simple.Render(view)
        stats = pv_scene.statistics(view)
        if stats["error"] or stats["status"] != 0:
            errors += 1
            print(f"render {render}: status {stats['status']}, error '{stats['error']}'", flush=True)
        if render % 100 == 0:
            resident = job_resident_bytes()
            resident_at_100 = resident if render == 100 else resident_at_100
            print(f"render {render}/{args.renders}: resident {resident / 1e6:.1f} MB over the ranks, "
                  f"{errors} error(s), {time.monotonic() - start:.0f} s", flush=True)
    growth = (job_resident_bytes() - resident_at_100) / resident_at_100 if resident_at_100 else float("nan")
    print(f"{args.renders} renders: resident memory from render 100 to the end {100 * growth:+.2f}%, "
          f"{errors} render(s) with an error", flush=True)


if __name__ == "__main__":
    main()
