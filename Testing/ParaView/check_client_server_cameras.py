"""Random cameras in client-server mode: SLICRenderView against RenderView on one pvserver.

    python3 check_client_server_cameras.py --ranks 4 --mpiexec MPIEXEC --pvserver PVSERVER \
        --pvpython PVPYTHON --plugin SLIC.so --data ct.vti --out DIR [--cameras 10] [--seed S]

What is tested: cameras moved through the client's vtkCamera (view.GetActiveCamera() in
pvpython), with the operation mix of check_random_cameras.py (random_scenes.py), reach the
server's ranks and composite right. For each camera the CT volume is rendered on the server in a
RenderView (IceT) and in a SLICRenderView, both cameras made alike from the same start; the
screenshots must agree (at most 0.1% of pixels beyond 16 levels) and the SLIC view must report
no compositing error (nor pixels outside the footprints, where the plugin checks them).

How: this file is both the driver and the client. As the driver (plain /usr/bin/python3) it
starts pvserver under mpiexec on a free port, runs itself under pvpython with --client, and
expects the server to exit cleanly after the client (check_client_server.py's helpers, every wait
bounded, the server's process group killed on failure). Seeds as in check_random_cameras.py: two
fixed and one new per run, printed; --seed S replays with S alone.
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
FIXED_SEEDS = (1, 20240607)
BEYOND = 0.001
CLIENT_SECONDS = 480


def parse():
    import check_client_server as cs  # its helpers; no ParaView needed here
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    cs.add_self_client_arguments(parser, ranks=4)
    parser.add_argument("--cameras", type=int, default=10)
    parser.add_argument("--seed", type=int, help="every camera from this seed")
    parser.add_argument("--seeds", help="(with --client) the seeds, comma separated")
    return parser.parse_args()


# -- the driver (/usr/bin/python3) ----------------------------------------------------------------

def drive(args):
    import check_client_server as cs  # its helpers; no ParaView needed here
    seeds = [args.seed] if args.seed is not None else list(FIXED_SEEDS) + [int(time.time() * 1000) % (2 ** 31 - 1) + 1]
    failures, _ = cs.run_with_server(args, lambda port: run_client(args, port, seeds))
    for failure in failures:
        print("FAILED:", failure, flush=True)
    print("client-server cameras: " + ("all checks passed" if not failures else f"{len(failures)} failure(s)"),
          flush=True)
    return 1 if failures else 0


def run_client(args, port, seeds):
    import check_client_server as cs
    command = [args.pvpython, os.path.abspath(__file__), "--client", "--port", str(port), "--plugin", args.plugin,
               "--data", args.data, "--out", args.out, "--cameras", str(args.cameras), "--ranks", str(args.ranks)]
    return cs.run_pvpython(command + ["--seeds", ",".join(str(s) for s in seeds)], CLIENT_SECONDS)


# -- the client (pvpython) ------------------------------------------------------------------------

def client(args, seeds):
    from paraview import simple
    import pv_scene
    import random_scenes as rs
    pv_scene.connect(args.port, args.plugin)
    for seed in seeds:
        print(f"seed {seed}", flush=True)
    sources = rs.Sources(args.data)
    views = {kind: rs.new_view(kind) for kind in ("RenderView", "SLICRenderView")}
    for view in views.values():
        bounds = rs.ct_volume(view, sources)
        simple.Render(view)
    checks, worst = pv_scene.Checks(), [0.0, 0.0]
    for index in range(args.cameras):
        kind = rs.KINDS[index % len(rs.KINDS)]
        case = rs.camera_case(seeds[index % len(seeds)], "client_server", index, kind, rs.ODD_SIZE)
        case, _ = rs.settle(views["RenderView"], case, bounds)
        check_camera(checks, worst, args, case, views, bounds)
    print(f"{args.cameras} cameras on {args.ranks} server ranks: worst {100 * worst[0]:.3f}% of pixels beyond 16"
          f" levels, worst mean {worst[1]:.3f}", flush=True)
    for view in views.values():
        simple.Delete(view)
    simple.Disconnect()
    checks.finish()


def check_camera(checks, worst, args, case, views, bounds):
    from paraview import simple
    import pv_scene
    import random_scenes as rs
    states, paths = {}, {}
    for kind, view in views.items():
        states[kind] = rs.make_camera(view, case, bounds)
        paths[kind] = os.path.join(args.out, f"seed{case['seed']}-client_server-{case['index']}-{kind}.png")
        view.ViewSize = case["size"]
        simple.SaveScreenshot(paths[kind], view, ImageResolution=case["resolution"])
    problems = rs.statistics_problems(views["SLICRenderView"])
    stats = pv_scene.statistics(views["SLICRenderView"])
    load = pv_scene.image_difference.load_png
    reference = load(paths["RenderView"])
    # A camera that looks away from the volume sees nothing, and then nothing is sent, rightly. A
    # magnified screenshot is rendered in tiles, and the statistics are the last tile's, which may
    # show nothing.
    shows_data = bool((abs(reference - reference[0]) > 16).any()) and not rs.tiled(case)
    if stats["parallel"] != 1 or (stats["bytes"] <= 0 and shows_data):
        problems.append(f"the server's ranks did not composite ({stats['bytes']} bytes sent)")
    if states["RenderView"] != states["SLICRenderView"]:
        problems.append("the two views' cameras differ")
    mean, share = pv_scene.image_difference.difference(load(paths["SLICRenderView"]), reference)
    worst[0], worst[1] = max(worst[0], share), max(worst[1], mean)
    ok = share <= BEYOND and not problems
    text = (f"{rs.describe(case)} on {args.ranks} server ranks against RenderView: {100 * share:.3f}% of pixels"
            f" beyond 16 levels (at most {100 * BEYOND:.1f}%), mean {mean:.3f}" + "".join("; " + p for p in problems))
    if ok:
        for path in paths.values():
            os.remove(path)
    else:
        difference = rs.write_difference(paths["SLICRenderView"], paths["RenderView"],
                                         paths["SLICRenderView"][:-4] + "-difference.png")
        text += (f"; images {paths['SLICRenderView']}, {paths['RenderView']}, {difference};"
                 f" replay: --seed {case['seed']} (case {case['index']})")
    checks.expect(ok, text)


def main():
    args = parse()
    os.makedirs(args.out, exist_ok=True)
    if args.client:
        client(args, [int(s) for s in args.seeds.split(",")])
        return 0
    return drive(args)


if __name__ == "__main__":
    sys.exit(main())
