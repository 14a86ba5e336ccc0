"""End-to-end frame time in pvbatch: SLIC Render View against ParaView's RenderView (IceT).

    xvfb-run -a -s -noreset mpiexec -n N --oversubscribe pvbatch --symmetric --force-offscreen-rendering \
        Testing/Performance/pv_frame_time.py --plugin .../SLIC/SLIC.so --data ct.vti \
        [--dims 512] [--sizes 1024,2048] [--rounds 2] [--frames 3] [--warmup 1] [--csv out/frames.csv]

Run with --symmetric: every rank runs this script, so every rank can time its own frame and turn
its own compositing off. The CT is resampled to --dims^3 (ResampleToImage) and shown as a volume.
For each image size, --rounds rounds each run SLICRenderView, then RenderView (a fresh view per
run); each run renders --warmup frames that are discarded and --frames measured ones, the camera
turned by one degree of azimuth before each.

Per measured frame, every time the maximum over ranks:
  frame_s      a still Render of the view (barrier, Render, barrier-free stop on each rank)
  local_s      the same camera rendered with the view's compositing off: the render window's
               Render() and a glFinish on every rank. For SLICRenderView the synchronizer is
               already off between the view's renders; for RenderView the renderer's IceT pass
               is swapped for the camera pass + vtkPVDefaultPass the SLIC view renders with.
  composite_s  frame_s - local_s: what the composited frame adds (readback, compositing, paste-back)
  readback_s   glReadPixels of the full frame's RGBA8 colour and float depth, timed right after
               local_s (what vtkCompositedSynchronizedRenderers captures on every rank)
  compositer_s SLIC: LastCompositeTime (its slowest rank, agreement included, so also the wait
               for the slowest rank's render); slic_phases_s is that rank's four phases alone;
               IceT: ICET_COMPOSITE_TIME from the Timer Log (IceT's own compositing, its waits
               included, no readback)
  *_min_s      the least over ranks of a rank's own compositing span (SLIC: its "SLIC composite"
               Timer Log entry; IceT: its ICET_COMPOSITE_TIME): the rank that finished rendering
               last waits for no one, so this is the compositing without the render's imbalance
plus SLIC's phases (schedule, exchange, blend, collect) and bytes, IceT's ICET_RENDER_TIME (its
draw callback, which renders and reads back), and the 1-minute load average at the run's start.
One CSV row per frame (warm-up included, warmup=1); a progress line per run; a table at the end.
"""
import argparse
import csv
import os
import statistics
import sys
import time

from paraview import simple
from paraview.modules.vtkRemotingViews import vtkPVDefaultPass
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonSystem import vtkTimerLog
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController
from vtkmodules.vtkRenderingOpenGL2 import vtkCameraPass

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "ParaView"))
import pv_scene  # noqa: E402

KINDS = {"slic": "SLICRenderView", "icet": "RenderView"}
COLUMNS = ["label", "ranks", "width", "height", "dims", "view", "round", "frame", "warmup", "load1",
           "frame_s", "local_s", "composite_s", "readback_s", "compositer_s", "slic_rank_composite_s",
           "slic_phases_s", "slic_schedule_s", "slic_exchange_s", "slic_blend_s", "slic_collect_s", "slic_bytes",
           "slic_status", "icet_render_s", "icet_blend_s", "icet_collect_s", "slic_rank_composite_min_s",
           "icet_composite_min_s"]
CONTROLLER = vtkMultiProcessController.GetGlobalController()
RANK = CONTROLLER.GetLocalProcessId()
START, END = 1, 2  # vtkTimerLog::StartEvent, EndEvent (the enum is not wrapped)


def say(*words):
    """To file descriptor 1 itself: pvbatch's Python stdout reaches mpiexec only at exit."""
    if RANK == 0:
        os.write(1, (" ".join(str(w) for w in words) + "\n").encode())


def all_max(values):
    return pv_scene.all_reduce(values, vtkCommunicator.MAX_OP)


