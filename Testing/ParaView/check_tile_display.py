"""SLICRenderView on a tiled display: pvserver on N ranks with --tdx=N, a pvpython client.

    python3 check_tile_display.py --ranks 2 --mpiexec MPIEXEC --pvserver PVSERVER \
        --pvpython PVPYTHON --plugin SLIC.so --data ct.vti --out DIR

What is tested: on a tiled display each server rank shows its own tile, which IceT composites and
SLIC, which makes one image on one rank, does not. A SLIC Render View there must composite with
IceT, say so once on every server rank, and show what RenderView shows: the client checks that
the view did not composite with SLIC, reported no compositing error, and saved RenderView's image
of the CT; the driver checks each rank's warning.

How: this file is both the driver and the client, as check_client_server_properties.py is.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_client_server as cs  # noqa: E402 (its helpers; no ParaView needed here)
# "[job,rank]<stderr>:" then vtkLogger's "WARN|" line, as mpiexec --tag-output prints it.
WARNING = re.compile(r"^\[\d+,(\d+)\]<stderr>:.*WARN\|.*SLICRenderView composites with IceT in tile-display")


def parse():
    return cs.parse_self_client(__doc__, ranks=2)


def drive(args):
    failures, lines = cs.run_with_server(args, lambda port: run_client(args, port), ["--tag-output"],
                                         [f"--tdx={args.ranks}"])
    warned = {}
    for line in lines:
        match = WARNING.match(line)
        if match:
            warned[int(match.group(1))] = warned.get(int(match.group(1)), 0) + 1
    for rank in range(args.ranks):
        ok = warned.get(rank) == 1
        print(("ok: " if ok else "FAILED: ") + f"server rank {rank} warned {warned.get(rank, 0)} time(s)", flush=True)
        if not ok:
            failures.append(f"server rank {rank} warned {warned.get(rank, 0)} time(s) that it composites with IceT")
    return cs.report(failures, "tile display")


def run_client(args, port):
    return cs.run_self_client(args, port, __file__)


def client(args):
    from paraview import simple
    import pv_scene
    pv_scene.connect(args.port, args.plugin)
    reader = pv_scene.open_ct(args.data)
    checks = pv_scene.Checks()
    paths = {}
    for kind in ("RenderView", "SLICRenderView"):
        view = pv_scene.new_view(kind)
        pv_scene.show_volume(view, reader)
        pv_scene.place_camera(view, reader)
        paths[kind] = os.path.join(args.out, f"tile-display-{kind}.png")
        pv_scene.save(view, paths[kind])
        if kind == "SLICRenderView":
            stats = pv_scene.statistics(view)
            checks.expect(stats["parallel"] == 0, f"the SLIC view composites with IceT (parallel {stats['parallel']})")
            checks.expect(stats["error"] == "", f"no compositing error ({stats['error']!r})")
        simple.Delete(view)
    load = pv_scene.image_difference.load_png
    mean, share = pv_scene.image_difference.difference(load(paths["SLICRenderView"]), load(paths["RenderView"]))
    checks.expect(share == 0.0, f"the SLIC view's image is RenderView's: {100 * share:.3f}% of pixels beyond 16"
                                f" levels, mean {mean:.3f}")
    simple.Disconnect()
    checks.finish()


if __name__ == "__main__":
    sys.exit(cs.self_client_main(parse(), client, drive))
