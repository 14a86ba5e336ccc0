"""SLICRenderView's entries in the Timer Log and in ParaView's rendering log, in pvbatch.

    PARAVIEW_LOG_RENDERING_VERBOSITY=INFO mpiexec -n N pvbatch --force-offscreen-rendering \
        -l DIR/render.log,INFO check_logging.py --plugin SLIC.so --data ct.vti --log DIR/render.log

What is tested, on every rank, after one still render of the CT volume with each algorithm:
- the Timer Log, gathered from every rank as Tools > Timer Log gathers it (vtkPVTimerInformation),
  ends with a "SLIC composite" entry holding, one level deeper, the four phases ("SLIC schedule",
  "SLIC exchange", "SLIC blend", "SLIC collect") as inserted times, none negative and together no
  longer than the composite;
- the rendering log of the rank (pvbatch's -l file, which ParaView suffixes with .<rank>) opens
  a scope "SLIC composite (<algorithm>)", logs each phase inside it, and closes it.
ParaView logs rendering at TRACE unless PARAVIEW_LOG_RENDERING_VERBOSITY raises it, so with it
unset an INFO log holds none of it: the test requires INFO. pvbatch runs the script on the root
only, which reads every rank's logs and prints "all checks passed".
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from paraview.modules.vtkRemotingCore import vtkProcessModule  # noqa: E402

PHASES = ("schedule", "exchange", "blend", "collect")
COMPOSITE = "SLIC composite"
# DumpLogWithIndents' lines: four spaces a level, "name,  T seconds" or "... seconds (inserted time)".
TIMER_LINE = re.compile(r"^( *)(.*),  ([0-9.e+-]+) seconds( \(inserted time\))?$")


def timer_logs():
    """Every rank's Timer Log, as text."""
    info = servermanager.vtkPVTimerInformation()
    info.SetLogThreshold(0)
    servermanager.ActiveConnection.Session.GatherInformation(servermanager.vtkSMSession.CLIENT_AND_SERVERS, info, 0)
    return [info.GetLog(i) for i in range(info.GetNumberOfLogs())]


def timer_log_failures(log, rank, algorithm):
    """The last "SLIC composite" entry of one rank's Timer Log, and the phases inside it."""
    entries = [m.groups() for m in map(TIMER_LINE.match, log.splitlines()) if m]
    composites = [i for i, e in enumerate(entries) if e[1] == COMPOSITE and not e[3]]
    what = f"{algorithm}, rank {rank}"
    if not composites:
        return [f"{what}: no {COMPOSITE!r} in the Timer Log ({len(entries)} entries)"]
    at = composites[-1]
    depth, span = len(entries[at][0]), float(entries[at][2])
    phases = {}
    for indent, name, seconds, inserted in entries[at + 1:]:
        if len(indent) <= depth:
            break
        if inserted and len(indent) == depth + 4:
            phases[name] = float(seconds)
    expected = sorted(f"SLIC {phase}" for phase in PHASES)
    print(f"{what}: Timer Log {COMPOSITE!r} {span:.6f} s, phases {phases}", flush=True)
    if sorted(phases) != expected:
        return [f"{what}: the phases inside {COMPOSITE!r} are {sorted(phases)}, not {expected}"]
    if min(phases.values()) < 0 or sum(phases.values()) > span + 1e-5:  # the log prints 6 digits
        return [f"{what}: phases {phases} against the composite's {span:.6f} s"]
    return []


def log_failures(path, algorithm):
    """The last scope for algorithm in one rank's log file, and the phases inside it."""
    with open(path) as log:
        lines = log.read().splitlines()
    scope = re.compile(r"\{ .*: " + COMPOSITE + r" \(" + algorithm + r"\)$")
    opened = [i for i, line in enumerate(lines) if scope.search(line)]
    if not opened:
        return [f"{algorithm}: no scope {COMPOSITE!r} ({algorithm}) opened in {path} ({len(lines)} lines)"]
    begin = opened[-1]
    end = re.compile(r"\} [0-9.]+ s: .*: " + COMPOSITE)
    close = next((i for i in range(begin + 1, len(lines)) if end.search(lines[i])), None)
    if close is None:
        return [f"{algorithm}: the scope {COMPOSITE!r} opened at line {begin + 1} of {path} never closes"]
    inside = "\n".join(lines[begin + 1:close])
    missing = [phase for phase in PHASES if not re.search(r"SLIC " + phase + r" [0-9.e+-]+ s on this rank", inside)]
    if missing:
        return [f"{algorithm}: phases {missing} not logged inside the scope"
                f" (lines {begin + 1} to {close + 1} of {path})"]
    print(f"{algorithm}: {path} lines {begin + 1} to {close + 1}: the scope and its phases", flush=True)
    return []


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    parser.add_argument("--log", required=True, help="the file given to pvbatch's -l, without the .<rank>")
    args = parser.parse_args()
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = pv_scene.open_ct(args.data)
    view = pv_scene.new_view("SLICRenderView")
    pv_scene.show_volume(view, reader)
    pv_scene.place_camera(view, reader)
    checks = pv_scene.Checks()
    level = os.environ.get("PARAVIEW_LOG_RENDERING_VERBOSITY", "")
    checks.expect(level.upper() in ("INFO", "0"), f"PARAVIEW_LOG_RENDERING_VERBOSITY is INFO ({level!r})")
    for algorithm in pv_scene.ALGORITHMS:
        view.CompositingAlgorithm = algorithm
        simple.Render(view)
        stats = pv_scene.statistics(view)
        checks.expect(stats["status"] == 0 and stats["parallel"] == 1,
                      f"{algorithm}: composited in parallel (status {stats['status']})")
        logs = timer_logs()
        checks.expect(len(logs) == ranks, f"{algorithm}: {len(logs)} Timer Logs from {ranks} ranks")
        for rank, log in enumerate(logs):
            for failure in timer_log_failures(log, rank, algorithm):
                checks.expect(False, failure)
        for rank in range(ranks):
            for failure in log_failures(f"{args.log}.{rank}", algorithm):
                checks.expect(False, f"rank {rank}: {failure}")
    simple.Delete(view)
    checks.finish()  # prints "all checks passed"


if __name__ == "__main__":
    main()
