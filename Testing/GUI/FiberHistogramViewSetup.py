# Start-up script of the GUI test FiberHistogramView (paraview --script): a Revolution Fiber
# Test Volume shown as Fiber Surface in the render view (black background, no orientation
# axes), and a Fiber Histogram View beside it (the layout split in two). The render view and
# the volume stay active, so that the properties panel shows the display's Fiber Polygons
# panel too.
from paraview.simple import *

render = GetActiveViewOrCreate('RenderView')
render.UseColorPaletteForBackground = 0
render.Background = [0.0, 0.0, 0.0]
render.OrientationAxesVisibility = 0
volume = FiberTestVolume(Preset='Revolution')
display = Show(volume, render)
display.Representation = 'Fiber Surface'
Render(render)
layout = GetLayout(render)
layout.SplitHorizontal(0, 0.5)
histogram = CreateView('FiberHistogramView')
AssignViewToLayout(view=histogram, layout=layout, hint=2)
SetActiveView(render)
SetActiveSource(volume)
