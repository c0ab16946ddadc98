# SPDX-License-Identifier: BSD-3-Clause
"""The fibersurfaces pvpython helpers that make polygons from the joint histogram and save it:
box_around, polygon_from_histogram_region, joint_histogram and save_histogram (the editor's
own chart, against an inspected baseline; a moved vertex fails it; the default polygon is the
one drawn). Builtin session; Python.<backend>.FiberSurfaceClientServer runs save_histogram
against a pvserver too.
Run as: pvpython TestFiberSurfaceHelpers.py PLUGIN.so BASELINE.png OUTPUT_DIR [--write-baseline]"""
import os
import sys

from paraview.simple import *
from vtkmodules.util import numpy_support

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import VASE, THRESHOLD, image_error, pixels, start_test

baseline = sys.argv[2]
outdir, messages, check = start_test('TestFiberSurfaceHelpers', globals(), outdir_arg=3)
import fibersurfaces


def raises(call, fragment):
    try:
        call()
    except ValueError as error:
        return fragment in str(error)
    return False


volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
view = CreateRenderView()
view.ViewSize = [200, 200]
display = Show(volume, view)
display.Representation = 'Fiber Surface'
Render(view)
(lo1, hi1), (lo2, hi2) = fibersurfaces.get_ranges(display)

# box_around: explicit half widths, or 10 % of the ranges.
box = fibersurfaces.box_around(display, (0.5, 0.1), (0.2, 0.3))
check(box == [(0.3, -0.2), (0.7, -0.2), (0.7, 0.4), (0.3, 0.4)] or
      max(abs(a - b) for p, q in zip(box, [(0.3, -0.2), (0.7, -0.2), (0.7, 0.4), (0.3, 0.4)])
          for a, b in zip(p, q)) < 1e-12, 'box_around with half widths: %s' % box)
box = fibersurfaces.box_around(display, (0.5, 0.1))
check(abs((box[1][0] - box[0][0]) - 0.2 * (hi1 - lo1)) < 1e-12 and
      abs((box[2][1] - box[1][1]) - 0.2 * (hi2 - lo2)) < 1e-12, 'box_around without: 10 % of the ranges')
check(raises(lambda: fibersurfaces.box_around(display, (0.5, 0.1), (0.0, 0.1)), 'positive'),
      'box_around refuses a zero width')

# joint_histogram: every point counted once, over the display's ranges.
histogram = fibersurfaces.joint_histogram(display, 64)
counts = numpy_support.vtk_to_numpy(histogram.GetPointData().GetArray('Count'))
check(counts.sum() == 48 ** 3 and histogram.GetDimensions()[:2] == (64, 64),
      'joint_histogram counts all %d points in 64 x 64 bins' % counts.sum())
r1 = histogram.GetFieldData().GetArray('FiberRange1')
check(abs(r1.GetValue(0) - lo1) < 1e-9 and abs(r1.GetValue(1) - hi1) < 1e-9,
      'over the display\'s ranges')

# polygon_from_histogram_region: a convex polygon inside the region holding every occupied bin.
region = ((0.2, 0.6), (-0.5, 0.5))
polygon = fibersurfaces.polygon_from_histogram_region(display, *region, bins=64)
nx = 64
origin, spacing = histogram.GetOrigin(), histogram.GetSpacing()


def inside(p, polygon):
    """In or on a counter-clockwise convex polygon."""
    n = len(polygon)
    return all((polygon[(k + 1) % n][0] - polygon[k][0]) * (p[1] - polygon[k][1]) -
               (polygon[(k + 1) % n][1] - polygon[k][1]) * (p[0] - polygon[k][0]) >= -1e-12
               for k in range(n))


occupied = [(origin[0] + i * spacing[0], origin[1] + j * spacing[1])
            for j in range(nx) for i in range(nx) if counts[i + nx * j] > 0]
in_region = [p for p in occupied if region[0][0] <= p[0] <= region[0][1] and
             region[1][0] <= p[1] <= region[1][1]]
check(len(polygon) >= 3 and all(region[0][0] <= a <= region[0][1] and region[1][0] <= b <= region[1][1]
                                for a, b in polygon), 'the region\'s polygon lies in the region: %s' % polygon)
check(in_region and all(inside(p, polygon) for p in in_region),
      'and holds all %d occupied bins of the region' % len(in_region))
