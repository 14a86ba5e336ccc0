"""The pvpython client of check_server_rank_killed.py: renders the CT in SLICRenderView on the
server again and again, printing "render N" after each, until the server goes away."""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from paraview import simple  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--renders", type=int, default=400)
    args = parser.parse_args()
    simple.Connect("localhost", args.port)
    simple.LoadPlugin(args.plugin, remote=True, ns=globals())
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    simple.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0
    reader = pv_scene.open_ct(args.data)
    view = pv_scene.new_view("SLICRenderView")
    pv_scene.show_volume(view, reader)
    pv_scene.place_camera(view, reader)
    for render in range(1, args.renders + 1):
        view.GetActiveCamera().Azimuth(3)
        start = time.monotonic()
        simple.Render(view)
        print(f"render {render} returned after {time.monotonic() - start:.2f} s", flush=True)


if __name__ == "__main__":
    main()