def load1():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def timer_log():
    """This rank's IceT inserted times and its 'SLIC composite' span since the last reset."""
    found, started = {}, None
    for i in range(vtkTimerLog.GetNumberOfEvents()):
        name, kind, wall = vtkTimerLog.GetEventString(i), vtkTimerLog.GetEventType(i), vtkTimerLog.GetEventWallTime(i)
        if name.startswith("ICET_"):
            found[name] = found.get(name, 0.0) + wall
        elif name == "SLIC composite" and kind == START:
            started = wall
        elif name == "SLIC composite" and kind == END and started is not None:
            found["SLIC"] = found.get("SLIC", 0.0) + wall - started
    return found


class Run:
    """One view, its frames, and how to render it with compositing off."""

    def __init__(self, kind, source, size):
        self.kind = kind
        self.view = pv_scene.new_view(KINDS[kind])
        self.view.ViewSize = size
        if kind == "slic":
            self.view.FootprintCheck = 0  # the default; the tests turn it on
        pv_scene.show_volume(self.view, source)
        simple.Render(self.view)
        pv_scene.place_camera(self.view, source)
        vtk_view = self.view.GetClientSideObject()
        self.window, self.renderer = vtk_view.GetRenderWindow(), vtk_view.GetRenderer()
        self.local_pass = vtkCameraPass()
        self.local_pass.SetDelegatePass(vtkPVDefaultPass())
        self.color, self.depth = vtkUnsignedCharArray(), vtkFloatArray()

    def composited(self):
        vtkTimerLog.ResetLog()
        CONTROLLER.Barrier()
        start = time.perf_counter()
        simple.Render(self.view)
        return time.perf_counter() - start, timer_log()

    def local(self):
        """The same frame, not composited: render and finish on every rank, then read back."""
        saved = None
        if self.kind == "icet":
            saved = self.renderer.GetPass()
            self.renderer.SetPass(self.local_pass)
        CONTROLLER.Barrier()
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        local = time.perf_counter() - start
        w, h = self.window.GetSize()
        start = time.perf_counter()
        self.window.GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, self.color)
        self.window.GetZbufferData(0, 0, w - 1, h - 1, self.depth)
        readback = time.perf_counter() - start
        if saved is not None:
            self.renderer.SetPass(saved)
        return local, readback

    def frame(self):
        self.view.GetActiveCamera().Azimuth(1.0)
        frame_s, log = self.composited()
        local_s, readback_s = self.local()
        row = {"frame_s": frame_s, "local_s": local_s, "readback_s": readback_s,
               "slic_rank_composite_s": log.get("SLIC", 0.0), "icet_composite": log.get("ICET_COMPOSITE_TIME", 0.0),
               "icet_render_s": log.get("ICET_RENDER_TIME", 0.0), "icet_blend_s": log.get("ICET_BLEND_TIME", 0.0),
               "icet_collect_s": log.get("ICET_COLLECT_TIME", 0.0)}
        keys = sorted(row)
        least = all_max([-row["slic_rank_composite_s"], -row["icet_composite"]])
        row = dict(zip(keys, all_max([row[k] for k in keys])))
        row["slic_rank_composite_min_s"], row["icet_composite_min_s"] = -least[0], -least[1]
        row["composite_s"] = row["frame_s"] - row["local_s"]
        if self.kind == "slic":
            self.view.UpdatePropertyInformation()
            value = self.view.GetPropertyValue
            row.update(compositer_s=value("LastCompositeTime"), slic_bytes=value("LastBytesSent"),
                       slic_status=value("LastFrameStatus"),
                       **{f"slic_{p.lower()}_s": value(f"Last{p}Time") for p in pv_scene.PHASES})
            row["slic_phases_s"] = sum(row[f"slic_{p.lower()}_s"] for p in pv_scene.PHASES)
        else:
            row["compositer_s"] = row["icet_composite"]
        del row["icet_composite"]
        return row

    def delete(self):
        simple.Delete(self.view)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    parser.add_argument("--dims", type=int, default=512)
    parser.add_argument("--sizes", default="1024,2048")
    parser.add_argument("--views", default="slic,icet", help="the order within a round")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--frames", type=int, default=3)
    parser.add_argument("--warmup", type=int, default=1)
    parser.add_argument("--label", default="shm")
    parser.add_argument("--csv", default="")
    args = parser.parse_args()
    ranks = CONTROLLER.GetNumberOfProcesses()
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    vtkTimerLog.SetMaxEntries(100000)
    start = time.monotonic()
    reader = pv_scene.open_ct(args.data)
    volume = simple.ResampleToImage(Input=reader)
    volume.UseInputBounds = 1
    volume.SamplingDimensions = [args.dims] * 3
    volume.UpdatePipeline()
    say(f"[pv_frame_time] {args.label}: {ranks} ranks, CT resampled to {args.dims}^3 in "
        f"{time.monotonic() - start:.1f} s, load {load1():.2f}")
    rows = []
    out = None
    if RANK == 0 and args.csv:
        os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
        new = not os.path.exists(args.csv)
        if not new:
            with open(args.csv) as existing:
                if existing.readline().strip() != ",".join(COLUMNS):
                    raise SystemExit(f"{args.csv} has other columns (an older version's); name another file")
        out = open(args.csv, "a", newline="")
        writer = csv.DictWriter(out, COLUMNS, extrasaction="ignore")
        if new:
            writer.writeheader()
    for size in [int(s) for s in args.sizes.split(",")]:
        for round_ in range(args.rounds):
            for kind in args.views.split(","):
                began, load = time.monotonic(), all_max([load1()])[0]
                run = Run(kind, volume, [size, size])
                frames = []
                for f in range(args.warmup + args.frames):
                    row = run.frame()
                    row.update(label=args.label, ranks=ranks, width=size, height=size, dims=args.dims, view=kind,
                               round=round_ + 1, frame=f, warmup=int(f < args.warmup), load1=load)
                    if out:
                        writer.writerow(row)
                        out.flush()
                    if f >= args.warmup:
                        frames.append(row)
                run.delete()
                rows += frames
                med = {k: statistics.median(r[k] for r in frames)
                       for k in ("frame_s", "local_s", "composite_s", "readback_s", "compositer_s")}
                med["least"] = statistics.median(least_composite(r) for r in frames)
                say(f"[pv_frame_time] {args.label} np{ranks} {size}x{size} {kind} round {round_ + 1}: "
                    f"frame {med['frame_s']:.3f} s, local {med['local_s']:.3f}, composite {med['composite_s']:.3f}, "
                    f"compositer {med['compositer_s']:.4f}, least rank's composite {med['least']:.4f}, readback {med['readback_s']:.4f} "
                    f"({len(frames)} frames, {time.monotonic() - began:.0f} s, load {load:.2f})")
    if out:
        out.close()
    table(rows, args.label, ranks)