check(raises(lambda: fibersurfaces.polygon_from_histogram_region(display, (-1.0, 0.0), (-0.5, 0.5)),
             'holds 1 samples'), 'a region without data is refused')

# save_histogram: the editor's chart with the display's polygons, as the panel draws it.
fibersurfaces.set_polygons(display, [[(VASE[i + 1], VASE[i + 2]) for i in range(0, len(VASE), 3)]])
saved = fibersurfaces.save_histogram(display, os.path.join(outdir, 'histogram.png'), size=(400, 400))
if '--write-baseline' in sys.argv:
    import shutil
    shutil.copyfile(saved, baseline)
check(pixels(saved).shape[:2] == (400, 400), 'save_histogram writes a 400 x 400 PNG')
error = image_error(saved, baseline)
check(error <= THRESHOLD, 'the chart matches its baseline (error %g)' % error)
moved = list(VASE)
moved[10] += 0.1
display.FiberPolygons = moved
error = image_error(fibersurfaces.save_histogram(display, os.path.join(outdir, 'moved.png')), baseline)
check(error > THRESHOLD, 'a vertex moved by 0.1 fails the baseline (error %g)' % error)
display.FiberPolygons = []
Render(view)
default_png = fibersurfaces.save_histogram(display, os.path.join(outdir, 'default.png'))
fibersurfaces.set_polygons(display, [fibersurfaces.get_default_polygon(display)])
explicit_png = fibersurfaces.save_histogram(display, os.path.join(outdir, 'explicit.png'))
error = image_error(default_png, explicit_png)
differing = int((abs(pixels(default_png) - pixels(explicit_png)).max(axis=2) > 2).sum())
check(differing == 0, 'with no polygon it draws the default polygon (%d pixels differ from the '
      'published box given explicitly)' % differing)

# More polygons than a display draws: set_polygons refuses them with the reason (it used to
# leave only a VTK warning), and polygon_problems names them.
rings = [[(0.1 + 0.12 * p, -0.8), (0.16 + 0.12 * p, -0.8), (0.16 + 0.12 * p, 0.8), (0.1 + 0.12 * p, 0.8)]
         for p in range(5)]
check(raises(lambda: fibersurfaces.set_polygons(display, rings), 'draws at most 4: polygon 4 is not drawn'),
      'five polygons are refused by set_polygons')
display.FiberPolygons = [c for p, ring in enumerate(rings) for v in ring for c in (p, v[0], v[1])]
check(any('FiberPolygons holds 5 polygons' in line for line in fibersurfaces.polygon_problems(display)),
      'polygon_problems names the polygon left out: %s' % fibersurfaces.polygon_problems(display))

# Clearing FiberPolygons draws the default polygon: the colours left from two polygons are no
# reason for a warning (there used to be one: '2 colours for 1 polygon').
fibersurfaces.set_polygons(display, rings[:2], colors=[(1, 0, 0), (0, 0, 1)])
Render(view)
messages.clear()
display.FiberPolygons = []
Render(view)
check(not any('FiberPolygonColors holds' in m for m in messages),
      'clearing FiberPolygons gives no colour warning: %s' % messages)
check(fibersurfaces.polygon_problems(display) == [], 'nor a polygon problem')

# Pairing two files: the same volume saved twice, f1 of the first file against f1 of the
# second (Append Attributes renames the second to 'f1_input_1'), drawn as a Fiber Surface.
paths = [os.path.join(outdir, 'pair-%d.vti' % i) for i in (1, 2)]
for path in paths:
    SaveData(path, proxy=volume, PointDataArrays=['f1', 'f2'])
paired, names = fibersurfaces.pair_files(paths[0], paths[1], 'f1', 'f1')
check(names == ('f1', 'f1_input_1'), 'pair_files names the paired arrays: %s' % (names,))
shown = Show(paired, view)
shown.Representation = 'Fiber Surface'
shown.FiberArray1 = ['POINTS', names[0]]
shown.FiberArray2 = ['POINTS', names[1]]
Render(view)
check(fibersurfaces.get_arrays(shown) == names, 'the paired arrays are drawn: %s'
      % (fibersurfaces.get_arrays(shown),))
check(raises(lambda: fibersurfaces.pair_files(paths[0], paths[1], 'f1', 'nope'), "no point array 'nope'"),
      'a missing array is refused with the arrays there are')
