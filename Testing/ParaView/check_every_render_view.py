"""ParaView's RenderView composited with SLIC through the settings' switch, in pvbatch.

    PARAVIEW_LOG_RENDERING_VERBOSITY=INFO mpiexec -n N pvbatch --force-offscreen-rendering --dr \
        -l DIR/render.log,INFO check_every_render_view.py --plugin SLIC.so --data ct.vti \
        --log DIR/render.log --out DIR

What is tested, on every rank (each rank's rendering log says which compositing ran):
- with the plugin loaded, RenderView's object is a vtkSLICOrIceTRenderView; one made while
  CompositeEveryRenderViewWithSLIC is off composites with IceT: no SLIC entry in any log;
- one made while it is on composites with SLIC (through vtkSLICSynchronizedRenderers), every
  frame, with the settings' algorithm, and its image matches the IceT view's; the view made before
  keeps IceT;
- the view follows later changes of the settings' options (DirectSend, dense), and a raw value
  outside an option's domain is refused on every rank, with the image still right;
- a view made after the switch is off again composites with IceT; SLIC Render Views composite
  with SLIC whatever the switch says.
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from paraview.modules.vtkRemotingCore import vtkProcessModule  # noqa: E402

SCOPE = re.compile(r"\{ .*: SLIC composite \((\w+)\)$")


class Ranks:
    """What each rank's rendering log says was composited with SLIC since the last look."""

    def __init__(self, log, ranks):
        self.log, self.ranks = log, ranks
        self.lines_read = [0] * ranks

    def since_last_look(self):
        """Per rank: the algorithms of the new "SLIC composite" scopes, and the new log lines."""
        scopes, lines = [], []
        for rank in range(self.ranks):
            with open(f"{self.log}.{rank}") as log:
                rank_lines = log.read().splitlines()
            new = rank_lines[self.lines_read[rank]:]
            self.lines_read[rank] = len(rank_lines)
            scopes.append([m.group(1) for m in map(SCOPE.search, new) if m])
            lines.append(new)
        return scopes, lines


def show_ct(view, reader):
    pv_scene.show_volume(view, reader)
    pv_scene.place_camera(view, reader)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    parser.add_argument("--log", required=True, help="the file given to pvbatch's -l, without the .<rank>")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    servermanager.vtkSMParaViewPipelineController().UpdateSettingsProxies(servermanager.ActiveConnection.Session)
    settings = simple.GetSettingsProxy("SLIC")
    reader = pv_scene.open_ct(args.data)
    checks = pv_scene.Checks()
    logs = Ranks(args.log, ranks)

    def composited(what, algorithm):
        """Every rank's log gained SLIC scopes, all of them for algorithm."""
        scopes, _ = logs.since_last_look()
        checks.expect(all(s and set(s) == {algorithm} for s in scopes),
                      f"{what}: composited with SLIC ({algorithm}) on every rank: new log scopes {scopes}")

    def not_composited(what):
        scopes, _ = logs.since_last_look()
        checks.expect(not any(scopes), f"{what}: composited with IceT, no SLIC scope in any rank's log ({scopes})")

    checks.expect(settings.CompositeEveryRenderViewWithSLIC == 0, "the switch is off by default")
    icet = pv_scene.new_view("RenderView")
    checks.expect(icet.GetClientSideObject().GetClassName() == "vtkSLICOrIceTRenderView",
                  f"RenderView's object is {icet.GetClientSideObject().GetClassName()}")
    show_ct(icet, reader)
    icet_path = pv_scene.save(icet, os.path.join(args.out, f"icet-np{ranks}.png"))
    not_composited("a RenderView made while the switch is off")

    settings.CompositeEveryRenderViewWithSLIC = 1
    slic = pv_scene.new_view("RenderView", reference=False)
    show_ct(slic, reader)
    path = pv_scene.save(slic, os.path.join(args.out, f"slic-np{ranks}.png"))
    composited("a RenderView made while the switch is on", "SLIC")
    synchronizers = {name: f"ParallelSynchronizer: {name}" in str(view.GetClientSideObject())
                     for name, view in (("vtkIceTSynchronizedRenderers", icet), ("vtkSLICSynchronizedRenderers", slic))}
    checks.expect(all(synchronizers.values()), f"the views' parallel synchronizers, on rank 0: {synchronizers}")
    checks.same_image(path, icet_path, "RenderView composited with SLIC against IceT")
    simple.Render(icet)
    not_composited("the RenderView made before, rendered again")

    settings.CompositingAlgorithm = "DirectSend"
    settings.ActivePixelEncoding = 0
    path = pv_scene.save(slic, os.path.join(args.out, f"slic-directsend-np{ranks}.png"))
    composited("after the settings' algorithm changed", "DirectSend")
    checks.same_image(path, icet_path, "DirectSend, dense, against IceT")

    radix_k = settings.SMProxy.GetProperty("RadixK")
    radix_k.SetElement(0, 1)  # past the settings' domain, as a raw property value can be
    settings.SMProxy.UpdateVTKObjects()
    settings.CompositingAlgorithm = "RadixK"
    path = pv_scene.save(slic, os.path.join(args.out, f"slic-radixk-np{ranks}.png"))
    scopes, lines = logs.since_last_look()
    refused = [any("RadixK 1 is not one of 2, 3, 4, ...; unchanged" in line for line in rank) for rank in lines]
    checks.expect(all(refused) and all(s and set(s) == {"RadixK"} for s in scopes),
                  f"a raw RadixK 1 from the settings is refused on every rank ({refused}), and RadixK composites"
                  f" with its k unchanged ({scopes})")
    checks.same_image(path, icet_path, "RadixK against IceT")

    settings.CompositeEveryRenderViewWithSLIC = 0
    later = pv_scene.new_view("RenderView")
    show_ct(later, reader)
    pv_scene.save(later, os.path.join(args.out, f"icet-again-np{ranks}.png"))
    not_composited("a RenderView made after the switch is off again")
    own = pv_scene.new_view("SLICRenderView")
    show_ct(own, reader)
    simple.Render(own)
    stats = pv_scene.statistics(own)
    checks.expect(stats["parallel"] == 1 and stats["status"] == 0,
                  f"a SLIC Render View composites with SLIC whatever the switch (status {stats['status']})")
    for view in (icet, slic, later, own):
        simple.Delete(view)
    checks.finish()  # prints "all checks passed"


if __name__ == "__main__":
    main()