def least_composite(row):
    return row["slic_rank_composite_min_s"] if row["view"] == "slic" else row["icet_composite_min_s"]


def table(rows, label, ranks):
    """Medians per size, view and round; SLIC / IceT of the same round side by side."""
    say(f"\n{label}, {ranks} ranks: medians over measured frames (s); ratio = SLIC / IceT")
    say("| size | round | view | frame | local | composite (frame - local) | share | compositer | least rank's composite | readback |")
    say("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    keys = sorted({(r["width"], r["round"]) for r in rows})
    for width, round_ in keys:
        med = {}
        for kind in KINDS:
            picked = [r for r in rows if r["width"] == width and r["round"] == round_ and r["view"] == kind]
            if not picked:
                continue
            med[kind] = {k: statistics.median(r[k] for r in picked)
                         for k in ("frame_s", "local_s", "composite_s", "readback_s", "compositer_s")}
            med[kind]["least"] = statistics.median(least_composite(r) for r in picked)
            m = med[kind]
            say(f"| {width}² | {round_} | {kind} | {m['frame_s']:.3f} | {m['local_s']:.3f} | {m['composite_s']:.3f} | "
                f"{m['composite_s'] / m['frame_s']:.0%} | {m['compositer_s']:.4f} | {m['least']:.4f} | {m['readback_s']:.4f} |")
        if len(med) == 2:
            say(f"| {width}² | {round_} | ratio | {med['slic']['frame_s'] / med['icet']['frame_s']:.2f} | | "
                f"{med['slic']['composite_s'] / med['icet']['composite_s']:.2f} | | | {med['slic']['least'] / med['icet']['least']:.2f} | |")


if __name__ == "__main__":
    main()
