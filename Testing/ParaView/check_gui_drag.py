"""SLICRenderView in ParaView's Qt GUI, rotated by a real mouse drag.

    python3 check_gui_drag.py --ranks 3 --mpiexec MPIEXEC --pvserver PVSERVER --paraview PARAVIEW \
        --plugin SLIC.so --data ct.vti --out DIR

Run it on an X server of its own, as ctest does (xvfb-run -a -s "-noreset -screen 0 1600x1000x24"):
it moves the pointer and types into whatever window lies under it.

1. Starts pvserver on N ranks and the GUI, `paraview --dr --server-url=cs://localhost:PORT
   --script=gui_drag_scene.py`, with PV_PLUGIN_PATH naming the plugin's directory on both sides.
   The script shows the CT as a volume in a SLIC Render View at 400x300 and writes ready.json.
2. Finds the GUI's main window (xdotool search --pid), places it, and finds the view on the
   screen (xwd): the rectangle of the view's background colour, which must be the view's size.
3. Drags across the view with button 1 held (xdotool mousedown, mousemove, mouseup: XTEST
   events, as from a real mouse), waits until the screen settles, and saves the window.
4. Writes dragged.json; the script's timer then reads the GUI's camera, saves the SLIC view's
   image and RenderView's for the same camera on the same server, and writes done.json.
5. Quits the GUI with Ctrl+Q; the server must then exit cleanly (check_client_server.py).

Checks: the camera after the drag differs from the one before (else the drag did nothing), and
the proxy's camera properties agree with the client's vtkCamera; the view on screen changed; the
server's 3 ranks composited with SLIC, without error; the SLIC image matches RenderView's at the
client-server tests' thresholds (pv_scene.Checks.same_image), and on failure both images and their
difference are written beside them. Exits 77 (skipped) only where Qt's platform plugin cannot
start, e.g. without an X display.
"""
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import time

import numpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_client_server as cs  # noqa: E402
import pv_scene  # noqa: E402

SKIPPED = 77
QT_PLATFORM_FAILURES = ("could not connect to display", "no Qt platform plugin could be initialized")
STEP_SECONDS = int(os.environ.get("SLIC_GUI_STEP_SECONDS", 120))
WINDOW = (1280, 900)  # the GUI's main window, placed at the screen's top left
DRAG = (120, 40)  # pixels across the view, from left of its centre to right of it and downwards
DRAG_STEPS = 12


def run(command, timeout=30):
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout)


def qt_cannot_start(paraview):
    """Why Qt's platform plugin cannot start here, or None when it can: paraview --version makes
    its QApplication first, and without a display Qt aborts it."""
    probe = run([paraview, "--version"], timeout=120)
    output = probe.stdout + probe.stderr
    if probe.returncode != 0 and any(text in output for text in QT_PLATFORM_FAILURES):
        return " ".join(line.strip() for line in output.splitlines() if line.strip())[:400]
    return None


def grab(window="root"):
    """The screen (or one window) as rows of RGB pixels, top row first, through xwd: a ZPixmap whose
    pixels are bits_per_pixel / 8 bytes in the header's byte order (Xvfb's at depth 24: 3 bytes,
    in lines padded to 4 bytes a pixel), with the channel masks in the header."""
    data = subprocess.run(["xwd", "-silent", "-root"] if window == "root" else ["xwd", "-silent", "-id", str(window)],
                          capture_output=True, check=True, timeout=30).stdout
    fields = struct.unpack(">25I", data[:100])
    header, version, layout, width, height = fields[0], fields[1], fields[2], fields[4], fields[5]
    byte_order, pixel_bytes, line, masks, colours = fields[7], fields[11] // 8, fields[12], fields[14:17], fields[19]
    if version != 7 or layout != 2 or pixel_bytes not in (3, 4) or line < pixel_bytes * width:
        raise RuntimeError(f"unexpected xwd image: version {version}, format {layout}, {fields[11]} bits a pixel")
    rows = numpy.frombuffer(data, dtype=numpy.uint8, count=height * line, offset=header + 12 * colours)
    pixels = rows.reshape(height, line)[:, :pixel_bytes * width].reshape(height, width, pixel_bytes).astype(numpy.int64)
    order = range(pixel_bytes) if byte_order == 0 else reversed(range(pixel_bytes))  # 0: least significant first
    words = sum(pixels[:, :, byte] << (8 * shift) for shift, byte in enumerate(order))
    return numpy.dstack([(words & mask) >> ((mask & -mask).bit_length() - 1) for mask in masks]).astype(int)


def save_png(pixels, path):
    height, width, _ = pixels.shape
    return pv_scene.image_difference.write_png((width, height, 1), pixels[::-1].reshape(-1, 3), path)


