# SPDX-License-Identifier: BSD-3-Clause
"""The 'Fiber Surface' representation under pvbatch, serial and on 2 MPI ranks.

  pvbatch TestFiberSurfaceParallel.py PLUGIN.so OUTDIR reference
      renders the scenes in one process into OUTDIR/serial-*.png
  mpirun -np 2 pvbatch TestFiberSurfaceParallel.py PLUGIN.so OUTDIR compare BASELINE.png
      renders them again with the Fiber Test Volume split across the ranks and compares each
      with the serial image (and the Revolution scene with the builtin-mode baseline).

The scenes: the Revolution vase as explicit polygons, and the default polygon (placed on the
joint histogram of the whole dataset, which needs counts and ranges from every rank). No
seams at the piece borders: the images must match within the usual tolerance."""
import os
import sys

from paraview.simple import *
from paraview import servermanager
import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import (VASE, THRESHOLD, fiber_mapper, image_error, mapper_state, place_camera, seam_pixels,
                         start_test, style_view, use_test_backend)

mode = sys.argv[3]
baseline = sys.argv[4] if len(sys.argv) > 4 else None
outdir, _, _ = start_test('TestFiberSurfaceParallel', globals())
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
# Seams are counted with fibertesting.seam_pixels (vtkImageDifference forgives one).
# Measured: 0-1 such pixels with correct gradients at piece borders, 172 with the clamped
# gradient that drew a dark line between the pieces.
SEAM_PIXELS = 20

volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
view = CreateRenderView()
style_view(view)
display = Show(volume, view)
display.Representation = 'Fiber Surface'
use_test_backend(display)
display.Ambient = 0.25
display.Diffuse = 0.75
display.Specular = 0.25
display.SpecularPower = 24.0
display.FiberSegmentSize = 0.2
display.FiberMacrocellSize = 2
Render(view)
place_camera(view)

# This rank's piece: with 2 ranks, rank 0 must hold only part of the volume.
local_points = fiber_mapper(view).GetDataSetInput().GetNumberOfPoints()
backend = mapper_state(fiber_mapper(view), 'LastBackend')
print('TestFiberSurfaceParallel: %d rank(s), rank 0 holds %s of %d points, drawn by the %s backend'
      % (ranks, local_points, 48 ** 3, backend))
requested = use_test_backend(display)
assert requested is None or backend == requested, (backend, requested)

failures = []
for name, polygons in (('vase', VASE), ('default', [])):
    display.FiberPolygons = polygons
    display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
    path = os.path.join(outdir, '%s-%s.png' % ('serial' if mode == 'reference' else 'ranks%d' % ranks, name))
    SaveScreenshot(path, view, ImageResolution=[300, 300])
    if mode == 'compare':
        serial = os.path.join(outdir, 'serial-%s.png' % name)
        error = image_error(path, serial)
        seams = seam_pixels(path, serial)
        print('TestFiberSurfaceParallel: %s on %d ranks vs serial: error %g, %d pixels off by more '
              'than 8 away from edges' % (name, ranks, error, seams))
        if error > THRESHOLD or seams > SEAM_PIXELS:
            failures.append(name)
        if name == 'vase' and baseline:
            error = image_error(path, baseline)
            print('TestFiberSurfaceParallel: vase on %d ranks vs builtin baseline: error %g' % (ranks, error))
            if error > THRESHOLD:
                failures.append('vase vs baseline')

if mode == 'compare':
    if ranks < 2 or not local_points or local_points >= 48 ** 3:
        failures.append('the volume was not split across ranks')
    # The joint histogram over the ranks counts every point once (pieces share border planes),
    # and save_histogram draws the builtin session's chart.
    import fibersurfaces
    from vtkmodules.util import numpy_support
    display.FiberPolygons = VASE
    total = numpy_support.vtk_to_numpy(
        fibersurfaces.joint_histogram(display, 64).GetPointData().GetArray('Count')).sum()
    print('TestFiberSurfaceParallel: joint histogram over %d ranks counts %d of %d points'
          % (ranks, total, 48 ** 3))
    if total != 48 ** 3:
        failures.append('histogram count')
    # Color By over the drawn surfaces gathers every rank's part (issue 23): f2 is z, and the
    # surfaces of the box 0.3 <= f1 <= 0.6, |f2| <= 0.5 span f2 = -0.5 to 0.5 over the whole
    # volume, more than rank 0's piece holds.
    display.FiberPolygons = [0, 0.3, -0.5, 0, 0.6, -0.5, 0, 0.6, 0.5, 0, 0.3, 0.5]
    Render(view)
    ColorBy(display, ('POINTS', 'f2'))
    span = fibersurfaces.rescale_color_to_surfaces(display)
    piece = fiber_mapper(view).GetDataSetInput().GetBounds()
    print('TestFiberSurfaceParallel: surface colour range over %d ranks %s; rank 0 holds '
          'z from %g to %g' % (ranks, span, piece[4], piece[5]))
    if span is None or abs(span[0] + 0.5) > 1e-4 or abs(span[1] - 0.5) > 1e-4:
        failures.append('surface colour range')
    ColorBy(display, None)
    display.FiberPolygons = VASE
    if baseline:
        chart = fibersurfaces.save_histogram(display, os.path.join(outdir, 'ranks-histogram.png'))
        error = image_error(chart, os.path.join(os.path.dirname(baseline), 'FiberSaveHistogram.png'))
        print('TestFiberSurfaceParallel: save_histogram vs the builtin baseline: error %g' % error)
        if error > THRESHOLD:
            failures.append('save_histogram')
for v in GetViews():
    Delete(v)
# Never sys.exit() under pvbatch on one rank only: report and let the script end.
print('TestFiberSurfaceParallel: %s' % ('ok' if not failures else 'FAILED ' + ', '.join(failures)))
