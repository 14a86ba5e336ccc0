"""The pvpython client of check_client_server.py.

Connects to the server, loads the plugin there (remotely) and here, volume-renders the CT in
SLICRenderView on the server's ranks, compares the screenshot with the baseline pv-ct-np4.png
and reads the view's statistics from the server. With one rank there is nothing to composite,
and the view must still render.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from paraview import simple  # noqa: E402


def render_and_check(checks, args):
    simple.LoadPlugin(args.plugin, remote=True, ns=globals())
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    # Render on the server whatever the data's size, so that the ranks composite.
    simple.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0
    reader = pv_scene.open_ct(args.data)
    view = pv_scene.new_view("SLICRenderView")
    view.CompositingAlgorithm = "SLIC"
    pv_scene.show_volume(view, reader)
    pv_scene.place_camera(view, reader)
    path = pv_scene.save(view, os.path.join(args.out, f"client-server-ct-np{args.ranks}.png"))
    checks.same_image(path, os.path.join(args.baselines, "pv-ct-np4.png"),
                      f"client-server volume on {args.ranks} rank(s) against the baseline")
    stats = pv_scene.statistics(view)
    checks.expect(stats["error"] == "", f"no compositing error ({stats['error']!r})")
    if args.ranks > 1:
        checks.expect(stats["parallel"] == 1, "the server's ranks composite with SLIC")
        checks.expect(stats["bytes"] > 0 and stats["into_host"] > 0,
                      f"{stats['bytes']} bytes sent, {stats['into_host']} into the host on {args.ranks} ranks")
    else:
        checks.expect(stats["parallel"] == 0 and stats["bytes"] == 0,
                      f"one rank composites nothing ({stats['bytes']} bytes)")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--ranks", type=int, required=True)
    for name in ("plugin", "data", "baselines", "out"):
        parser.add_argument("--" + name, required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    checks = pv_scene.Checks()
    simple.Connect("localhost", args.port)
    render_and_check(checks, args)
    simple.Disconnect()
    checks.finish()


if __name__ == "__main__":
    main()
