"""SLICRenderView's compositing options, and raw values outside their domains, in client-server
mode: pvserver on N ranks.

    python3 check_client_server_properties.py --ranks 3 --mpiexec MPIEXEC --pvserver PVSERVER \
        --pvpython PVPYTHON --plugin SLIC.so --data ct.vti --out DIR

What is tested: first a pvpython client sets each compositing option to values in its domain
(AssignmentRule, RadixK, Compression, MarginPixels): the server's view must hold each (<name>Info),
every frame must composite into RenderView's image with sound phase times, and the bytes must move
as the option says (pv_scene.check_compositing_options). Then it sets each property in REFUSED to
a value outside its domain through the raw property (SetElement and UpdateVTKObjects, which no
domain checks), rendering after each. Every server rank must refuse each value with an error on its
stderr, exactly once; the client must read the refusal (LastPropertyError) and the settings the
server kept (<name>Info); each next frame must composite as before and match RenderView's image on
the same server (pv_scene.check_refused_values).

How: this file is both the driver and the client, as check_client_server_cameras.py is. The
driver (plain /usr/bin/python3) starts pvserver under mpiexec with --tag-output, so that each line
of the server's output names its rank, runs itself under pvpython with --client, expects the
server to exit cleanly, and then reads every rank's errors from the output. Every wait is bounded.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_client_server as cs  # noqa: E402 (its helpers; no ParaView needed here)
# (property, value): each outside its domain, as a script past the domain sends it.
REFUSED = (("CompositingAlgorithm", 7), ("ActivePixelEncoding", 5), ("FootprintCheck", 3), ("AssignmentRule", 5),
           ("RadixK", 1), ("MarginPixels", -1), ("Compression", 7))
# "[job,rank]<stderr>:" then vtkLogger's "ERR|" line, as mpiexec --tag-output prints it.
REFUSAL = re.compile(r"^\[\d+,(\d+)\]<stderr>:.*ERR\|.*vtkSLICRenderView.*: (\w+ -?\d+) is not one of")


def parse():
    return cs.parse_self_client(__doc__, ranks=3)


# -- the driver (/usr/bin/python3) ----------------------------------------------------------------

def drive(args):
    failures, lines = cs.run_with_server(args, lambda port: run_client(args, port), ["--tag-output"])
    failures += refusal_failures(lines, args.ranks)
    return cs.report(failures, "client-server properties")


def refusal_failures(lines, ranks):
    """Every rank must have printed each refusal once, and no other."""
    printed = {rank: [] for rank in range(ranks)}
    for line in lines:
        match = REFUSAL.match(line)
        if match:
            printed.setdefault(int(match.group(1)), []).append(match.group(2))
    expected = sorted(f"{name} {value}" for name, value in REFUSED)
    failures = []
    for rank, refusals in sorted(printed.items()):
        ok = sorted(refusals) == expected
        print(("ok: " if ok else "FAILED: ") + f"server rank {rank} printed the refusals {refusals}", flush=True)
        if not ok:
            failures.append(f"server rank {rank} printed the refusals {refusals}, not {expected}")
    return failures


def run_client(args, port):
    return cs.run_self_client(args, port, __file__)


# -- the client (pvpython) ------------------------------------------------------------------------

def client(args):
    from paraview import simple
    import pv_scene
    pv_scene.connect(args.port, args.plugin)
    reader = pv_scene.open_ct(args.data)
    reference = os.path.join(args.out, f"icet-ct-np{args.ranks}.png")
    for kind in ("RenderView", "SLICRenderView"):
        view = pv_scene.new_view(kind)
        pv_scene.show_volume(view, reader)
        pv_scene.place_camera(view, reader)
        if kind == "RenderView":
            pv_scene.save(view, reference)
            simple.Delete(view)
    checks = pv_scene.Checks()
    stats = pv_scene.statistics(view)
    checks.expect(stats["parallel"] == 1, f"the {args.ranks} server ranks composite with SLIC")
    pv_scene.check_compositing_options(checks, view, reference, args.out, f"{args.ranks} server ranks", args.ranks)
    pv_scene.check_refused_values(checks, view, REFUSED, reference, args.out, f"{args.ranks} server ranks")
    simple.Delete(view)
    simple.Disconnect()
    checks.finish()


if __name__ == "__main__":
    sys.exit(cs.self_client_main(parse(), client, drive))