def find_view(screen, background, size):
    """The view's rectangle (x, y, width, height) on the screen: the bounding box of its
    background colour, which nothing else in the window has; None until it shows at its size."""
    rows, columns = numpy.nonzero((abs(screen - background).max(axis=2) <= 1))
    if rows.size == 0:
        return None
    x, y = int(columns.min()), int(rows.min())
    box = (x, y, int(columns.max()) - x + 1, int(rows.max()) - y + 1)
    return box if abs(box[2] - size[0]) <= 2 and abs(box[3] - size[1]) <= 2 else None


def wait_for(what, test, gui, seconds=STEP_SECONDS, every=0.5):
    """test()'s first value other than None within seconds, while the GUI runs; raises otherwise."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = test()
        if value is not None:
            return value
        if gui.poll() is not None:
            raise RuntimeError(f"the GUI exited (status {gui.returncode}) before {what}")
        time.sleep(every)
    raise RuntimeError(f"no {what} within {seconds} s")


def read_json(path):
    if not os.path.exists(path):
        return None
    with open(path) as stream:
        content = json.load(stream)
    if "error" in content:
        raise RuntimeError(f"the GUI's script failed: {content['error']}")
    return content


def main_window(gui):
    """The GUI's largest window, its main window (xdotool's --onlyvisible with --pid finds none)."""
    found = run(["xdotool", "search", "--pid", str(gui.pid)]).stdout.split()
    sizes = {}
    for window in found:
        geometry = dict(line.split("=", 1) for line in run(["xdotool", "getwindowgeometry", "--shell", window])
                        .stdout.split())
        sizes[window] = int(geometry["WIDTH"]) * int(geometry["HEIGHT"])
    return max(sizes, key=sizes.get) if sizes else None


def settled_screen(what, gui):
    """The screen once two grabs half a second apart agree: the GUI has drawn what it will."""
    previous = [grab()]

    def test():
        time.sleep(0.5)
        current = grab()
        same = numpy.array_equal(current, previous[0])
        previous[0] = current
        return current if same else None
    return wait_for(what, test, gui, every=0)


def drag(view_box):
    x, y, width, height = view_box
    start = (x + width // 2 - DRAG[0] // 2, y + height // 2 - DRAG[1] // 2)
    command = ["xdotool", "mousemove", str(start[0]), str(start[1]), "sleep", "0.2", "mousedown", "1"]
    for step in range(1, DRAG_STEPS + 1):
        command += ["sleep", "0.05", "mousemove", str(start[0] + DRAG[0] * step // DRAG_STEPS),
                    str(start[1] + DRAG[1] * step // DRAG_STEPS)]
    command += ["sleep", "0.2", "mouseup", "1"]
    print("drag:", " ".join(command[1:]), flush=True)
    subprocess.run(command, check=True, timeout=60)


def differ(a, b, tolerance=1e-6):
    return max(abs(u - v) for u, v in zip(a, b)) > tolerance


def check_cameras(checks, before, after):
    b, a = before["vtkCamera"], after["vtkCamera"]
    moved = differ(b["position"], a["position"]) or differ(b["view_up"], a["view_up"])
    checks.expect(moved, f"the drag moved the GUI's camera: position {b['position']} -> {a['position']},"
                  f" view-up {b['view_up']} -> {a['view_up']}")
    properties = after["properties"]
    checks.expect(not differ(properties["CameraPosition"], a["position"], 1e-9)
                  and not differ(properties["CameraViewUp"], a["view_up"], 1e-9),
                  "the view proxy's camera properties hold the GUI's camera after the drag")


def check_statistics(checks, stats, ranks):
    checks.expect(stats["error"] == "" and stats["status"] == 0 and stats["parallel"] == 1 and stats["bytes"] > 0
                  and stats["outside_footprint"] == 0,
                  f"the server's {ranks} ranks composited the saved image with SLIC: status {stats['status']},"
                  f" error {stats['error']!r}, {stats['bytes']} bytes sent, {stats['outside_footprint']} pixels outside"
                  " the footprints")


def gui_session(args, port, checks):
    for name in ("ready.json", "dragged.json", "done.json", "gui-slic-difference.png"):
        if os.path.exists(os.path.join(args.out, name)):
            os.remove(os.path.join(args.out, name))
    environment = dict(os.environ, SLIC_GUI_OUT=args.out, SLIC_GUI_DATA=args.data, SLIC_GUI_TESTING=HERE,
                       SLIC_GUI_SIZE="x".join(map(str, args.size)))
    command = [args.paraview, "--dr", f"--server-url=cs://localhost:{port}",
               "--script=" + os.path.join(HERE, "gui_drag_scene.py")]
    print("GUI:", " ".join(command), flush=True)
    log_path = os.path.join(args.out, "paraview.log")
    with open(log_path, "w") as log:
        gui = subprocess.Popen(command, env=environment, stdout=log, stderr=subprocess.STDOUT)
    start = time.monotonic()
    try:
        ready = wait_for("ready.json from the GUI's script", lambda: read_json(os.path.join(args.out, "ready.json")),
                         gui)
        print(f"the GUI shows the scene after {time.monotonic() - start:.1f} s", flush=True)
        window = wait_for("main window", lambda: main_window(gui), gui)
        subprocess.run(["xdotool", "windowmove", "--sync", window, "0", "0"], timeout=30)
        subprocess.run(["xdotool", "windowsize", "--sync", window, *map(str, WINDOW)], timeout=30)
        background = numpy.array(ready["background"])
        box = wait_for(f"view of {args.size[0]}x{args.size[1]} with the background {list(background)} on the screen",
                       lambda: find_view(grab(), background, args.size), gui)
        print("the view on the screen (x, y, width, height):", box, flush=True)
        before = settled_screen("screen that settles before the drag", gui)
        drag(box)
        after = settled_screen("screen that settles after the drag", gui)
        x, y, width, height = box
        change = pv_scene.image_difference.difference(before[y:y + height, x:x + width].reshape(-1, 3),
                                                      after[y:y + height, x:x + width].reshape(-1, 3))[0]
        checks.expect(change > 1.0, f"the view on the screen changed with the drag (mean {change:.2f} levels)")
        shot = save_png(grab(window), os.path.join(args.out, "gui-window.png"))
        print("the window after the drag:", shot, flush=True)
        with open(os.path.join(args.out, "dragged.json"), "w") as stream:
            json.dump({"view": box}, stream)
        done = wait_for("done.json from the GUI's script", lambda: read_json(os.path.join(args.out, "done.json")), gui)
        check_cameras(checks, ready["camera_before"], done["camera_after"])
        check_statistics(checks, done["statistics"], args.ranks)
        checks.same_image(done["slic"], done["renderview"],
                          f"the SLIC view after the drag against RenderView for the GUI's camera, {args.ranks} ranks")
        quit_gui(checks, gui, window)
    except RuntimeError as error:
        checks.expect(False, str(error))
        print("the screen then:", save_png(grab(), os.path.join(args.out, "gui-screen-on-failure.png")), flush=True)
    finally:
        if gui.poll() is None:
            gui.kill()
            gui.wait()
        if checks.failures:
            with open(log_path) as log:
                print("the GUI's output, last lines:\n" + "".join(log.readlines()[-40:]), flush=True)
    print(f"the GUI session took {time.monotonic() - start:.1f} s", flush=True)
    return 1 if checks.failures else 0


def quit_gui(checks, gui, window):
    """Ctrl+Q, File > Exit's shortcut, typed with the pointer over the focused main window."""
    subprocess.run(["xdotool", "mousemove", "--window", window, "300", "10", "windowfocus", "--sync", window,
                    "key", "ctrl+q"], timeout=30)
    try:
        status = gui.wait(timeout=60)
    except subprocess.TimeoutExpired:
        status = None
    checks.expect(status == 0, f"Ctrl+Q quits the GUI with status 0 within 60 s (status {status})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    for name in ("mpiexec", "pvserver", "paraview", "plugin", "data", "out"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--ranks", type=int, default=3)
    parser.add_argument("--size", type=lambda text: [int(v) for v in text.split("x")], default=[400, 300])
    args = parser.parse_args()
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    reason = qt_cannot_start(args.paraview)
    if reason:
        print(f"skipped: Qt's platform plugin cannot start ParaView's GUI here: {reason}", flush=True)
        return SKIPPED
    missing = [tool for tool in ("xdotool", "xwd") if shutil.which(tool) is None]
    if missing:
        print(f"FAILED: {' and '.join(missing)} not found (Debian's xdotool and x11-apps; ./slic setup installs them)")
        return 1
    os.environ["PV_PLUGIN_PATH"] = os.path.dirname(os.path.abspath(args.plugin))  # the server and the GUI
    checks = pv_scene.Checks()
    start = time.monotonic()
    failures, _ = cs.run_with_server(args, lambda port: gui_session(args, port, checks))
    for failure in failures:
        print("FAILED:", failure, flush=True)
    print(f"gui drag: {time.monotonic() - start:.1f} s; "
          + ("all checks passed" if not failures else f"{len(failures)} failure(s)"), flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
