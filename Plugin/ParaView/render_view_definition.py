"""Writes the plugin's redefinition of the proxy RenderView: ParaView's own definition, as the
installed ParaView holds it, with vtkSLICOrIceTRenderView as its class.

    pvpython --no-mpi render_view_definition.py OUTPUT.xml

Copied at build time rather than written by hand, so that it stays ParaView's definition: a plugin
replaces a proxy definition whole (vtkSIProxyDefinitionManager), and 5.11's is 124 elements.
"""
import ctypes
import os
import sys

from paraview import servermanager, simple  # noqa: F401 (simple connects the builtin session)

PARAVIEW_CLASS = "vtkPVRenderView"
SLIC_CLASS = "vtkSLICOrIceTRenderView"


def printed_xml(element, path):
    """vtkPVXMLElement.PrintXML writes to the process's standard output: into path, for once."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(path, "w") as out:
        os.dup2(out.fileno(), 1)
        try:
            element.PrintXML()
            ctypes.CDLL(None).fflush(None)
        finally:
            os.dup2(saved, 1)
            os.close(saved)
    with open(path) as out:
        return out.read()


def main():
    output = sys.argv[1]
    definitions = servermanager.ProxyManager().GetProxyDefinitionManager()
    render_view = definitions.GetProxyDefinition("views", "RenderView")
    if render_view is None or render_view.GetAttribute("class") != PARAVIEW_CLASS:
        found = render_view.GetAttribute("class") if render_view else "no definition"
        sys.exit(f"ParaView's RenderView is {found}, not {PARAVIEW_CLASS}: the SLIC plugin cannot stand in for it")
    render_view.SetAttribute("class", SLIC_CLASS)
    definition = printed_xml(render_view, output + ".part")
    os.remove(output + ".part")
    with open(output + ".new", "w") as out:
        out.write("<ServerManagerConfiguration>\n  <ProxyGroup name=\"views\">\n")
        out.write(definition)
        out.write("  </ProxyGroup>\n</ServerManagerConfiguration>\n")
    os.replace(output + ".new", output)


if __name__ == "__main__":
    main()
