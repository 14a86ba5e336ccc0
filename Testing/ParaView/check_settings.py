"""The settings proxy SLIC as the defaults of new SLIC Render Views, in pvbatch.

    mpiexec -n N pvbatch --force-offscreen-rendering check_settings.py --plugin SLIC.so --data ct.vti

What is tested:
- after LoadPlugin alone the settings proxy does not exist (pvbatch and pvpython do not create
  plugins' settings proxies in ParaView 5.11), and a new view has the XML defaults;
- vtkSMParaViewPipelineController.UpdateSettingsProxies creates it; with its options changed, a
  new view starts with them, on the server's view too (<name>Info), and composites with them
  (DirectSend encoded, with Zstd; the same uncompressed then sends more bytes);
- a property given to CreateView wins over the settings, and a property set on the view unlinks
  it: changing the settings afterwards changes only the properties the view still follows.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_scene  # noqa: E402
from paraview import servermanager, simple  # noqa: E402

OPTIONS = {"CompositingAlgorithm": "DirectSend", "ActivePixelEncoding": 1, "AssignmentRule": "Paper",
           "RadixK": 4, "Compression": "Zstd", "MarginPixels": 2, "FootprintCheck": 1}
DEFAULTS = {"CompositingAlgorithm": "SLIC", "ActivePixelEncoding": 0, "AssignmentRule": "HostAware",
            "RadixK": 8, "Compression": "Auto", "MarginPixels": 1, "FootprintCheck": 0}


def values(proxy):
    return {name: proxy.GetPropertyValue(name) for name in OPTIONS}


def composite(view, reader):
    pv_scene.show_volume(view, reader)
    pv_scene.place_camera(view, reader)
    simple.Render(view)
    return pv_scene.statistics(view)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="ct.vti")
    args = parser.parse_args()
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = pv_scene.open_ct(args.data)
    checks = pv_scene.Checks()
    pxm = servermanager.ProxyManager()
    checks.expect(pxm.GetProxy("settings", "SLIC") is None, "LoadPlugin alone creates no SLIC settings proxy")
    view = simple.CreateView("SLICRenderView")
    checks.expect(values(view) == DEFAULTS, f"without the settings, a new view has the XML defaults {values(view)}")
    simple.Delete(view)

    servermanager.vtkSMParaViewPipelineController().UpdateSettingsProxies(servermanager.ActiveConnection.Session)
    settings = simple.GetSettingsProxy("SLIC")
    checks.expect(settings is not None and values(settings) == DEFAULTS,
                  f"UpdateSettingsProxies creates it, with the defaults {values(settings) if settings else None}")
    for name, value in OPTIONS.items():
        setattr(settings, name, value)
    view = simple.CreateView("SLICRenderView")
    view.ViewSize = pv_scene.SIZE
    checks.expect(values(view) == OPTIONS, f"a new view starts with the settings {values(view)}")
    stats = composite(view, reader)
    numbers = {name: view.SMProxy.GetProperty(name).GetElement(0) for name in OPTIONS}
    checks.expect(all(stats["settings"][name] == value for name, value in numbers.items()),
                  f"the server's view holds them {stats['settings']}")
    checks.expect(stats["status"] == 0 and stats["parallel"] == 1 and stats["bytes"] > 0,
                  f"and composites with them (status {stats['status']}, {stats['bytes']} bytes)")
    settings.Compression = "Off"  # the view still follows the settings: its next frame is uncompressed
    simple.Render(view)
    uncompressed = pv_scene.statistics(view)
    checks.expect(view.Compression == "Off" and uncompressed["settings"]["Compression"] == 0 and
                  uncompressed["bytes"] > stats["bytes"],
                  f"a view follows the settings it has not set: Off sent {uncompressed['bytes']} bytes,"
                  f" Zstd {stats['bytes']}")

    view.MarginPixels = 3  # set on the view: unlinked
    settings.MarginPixels = 5
    settings.RadixK = 6
    checks.expect(view.MarginPixels == 3 and view.RadixK == 6,
                  f"a property set on the view no longer follows the settings (MarginPixels {view.MarginPixels},"
                  f" RadixK {view.RadixK})")
    simple.Delete(view)
    given = simple.CreateView("SLICRenderView", CompositingAlgorithm="RadixK")
    checks.expect(given.CompositingAlgorithm == "RadixK" and given.MarginPixels == 5,
                  f"a property given to CreateView wins over the settings ({given.CompositingAlgorithm},"
                  f" MarginPixels {given.MarginPixels} from the settings)")
    simple.Delete(given)
    checks.finish()


if __name__ == "__main__":
    main()
