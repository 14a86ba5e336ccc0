"""Scripts that never name SLIC, composited with SLIC by the switch alone.

    python3 check_unchanged_scripts.py --ranks N --mpiexec MPIEXEC --pvbatch PVBATCH \
        --python /usr/bin/python3 --plugin SLIC.so --data ct.vti --out DIR

Each run loads the plugin only through PV_PLUGIN_PATH, raises ParaView's rendering log to WARNING
(PARAVIEW_LOG_RENDERING_VERBOSITY) so that every rank's stderr says how each frame was
composited, and runs on N ranks:
- a Python trace (unchanged_trace.py) under pvbatch, with no settings file: IceT composites it,
  and it saves its image and a state file;
- the same trace with a user settings file (ParaView-UserSettings.json under HOME) that turns on
  CompositeEveryRenderViewWithSLIC: SLIC composites every frame on every rank, and the image
  matches IceT's;
- the state file loaded by unchanged_state.py with that settings file: SLIC again, same image;
- the Catalyst example (Documentation/Examples/catalyst_simulation.py --view RenderView), which
  reads no settings file: IceT without SLIC_COMPOSITE_EVERY_RENDER_VIEW, SLIC with it set to 1,
  the same image at every output step; and with the variable on rank 0 only, every rank warns
  that the ranks disagree and all of them composite with IceT, to the end.
Images are compared at the pvbatch tests' thresholds (pv_scene.Checks.same_image's defaults).
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Render"))
sys.path.insert(0, os.path.join(HERE, "..", "Common"))
import image_difference  # noqa: E402
from checks import Checks  # noqa: E402
from mpiexec_flags import mpiexec_preflags  # noqa: E402

EXAMPLES = os.path.join(HERE, "..", "..", "Documentation", "Examples")
RUN_SECONDS = 300
MEAN, BEYOND = 0.5, 0.002  # pv_scene.Checks.same_image's defaults
RANK_LINE = re.compile(r"\[pvbatch\.(\d+) *\]")
SLIC_SCOPE = re.compile(r"\{ .*SLIC composite \((\w+)\)")
DISAGREE = "ranks would composite this RenderView with SLIC"


def run(args, what, command, home, extra_environment=None):
    """One job; returns its exit status (None on a timeout) and, per rank, the algorithms SLIC
    composited with, how many IceT composite passes ran, and whether it warned of disagreement."""
    environment = dict(os.environ, HOME=home, PV_PLUGIN_PATH=os.path.dirname(args.plugin),
                       PARAVIEW_LOG_RENDERING_VERBOSITY="WARNING")
    environment.pop("SLIC_COMPOSITE_EVERY_RENDER_VIEW", None)
    environment.update(extra_environment or {})
    print(f"{what}: running", " ".join(command), flush=True)
    job = subprocess.Popen(command, env=environment, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           start_new_session=True)
    try:
        output, _ = job.communicate(timeout=RUN_SECONDS)
        status = job.returncode
    except subprocess.TimeoutExpired:
        os.killpg(job.pid, signal.SIGKILL)  # mpiexec and every rank: its own process group
        output, _ = job.communicate()
        status = None
    ranks = [{"slic": [], "icet": 0, "disagree": False} for _ in range(args.ranks)]
    for line in output.splitlines():
        rank = RANK_LINE.search(line)
        if not rank or int(rank.group(1)) >= args.ranks:
            continue
        seen = ranks[int(rank.group(1))]
        scope = SLIC_SCOPE.search(line)
        if scope:
            seen["slic"].append(scope.group(1))
        seen["icet"] += "{ vtkIceTCompositePass" in line
        seen["disagree"] |= DISAGREE in line
    if status != 0:
        print(output[-4000:], flush=True)
    return status, ranks


def home_with_switch(out, on):
    home = os.path.join(out, "home-slic" if on else "home-default")
    shutil.rmtree(home, ignore_errors=True)
    os.makedirs(os.path.join(home, ".config", "ParaView"))
    if on:
        with open(os.path.join(home, ".config", "ParaView", "ParaView-UserSettings.json"), "w") as settings:
            json.dump({"settings": {"SLIC": {"CompositeEveryRenderViewWithSLIC": 1}}}, settings)
    return home


def expect_icet(checks, what, status, ranks):
    checks.expect(status == 0 and all(not r["slic"] and r["icet"] > 0 for r in ranks),
                  f"{what}: exit {status}, IceT on every rank (IceT passes {[r['icet'] for r in ranks]},"
                  f" SLIC scopes {[r['slic'] for r in ranks]})")


def expect_slic(checks, what, status, ranks):
    checks.expect(status == 0 and all(r["slic"] and set(r["slic"]) == {"SLIC"} and r["icet"] == 0 for r in ranks),
                  f"{what}: exit {status}, SLIC on every rank (SLIC scopes {[len(r['slic']) for r in ranks]},"
                  f" IceT passes {[r['icet'] for r in ranks]})")


def same_image(checks, what, result, reference):
    if not (os.path.exists(result) and os.path.exists(reference)):
        checks.expect(False, f"{what}: images {result} and {reference} not both written")
        return
    difference, share = image_difference.difference(image_difference.load_png(result),
                                                    image_difference.load_png(reference))
    ok = difference <= MEAN and share <= BEYOND
    message = (f"{what}: mean difference {difference:.3f} (at most {MEAN}), {100 * share:.3f}% of pixels"
               f" beyond 16 levels (at most {100 * BEYOND:.1f}%); {result} against {reference}")
    if not ok and difference != float("inf"):
        message += ", difference " + image_difference.write_difference(result, reference, result[:-4] + "-difference.png")
    checks.expect(ok, message)


def check_pvbatch_scripts(args, checks, mpiexec):
    pvbatch = [*mpiexec, args.pvbatch, "--force-offscreen-rendering"]
    off, on = home_with_switch(args.out, False), home_with_switch(args.out, True)
    trace = os.path.join(HERE, "unchanged_trace.py")
    icet_image, state = os.path.join(args.out, "trace-icet.png"), os.path.join(args.out, "trace.pvsm")
    status, ranks = run(args, "trace, no settings", [*pvbatch, trace, args.data, icet_image, state], off)
    expect_icet(checks, "a trace with no settings file", status, ranks)
    slic_image = os.path.join(args.out, "trace-slic.png")
    status, ranks = run(args, "trace, switch on", [*pvbatch, trace, args.data, slic_image, state + ".unused"], on)
    expect_slic(checks, "the same trace with the switch on in the user's settings", status, ranks)
    same_image(checks, "the trace's image, SLIC against IceT", slic_image, icet_image)
    state_image = os.path.join(args.out, "state-slic.png")
    status, ranks = run(args, "state, switch on", [*pvbatch, os.path.join(HERE, "unchanged_state.py"), state,
                                                   state_image], on)
    expect_slic(checks, "the trace's state file loaded with the switch on", status, ranks)
    same_image(checks, "the state file's image, SLIC against IceT", state_image, icet_image)


def check_catalyst(args, checks, mpiexec):
    simulation = [args.python, os.path.join(EXAMPLES, "catalyst_simulation.py"), "--view", "RenderView",
                  "--steps", "10", "--every", "5"]
    home = home_with_switch(args.out, False)
    outs = {name: os.path.join(args.out, f"catalyst-{name}") for name in ("icet", "slic", "disagree")}
    status, ranks = run(args, "catalyst", [*mpiexec, *simulation, "--out", outs["icet"]], home)
    expect_icet(checks, "Catalyst without SLIC_COMPOSITE_EVERY_RENDER_VIEW", status, ranks)
    status, ranks = run(args, "catalyst, environment", [*mpiexec, *simulation, "--out", outs["slic"]], home,
                        {"SLIC_COMPOSITE_EVERY_RENDER_VIEW": "1"})
    expect_slic(checks, "Catalyst with SLIC_COMPOSITE_EVERY_RENDER_VIEW=1", status, ranks)
    # Rank 0 alone has the variable: an MPMD launch, the first program started through env.
    first = [*mpiexec[:1], "-n", "1", *mpiexec[3:], "env", "SLIC_COMPOSITE_EVERY_RENDER_VIEW=1", *simulation,
             "--out", outs["disagree"], ":", "-n", str(args.ranks - 1), *simulation, "--out", outs["disagree"]]
    status, ranks = run(args, "catalyst, rank 0 only", first, home)
    checks.expect(all(r["disagree"] for r in ranks),
                  f"with the variable on rank 0 only, every rank warns ({[r['disagree'] for r in ranks]})")
    expect_icet(checks, "and every rank composites with IceT", status, ranks)
    for step in ("view_000000.png", "view_000005.png"):
        for name in ("slic", "disagree"):
            same_image(checks, f"Catalyst step {step}, {name} against IceT", os.path.join(outs[name], step),
                       os.path.join(outs["icet"], step))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ranks", type=int, default=3)
    parser.add_argument("--mpiexec", required=True)
    parser.add_argument("--pvbatch", required=True)
    parser.add_argument("--python", required=True, help="ParaView's Python, for the Catalyst example")
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    mpiexec = [args.mpiexec, "-n", str(args.ranks), *mpiexec_preflags(args.mpiexec)]
    checks = Checks()
    check_pvbatch_scripts(args, checks, mpiexec)
    check_catalyst(args, checks, mpiexec)
    if checks.failures:
        sys.exit(f"unchanged scripts: {len(checks.failures)} check(s) failed")
    print("unchanged scripts: all checks passed", flush=True)


if __name__ == "__main__":
    main()
