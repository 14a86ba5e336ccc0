# A script of the kind ParaView's Python trace writes, as a user would run it with pvbatch: nothing
# in it names SLIC. check_unchanged_scripts.py runs it with the SLIC settings' switch off and on.
#     pvbatch unchanged_trace.py ct.vti image.png state.pvsm
import sys

from paraview.simple import *  # noqa: F401,F403

data, image, state = sys.argv[1:4]
ctvti = XMLImageDataReader(registrationName="ct.vti", FileName=[data])
ctvti.PointArrayStatus = ["density"]
renderView1 = CreateView("RenderView")
renderView1.ViewSize = [320, 320]
renderView1.OrientationAxesVisibility = 0
renderView1.Background = [0.32, 0.34, 0.43]
ctvtiDisplay = Show(ctvti, renderView1)
ctvtiDisplay.Representation = "Volume"
ColorBy(ctvtiDisplay, ("POINTS", "density"))
densityLUT = GetColorTransferFunction("density")
densityLUT.RGBPoints = [-1024, 0, 0, 0, -300, 0.55, 0.25, 0.15, 100, 0.88, 0.6, 0.5, 400, 1.0, 0.95, 0.85,
                        2986, 1, 1, 1]
densityPWF = GetOpacityTransferFunction("density")
densityPWF.Points = [-1024, 0, 0.5, 0, -300, 0, 0.5, 0, 100, 0.08, 0.5, 0, 400, 0.4, 0.5, 0, 2986, 0.9, 0.5, 0]
Render(renderView1)
# An oblique camera, so that the ranks' blocks overlap on screen.
renderView1.CameraPosition = [420.0, 260.0, 260.0]
renderView1.CameraFocalPoint = [120.0, 120.0, 80.0]
renderView1.CameraViewUp = [0.0, 0.0, 1.0]
renderView1.CameraViewAngle = 30.0
renderView1.ResetCamera(False)
SaveScreenshot(image, renderView1, ImageResolution=[320, 320])
SaveState(state)
