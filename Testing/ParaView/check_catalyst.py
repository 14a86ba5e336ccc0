"""SLICRenderView in situ, through ParaView Catalyst, against RenderView (IceT), image by image.

    python3 check_catalyst.py --ranks N --mpiexec MPIEXEC --python /usr/bin/python3 \
        --plugin SLIC.so --out DIR [--steps S] [--every K]

Runs the example simulation (Documentation/Examples/catalyst_simulation.py, with its Catalyst
pipeline catalyst_slic_pipeline.py) twice under mpiexec on N ranks: once rendering with
SLICRenderView (the plugin loaded by the pipeline on every rank, FootprintCheck on), once with
ParaView's RenderView. Each writes one image per rendered step (0, K, 2K, ... below S).

Checks: both runs exit with status 0 and write exactly the expected images; each step's SLIC image
matches RenderView's at the pvbatch tests' thresholds (pv_scene.Checks.same_image: mean difference
at most 0.5 levels, at most 0.2% of pixels beyond 16); the images show data and change from step
to step (a pipeline that stopped updating would compare equal); the SLIC view's statistics, one
row per rendered step, show a parallel composite with no error, no fallback and no pixel outside
the footprints. A failing comparison writes both images and their difference (x8) under
DIR/failed. Needs no ParaView in this process: only the simulations import it.
"""
import argparse
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Render"))
sys.path.insert(0, os.path.join(HERE, "..", "Common"))
import image_difference  # noqa: E402
from checks import Checks  # noqa: E402
from mpiexec_flags import mpiexec_preflags  # noqa: E402

EXAMPLES = os.path.join(HERE, "..", "..", "Documentation", "Examples")
RUN_SECONDS = 400
MEAN, BEYOND = 0.5, 0.002  # pv_scene.Checks.same_image's defaults, what check_pvbatch.py holds RenderView to
BACKGROUND = [round(255 * c) for c in (0.32, 0.34, 0.43)]  # the pipeline's background


def simulate(args, view, out):
    """One run of the simulation; returns its exit status (None on a timeout) and its seconds."""
    shutil.rmtree(out, ignore_errors=True)
    command = [args.mpiexec, "-n", str(args.ranks), *mpiexec_preflags(args.mpiexec), args.python,
               os.path.join(EXAMPLES, "catalyst_simulation.py"), "--view", view, "--out", out,
               "--steps", str(args.steps), "--every", str(args.every)]
    if view == "SLICRenderView":
        command += ["--plugin", args.plugin, "--footprint-check"]
    print("running:", " ".join(command), flush=True)
    start = time.monotonic()
    run = subprocess.Popen(command, start_new_session=True)
    try:
        status = run.wait(timeout=RUN_SECONDS)
    except subprocess.TimeoutExpired:
        os.killpg(run.pid, signal.SIGKILL)  # mpiexec and every rank: its own process group
        run.wait()
        status = None
    return status, time.monotonic() - start


def coverage(pixels):
    """The share of pixels that show something other than the background."""
    return float((abs(pixels - BACKGROUND).max(axis=1) > 3).mean())


def compare(checks, args, step, slic_path, icet_path):
    slic, icet = image_difference.load_png(slic_path), image_difference.load_png(icet_path)
    mean, share = image_difference.difference(slic, icet)
    largest = int(abs(slic - icet).max()) if slic.shape == icet.shape else None
    ok = checks.expect(mean <= MEAN and share <= BEYOND,
                       f"step {step}, SLIC against RenderView on {args.ranks} ranks: mean difference {mean:.3f}"
                       f" (at most {MEAN}), {100 * share:.3f}% of pixels beyond 16 levels (at most"
                       f" {100 * BEYOND:.1f}%), largest {largest} levels; data on {100 * coverage(icet):.0f}%"
                       " of the image")
    if not ok:
        failed = os.path.join(args.out, "failed")
        os.makedirs(failed, exist_ok=True)
        kept = [shutil.copyfile(slic_path, os.path.join(failed, f"step{step:06d}-slic.png")),
                shutil.copyfile(icet_path, os.path.join(failed, f"step{step:06d}-renderview.png"))]
        kept.append(image_difference.write_difference(kept[0], kept[1],
                                                      os.path.join(failed, f"step{step:06d}-difference.png")))
        print("  images:", ", ".join(kept), flush=True)
    return icet


def check_statistics(checks, path, steps):
    rows = []
    if os.path.exists(path):
        with open(path, newline="") as stream:
            rows = list(csv.DictReader(stream))
    checks.expect([int(row["timestep"]) for row in rows] == steps,
                  f"the SLIC view's statistics cover every rendered step ({[row['timestep'] for row in rows]})")
    for row in rows:
        composited = (row["LastCompositingError"] == "" and row["LastFrameStatus"] == "0"
                      and row["CompositesInParallel"] == "1" and row["FallbackCount"] == "0"
                      and row["LastPixelsOutsideFootprint"] == "0" and int(row["LastBytesSent"]) > 0
                      and int(row["LastBytesIntoHost"]) > 0 and float(row["LastCompositeTime"]) > 0)
        checks.expect(composited, f"step {row['timestep']}: composited in parallel by SLIC, status"
                      f" {row['LastFrameStatus']}, error {row['LastCompositingError']!r}, {row['LastBytesSent']}"
                      f" bytes sent, {row['LastBytesIntoHost']} into the host, in {float(row['LastCompositeTime']):.4f}"
                      f" s, {row['LastPixelsOutsideFootprint']} pixels outside the footprints")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    for name in ("mpiexec", "python", "plugin", "out"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--ranks", type=int, default=3)
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--every", type=int, default=5)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    shutil.rmtree(os.path.join(args.out, "failed"), ignore_errors=True)
    checks = Checks()
    steps = list(range(0, args.steps, args.every))
    expected = [f"view_{step:06d}.png" for step in steps]
    dirs = {}
    for view in ("RenderView", "SLICRenderView"):
        dirs[view] = os.path.join(args.out, view)
        status, seconds = simulate(args, view, dirs[view])
        checks.expect(status == 0, f"the simulation with {view} on {args.ranks} ranks: status {status},"
                      f" {seconds:.1f} s for {args.steps} steps")
        written = sorted(f for f in os.listdir(dirs[view]) if f.endswith(".png")) if os.path.isdir(dirs[view]) else []
        checks.expect(written == expected, f"{view}: the {len(expected)} images of steps {steps} ({len(written)} written)")
    previous = None
    for step, name in zip(steps, expected):
        paths = [os.path.join(dirs[view], name) for view in ("SLICRenderView", "RenderView")]
        if not all(os.path.exists(path) for path in paths):
            continue
        icet = compare(checks, args, step, *paths)
        checks.expect(coverage(icet) > 0.05, f"step {step}: the volume shows ({100 * coverage(icet):.0f}% of the image)")
        if previous is not None:
            change = image_difference.difference(icet, previous)[0]
            checks.expect(change > 1.0, f"step {step}: the image changed since the last one (mean {change:.2f} levels)")
        previous = icet
    check_statistics(checks, os.path.join(dirs["SLICRenderView"], "slic_statistics.csv"), steps)
    print("catalyst: " + ("all checks passed" if not checks.failures else f"{len(checks.failures)} failure(s)"),
          flush=True)
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())
