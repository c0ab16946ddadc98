# SPDX-License-Identifier: BSD-3-Clause
"""The 'Fiber Range Distance' filter in pvpython (builtin): one signed distance array per
polygon; ParaView's own Contour at 0 extracts the fiber surface (the Revolution vase: every
mesh vertex's (r, z) lies on the vase's boundary to interpolation accuracy), and Threshold at or
below 0 keeps the region inside; the array names follow the representation's properties.
Extract Fiber Surface gives the same vase as one mesh with PolygonId and its area and enclosed
volume within 3 % and 1 % of Pappus' closed forms.
Run as: pvpython TestFiberRangeDistance.py PLUGIN.so OUTPUT_DIR"""
import math
import os
import sys

from paraview.simple import *
from paraview import servermanager
import numpy
from vtkmodules.util import numpy_support

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import VASE, start_test

outdir, messages, check = start_test('TestFiberRangeDistance', globals())



volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
distance = FiberRangeDistance(Input=volume, FiberArray1=['POINTS', 'f1'], FiberArray2=['POINTS', 'f2'],
                              FiberPolygons=VASE)
data = servermanager.Fetch(distance)
names = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
check('FiberDistance0' in names and 'f1' in names, 'one distance array beside the input arrays: %s' % names)

# Contour at 0: the vase. Its (r, z) in normalised range space against the polygon's boundary.
contour = Contour(Input=distance, ContourBy=['POINTS', 'FiberDistance0'], Isosurfaces=[0.0])
mesh = servermanager.Fetch(contour)
points = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData())
r = numpy.hypot(points[:, 0], points[:, 1])
z = points[:, 2]
ranges = [(0.0, math.sqrt(2.0)), (-1.0, 1.0)]  # Revolution: r over [-1, 1]^2, z
vase = [(VASE[i + 1], VASE[i + 2]) for i in range(0, len(VASE), 3)]


def normalised(a, b):
    return ((a - ranges[0][0]) / (ranges[0][1] - ranges[0][0]), (b - ranges[1][0]) / (ranges[1][1] - ranges[1][0]))


u = numpy.stack(normalised(r, z), axis=1)
best = numpy.full(len(u), numpy.inf)
for k in range(len(vase)):
    a = numpy.array(normalised(*vase[k]))
    b = numpy.array(normalised(*vase[(k + 1) % len(vase)]))
    e = b - a
    t = numpy.clip(((u - a) @ e) / (e @ e), 0.0, 1.0)
    best = numpy.minimum(best, numpy.linalg.norm(u - (a + t[:, None] * e), axis=1))
voxel = 2.0 / 47 / (ranges[0][1] - ranges[0][0])  # a voxel in normalised r units
check(len(points) > 5000, 'Contour at 0 gives the vase: %d vertices' % len(points))
# Measured: worst 0.30 voxel (at the vase's corners, where the linear interpolation of a
# distance with a kink cuts the corner), rms 0.016 voxel.
rms = math.sqrt((best ** 2).mean())
check(best.max() < 0.5 * voxel and rms < 0.05 * voxel, 'every vertex lies on the vase boundary: '
      'worst %.2f voxel, rms %.3f voxel' % (best.max() / voxel, rms / voxel))

# Threshold at or below 0: the inside of the vase (cells whose points are all inside).
inside = Threshold(Input=distance)
inside.Scalars = ['POINTS', 'FiberDistance0']  # (as keywords, the range domain resets the limits)
inside.LowerThreshold = -10.0
inside.UpperThreshold = 0.0
inside.AllScalars = 1
region = servermanager.Fetch(inside)
check(region.GetNumberOfCells() > 1000, 'Threshold <= 0 keeps the inside: %d cells' % region.GetNumberOfCells())
centres = numpy_support.vtk_to_numpy(region.GetPoints().GetData())
rr = numpy.hypot(centres[:, 0], centres[:, 1])
check(rr.min() >= 0.24 and rr.max() <= 0.81, 'its points lie within the vase: r in [%.2f, %.2f]'
      % (rr.min(), rr.max()))

