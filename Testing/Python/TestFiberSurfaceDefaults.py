# SPDX-License-Identifier: BSD-3-Clause
"""Properties hold what is drawn (pvpython, builtin session):
- with nothing chosen, the representation and the Fiber Joint Histogram choose the same two
  different arrays (data without f1/f2: two Wavelets paired with Append Attributes, like two
  time steps of one field), and the representation writes them into FiberArray1/FiberArray2;
- a histogram or macrocell filter made before its input ever updated does not fail on
  placeholder names; the macrocell filter's default size is the representation's;
- the same array chosen twice is drawn as chosen, with one warning;
- one default polygon: FiberDefaultPolygon is the polygon drawn (the image of the published
  box given explicitly is the image of the default), fibersurfaces.get_polygons returns it,
  and it follows the data.
Run as: pvpython TestFiberSurfaceDefaults.py PLUGIN.so OUTPUT_DIR"""
import os
import sys

from paraview.simple import *
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import THRESHOLD, image_error, start_test, surface_pixels, style_view

# check prints each line up to its ':' (the values follow only in a failed assertion).
outdir, messages, check = start_test('TestFiberSurfaceDefaults', globals(), brief=True)
import fibersurfaces

extent = [-12, 12, -12, 12, -12, 12]
first = Wavelet(WholeExtent=extent)
second = Wavelet(WholeExtent=extent, Maximum=300, XFreq=40)
both = AppendAttributes(Input=[first, second])  # RTData, RTData_input_1 (not updated yet)

# Filters made before any update: no placeholder names, no failure.
histogram = FiberJointHistogram(Input=both, NumberOfBins=[32, 32])
grid = FiberMacrocellGrid(Input=both)
check(histogram.Array1[1] in ('', 'RTData') and histogram.Array2[1] in ('', 'RTData_input_1'),
      'no placeholder array names before the first update: %s %s' % (histogram.Array1, histogram.Array2))
histogram.UpdatePipeline()
grid.UpdatePipeline()
check(not any('rror' in m for m in messages), 'the filters run without an error: %s' % messages)
histogram.UpdatePropertyInformation()
used = (histogram.GetProperty('Array1Used').GetData(), histogram.GetProperty('Array2Used').GetData())
check(used == ('RTData', 'RTData_input_1'), 'the histogram bins two different arrays: %s' % (used,))
check(grid.MacrocellSize == 8, 'Fiber Macrocell Grid defaults to the representation\'s size: %s' % grid.MacrocellSize)

# A filter made now, with data information, shows the chosen arrays in its properties.
later = FiberJointHistogram(Input=both, NumberOfBins=[32, 32])
check((later.Array1[1], later.Array2[1]) == used, 'a later histogram\'s properties name them: %s %s'
      % (later.Array1, later.Array2))

view = CreateRenderView()
style_view(view, 200)
display = Show(both, view)
display.Representation = 'Fiber Surface'
display.FiberSegmentSize = 0.5
check(display.FiberArray1 == ['POINTS', 'RTData'] and display.FiberArray2 == ['POINTS', 'RTData_input_1'],
      'the display\'s properties name the two arrays: %s %s' % (display.FiberArray1, display.FiberArray2))
check(display.FiberMacrocellSize == grid.MacrocellSize, 'the same macrocell size')
Render(view)
check(fibersurfaces.get_arrays(display) == used, 'the representation draws them: %s'
      % (fibersurfaces.get_arrays(display),))

# The histogram filter and the representation bin over the same ranges.
image = servermanager.Fetch(histogram)
binned = [(image.GetFieldData().GetArray(n).GetValue(0), image.GetFieldData().GetArray(n).GetValue(1))
          for n in ('FiberRange1', 'FiberRange2')]
ranges = fibersurfaces.get_ranges(display)
check(all(abs(a - b) < 1e-9 * max(1.0, abs(b)) for r, s in zip(binned, ranges) for a, b in zip(r, s)),
      'the histogram\'s ranges are the display\'s: %s %s' % (binned, ranges))

# One default polygon: published, returned by the helper, and the very polygon drawn.
default = fibersurfaces.get_default_polygon(display)
check(len(default) == 4, 'a default box is published: %s' % default)
check(fibersurfaces.get_polygons(display) == [default], 'get_polygons returns the drawn default')
check(len(display.FiberPolygons) == 0, 'FiberPolygons stays empty (nothing was chosen)')
(lo1, hi1), (lo2, hi2) = ranges
check(all(lo1 <= a <= hi1 and lo2 <= b <= hi2 for a, b in default), 'the box lies inside the ranges')
default_png = os.path.join(outdir, 'default.png')
SaveScreenshot(default_png, view, ImageResolution=[200, 200])
check(surface_pixels(default_png) > 500, 'the default box draws a surface: %d' % surface_pixels(default_png))
fibersurfaces.set_polygons(display, [default])
explicit_png = os.path.join(outdir, 'explicit.png')
SaveScreenshot(explicit_png, view, ImageResolution=[200, 200])
error = image_error(explicit_png, default_png)
check(error <= THRESHOLD, 'the published box given explicitly draws the same image: error %g' % error)
display.FiberPolygons = []

# The default follows the data: another second field moves it.
second.Maximum = 600
Render(view)
moved = fibersurfaces.get_default_polygon(display)
check(moved != default and len(moved) == 4, 'the default box follows the data: %s' % moved)

# The same array twice, on purpose: drawn as chosen, one warning for the change.
messages.clear()
display.FiberArray2 = ['POINTS', 'RTData']
Render(view)
Render(view)
same = [m for m in messages if "both use 'RTData'" in m]
check(len(same) == 1, 'one warning for the same array twice: %s' % messages)
check(fibersurfaces.get_arrays(display) == ('RTData', 'RTData'), 'drawn as chosen')
same_png = os.path.join(outdir, 'same.png')
SaveScreenshot(same_png, view, ImageResolution=[200, 200])
check(surface_pixels(same_png) > 100, 'the isosurfaces of (f, f) show: %d' % surface_pixels(same_png))

# Real data with masks and empty regions (../shared/data, when present): the default box
# keeps off the degenerate (0, 0) corner, where Isabel's land (1.1 % of the points) and the
# viscous fingers' empty fluid (1.9 %) lie, and it is the main program's box
# (Main.IsabelDefaultPolygon).
shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'data')
if os.path.exists(os.path.join(shared, 'isabel_30.vti')):
    for first, second_file, expected in (
            ('isabel_30.vti', 'isabel_31.vti', (2.458106539427841, 2.3926666899517017)),
            ('viscous_fingers_t40.vti', 'viscous_fingers_t60.vti', (3.5496928691864014, 3.467424154281616))):
        paired, names = fibersurfaces.pair_files(os.path.join(shared, first), os.path.join(shared, second_file))
        real = Show(paired, view)
        real.Representation = 'Fiber Surface'
        real.FiberArray1 = ['POINTS', names[0]]
        real.FiberArray2 = ['POINTS', names[1]]
        Render(view)
        box = fibersurfaces.get_polygons(real)[0]
        low = (min(v[0] for v in box), min(v[1] for v in box))
        check(all(abs(low[c] - expected[c]) < 1e-9 * (1 + expected[c]) for c in range(2)),
              '%s + %s: the default box starts at %s, a bin off the masked (0, 0): %s'
              % (first, second_file, low, box))
        Hide(paired, view)
else:
    print('TestFiberSurfaceDefaults: ../shared/data is absent: the real-data default boxes are not checked')

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceDefaults: ok')
