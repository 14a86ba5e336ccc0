# Loads a state file and saves its render view's image, as a user would with pvbatch: nothing in
# it names SLIC. check_unchanged_scripts.py runs it with the SLIC settings' switch on.
#     pvbatch unchanged_state.py state.pvsm image.png
import sys

from paraview.simple import *  # noqa: F401,F403

state, image = sys.argv[1:3]
LoadState(state)
view = GetActiveViewOrCreate("RenderView")
SaveScreenshot(image, view, ImageResolution=[320, 320])
