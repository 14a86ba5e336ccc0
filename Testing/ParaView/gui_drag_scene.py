"""The script check_gui_drag.py gives the ParaView GUI (paraview --script): it runs inside the GUI.

The GUI is connected to pvserver and has the plugin on both sides (PV_PLUGIN_PATH). The script
cannot block the GUI's event loop, so it works in two steps and talks to the driver through files
in SLIC_GUI_OUT (paraview --script passes no arguments; the environment carries them):

1. At start-up: the CT as a volume in a SLIC Render View that replaces the default view, shown at
   400x300 (the layout's preview mode), with the background the driver looks for on screen. Writes
   ready.json (the camera before the drag) and arms a repeating timer on the view's Qt interactor.
2. When the driver has dragged the pointer across the view and written dragged.json, the timer's
   callback reads the GUI's own camera, saves the SLIC view's image, renders RenderView with that
   camera on the same server, saves its image, and writes done.json. It then removes the
   RenderView and its layout again.

Any exception is written into the JSON file of its step, so that the driver fails at once.
"""
import json
import os
import sys
import traceback

from paraview import simple

sys.path.insert(0, os.environ["SLIC_GUI_TESTING"])
import pv_scene  # noqa: E402

OUT = os.environ["SLIC_GUI_OUT"]
SIZE = [int(v) for v in os.environ.get("SLIC_GUI_SIZE", "400x300").split("x")]
TIMER_MS = 200
CAMERA = ("CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraViewAngle", "CameraParallelScale",
          "CameraParallelProjection")


def write(name, content):
    """Written under a temporary name and renamed, so that the driver never reads half a file."""
    path = os.path.join(OUT, name)
    with open(path + ".tmp", "w") as stream:
        json.dump(content, stream, indent=1)
    os.replace(path + ".tmp", path)


def camera(view):
    """The GUI's camera: the client's own vtkCamera, which the interactor moves, and the proxy's
    properties, which ParaView updates from it."""
    active = view.GetActiveCamera()
    return {"vtkCamera": {"position": list(active.GetPosition()), "focal_point": list(active.GetFocalPoint()),
                          "view_up": list(active.GetViewUp()), "view_angle": active.GetViewAngle()},
            "properties": {name: plain(view.GetPropertyValue(name)) for name in CAMERA}}


def plain(value):
    """A property's value as JSON writes it: a vector property's elements as a list."""
    try:
        return [element for element in value] if not isinstance(value, str) else value
    except TypeError:
        return value


def set_up():
    simple.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0  # composite on the server
    layout = simple.GetLayout()
    default = simple.GetActiveView()
    view = pv_scene.new_view("SLICRenderView")
    view.CompositingAlgorithm = "SLIC"
    view.UseColorPaletteForBackground = 0  # the test's background, which the driver finds on screen
    if default is not None:
        simple.Delete(default)
    simple.AssignViewToLayout(view=view, layout=layout, hint=0)
    layout.PreviewMode = SIZE
    simple.SetActiveView(view)
    reader = pv_scene.open_ct(os.environ["SLIC_GUI_DATA"])
    simple.SetActiveSource(reader)
    pv_scene.show_volume(view, reader)
    pv_scene.place_camera(view, reader)
    simple.Render(view)
    return view, reader


def compare_with_render_view(view, reader):
    """The SLIC view's image for the GUI's camera after the drag, and RenderView's for the same camera."""
    after = camera(view)
    slic = os.path.join(OUT, "gui-slic.png")
    simple.SaveScreenshot(slic, view, ImageResolution=SIZE)
    stats = pv_scene.statistics(view)
    layout = simple.CreateLayout("RenderView")
    other = pv_scene.new_view("RenderView")
    other.UseColorPaletteForBackground = 0
    simple.AssignViewToLayout(view=other, layout=layout, hint=0)
    pv_scene.show_volume(other, reader)
    for name in CAMERA:
        other.GetProperty(name).SetData(after["properties"][name])
    renderview = os.path.join(OUT, "gui-renderview.png")
    simple.SaveScreenshot(renderview, other, ImageResolution=SIZE)
    simple.Delete(other)
    simple.RemoveLayout(layout)
    simple.SetActiveView(view)
    simple.Render(view)
    return {"camera_after": after, "slic": slic, "renderview": renderview,
            "statistics": {name: plain(value) for name, value in stats.items()}}


def main():
    os.makedirs(OUT, exist_ok=True)
    try:
        view, reader = set_up()
        state = {"done": False}

        def on_timer(interactor, event):
            if state["done"] or not os.path.exists(os.path.join(OUT, "dragged.json")):
                return
            state["done"] = True
            interactor.DestroyTimer(state["timer"])
            try:
                write("done.json", compare_with_render_view(view, reader))
            except Exception:
                write("done.json", {"error": traceback.format_exc()})

        interactor = view.GetInteractor()  # the view widget's QVTKInteractor: its timers are QTimers
        interactor.AddObserver("TimerEvent", on_timer)
        state["timer"] = interactor.CreateRepeatingTimer(TIMER_MS)
        write("ready.json", {"camera_before": camera(view), "background": [round(255 * c) for c in view.Background],
                             "size": SIZE})
    except Exception:
        write("ready.json", {"error": traceback.format_exc()})


main()