small = FiberTestVolume(Preset='Revolution', Dimensions=[8, 8, 8])
check(raises(lambda: fibersurfaces.pair_sources(volume, small), 'a pair needs the same grid'),
      'grids of different sizes are refused')
Hide(paired, view)

# Color By over the drawn surfaces (issue 23): the Revolution's f1 is the distance from the
# axis, so on the fiber surfaces of a box with 0.3 <= f1 <= 0.6 (and |f2| <= 0.5) f1 spans
# exactly 0.3 to 0.6, where ParaView's ColorBy takes the whole volume's range.
display.FiberPolygons = [0, 0.3, -0.5, 0, 0.6, -0.5, 0, 0.6, 0.5, 0, 0.3, 0.5]
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
display.FiberPolygonClosed = [1]
Render(view)
check(fibersurfaces.surface_color_range(display) is None, 'no Color By: no surface colour range')
ColorBy(display, ('POINTS', 'f1'))
lut = GetColorTransferFunction('f1')
whole = (lut.RGBPoints[0], lut.RGBPoints[-4])
check(abs(whole[0] - lo1) < 1e-6 and abs(whole[1] - hi1) < 1e-6,
      "ParaView's ColorBy takes the whole volume's range: %s" % (whole,))
span = fibersurfaces.color_by(display, 'f1')
check(span is not None and abs(span[0] - 0.3) < 1e-4 and abs(span[1] - 0.6) < 1e-4 and
      abs(lut.RGBPoints[0] - span[0]) < 1e-9 and abs(lut.RGBPoints[-4] - span[1]) < 1e-9,
      'color_by sets the map to the range over the surfaces, 0.3 to 0.6: %s' % (span,))
# The surfaces' vertices are kept while only colours or the Opacity change (an Opacity slider
# sends many changes; an extraction of a large volume takes seconds), and made again for a new
# shape.
representation = display.GetClientSideObject().GetActiveRepresentation()
made = representation.GetRenderedDataObject(0).GetAddressAsString('vtkObject')
display.Opacity = 0.5
display.FiberPolygonColors = [0.9, 0.4, 0.2, 0.8]
kept = fibersurfaces.surface_color_range(display)
same = representation.GetRenderedDataObject(0).GetAddressAsString('vtkObject') == made
display.Opacity = 1.0
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
check(same and kept == span, 'a colour or Opacity change keeps the surfaces (no new extraction)')
# It follows a polygon edit (no data update in between), and a hidden polygon draws nothing.
display.FiberPolygons = [0, 0.2, -0.5, 0, 0.4, -0.5, 0, 0.4, 0.5, 0, 0.2, 0.5,
                         1, 0.9, -0.5, 1, 1.1, -0.5, 1, 1.1, 0.5, 1, 0.9, 0.5]
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0, 0.9, 0.4, 0.2, 0.0]
display.FiberPolygonClosed = [1, 1]
span = fibersurfaces.rescale_color_to_surfaces(display)
check(span is not None and abs(span[0] - 0.2) < 1e-4 and abs(span[1] - 0.4) < 1e-4,
      'the range follows an edit and leaves out a polygon of alpha 0: %s' % (span,))
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0, 0.9, 0.4, 0.2, 1.0]
span = fibersurfaces.surface_color_range(display)
check(span is not None and abs(span[0] - 0.2) < 1e-4 and abs(span[1] - 1.1) < 1e-4,
      'both polygons once both are shown: %s' % (span,))
# An open polyline at f1 = 0.8 (from f2 = -0.9 to 0.9): its fiber's f1 is 0.8 throughout, but
# for the mesh's last triangles beyond the end fibers (0.8012 measured; f1 changes by about
# 0.06 per voxel here, so 0.005 is a twelfth of a voxel).
display.FiberPolygons = [0, 0.8, -0.9, 0, 0.8, 0.9]
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
display.FiberPolygonClosed = [0]
span = fibersurfaces.surface_color_range(display)
check(span is not None and abs(span[0] - 0.8) < 5e-3 and abs(span[1] - 0.8) < 5e-3,
      'an open polyline: the values on its fiber alone: %s' % (span,))
ColorBy(display, None)
check(fibersurfaces.surface_color_range(display) is None, 'Solid Color: none again')
display.FiberPolygons = []
Render(view)

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceHelpers: ok')
