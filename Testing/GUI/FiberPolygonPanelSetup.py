# Start-up script of the GUI test FiberPolygonPanel (paraview --script): a black background
# without orientation axes. The default background is too close to the fiber surface's blue
# for the image comparison's per-pixel threshold (a ring that turned into a square scored an
# error of 0 against the ring).
from paraview.simple import *

view = GetActiveViewOrCreate('RenderView')
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.OrientationAxesVisibility = 0