# Extract Fiber Surface: the same vase as a mesh with its measures (Pappus: the area of the
# boundary revolved, the volume of the inside revolved).
extract = ExtractFiberSurface(Input=volume, FiberArray1=['POINTS', 'f1'], FiberArray2=['POINTS', 'f2'],
                              FiberPolygons=VASE)
surface = servermanager.Fetch(extract)
area = surface.GetFieldData().GetArray('SurfaceArea').GetValue(0)
enclosed = surface.GetFieldData().GetArray('EnclosedVolume').GetValue(0)
true_area = sum(math.pi * (vase[k][0] + vase[(k + 1) % 4][0]) *
                math.hypot(vase[(k + 1) % 4][0] - vase[k][0], vase[(k + 1) % 4][1] - vase[k][1])
                for k in range(4))
true_volume = 2 * math.pi * abs(sum((vase[k][0] * vase[(k + 1) % 4][1] - vase[(k + 1) % 4][0] * vase[k][1]) *
                                    (vase[k][0] + vase[(k + 1) % 4][0]) / 6.0 for k in range(4)))
check(surface.GetCellData().GetArray('PolygonId') is not None and surface.GetNumberOfCells() > 5000,
      'Extract Fiber Surface: %d triangles with PolygonId' % surface.GetNumberOfCells())
check(abs(area / true_area - 1) < 0.03 and abs(enclosed / true_volume - 1) < 0.01,
      'its SurfaceArea %.4f (closed form %.4f) and EnclosedVolume %.4f (%.4f)'
      % (area, true_area, enclosed, true_volume))

# One call from a display to its meshes: fibersurfaces.extract takes the display's input,
# arrays and polygons (here the default polygon, as nothing is set).
import fibersurfaces
view = CreateRenderView()
display = Show(volume, view)
display.Representation = 'Fiber Surface'
Render(view)
from_display = servermanager.Fetch(fibersurfaces.extract(display))
check(from_display.GetNumberOfCells() > 1000 and
      from_display.GetFieldData().GetArray('SurfaceArea').GetNumberOfTuples() == 1,
      'fibersurfaces.extract(display) meshes the default polygon: %d triangles'
      % from_display.GetNumberOfCells())
Delete(view)

# The regions inside closed polygons on the second port, on request.
extract.ExtractRegions = 1
regions = servermanager.Fetch(extract, idx=1)
region_volume = sum(regions.GetCellData().GetArray('Volume').GetValue(c) for c in range(regions.GetNumberOfCells()))
check(regions.GetNumberOfCells() > 1000 and abs(region_volume / enclosed - 1) < 1e-9,
      'ExtractRegions: %d cells on port 1 whose volumes add up to EnclosedVolume (%.6f, %.6f)'
      % (regions.GetNumberOfCells(), region_volume, enclosed))

# State files keep both filters, their polygons and their outputs.
state = os.path.join(outdir, 'FiberFilters.pvsm')
RenameSource('VaseDistance', distance)
RenameSource('VaseMesh', extract)
SaveState(state)
ResetSession()
LoadState(state)
distance, extract = FindSource('VaseDistance'), FindSource('VaseMesh')
check(distance is not None and extract is not None, 'LoadState restores both filters: %s' % GetSources())
check(list(extract.FiberPolygons) == VASE and list(distance.FiberPolygons) == VASE and
      extract.ExtractRegions == 1 and list(extract.FiberArray2) == ['POINTS', 'f2'],
      'with their properties: %s, %s' % (list(extract.FiberPolygons), list(extract.FiberArray2)))
reloaded = servermanager.Fetch(extract)
check(reloaded.GetNumberOfCells() == surface.GetNumberOfCells() and
      reloaded.GetFieldData().GetArray('SurfaceArea').GetValue(0) == area,
      'and the same mesh: %d triangles, area %.6f' % (reloaded.GetNumberOfCells(),
                                                        reloaded.GetFieldData().GetArray('SurfaceArea').GetValue(0)))
check(servermanager.Fetch(distance).GetPointData().GetArray('FiberDistance0') is not None,
      'the reloaded Fiber Range Distance adds its array')

check(not any('rror' in m for m in messages), 'no error: %s' % messages)
print('TestFiberRangeDistance: ok')
