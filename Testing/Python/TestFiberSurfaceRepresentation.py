# SPDX-License-Identifier: BSD-3-Clause
"""The 'Fiber Surface' representation in pvpython (builtin session): the Revolution vase
against a baseline image, defaults, bad input, no shader-relevant mapper change on polygon
edits, only image data offers it, and a state-file round trip.
Run as: pvpython TestFiberSurfaceRepresentation.py PLUGIN.so BASELINE.png OUTPUT_DIR
(add --write-baseline to replace the baseline with this run's image)."""
import os
import sys

from paraview.simple import *
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import (VASE, THRESHOLD, fiber_mapper, image_error, place_camera, start_test, style_view,
                         surface_pixels as non_background_pixels, use_test_material)

baseline = sys.argv[2]
write_baseline = '--write-baseline' in sys.argv
outdir, _, _ = start_test('TestFiberSurfaceRepresentation', globals(), outdir_arg=3)

BLUE = [0.25, 0.55, 0.90, 1.0]


def shoot(view, name):
    path = os.path.join(outdir, name)
    SaveScreenshot(path, view, ImageResolution=[300, 300])
    return path


volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
view = CreateRenderView()
style_view(view, 300)

display = Show(volume, view)
assert 'Fiber Surface' in display.Representation.Available, display.Representation.Available
display.Representation = 'Fiber Surface'
Render(view)  # paraview.simple resets the camera at a view's first Render: set it afterwards
place_camera(view)
view.CameraParallelProjection = 0

# Defaults: f1/f2 and, with no polygon, a box over the middle of both ranges, so something shows.
assert display.FiberArray1 == ['POINTS', 'f1'], display.FiberArray1
assert display.FiberArray2 == ['POINTS', 'f2'], display.FiberArray2
assert len(display.FiberPolygons) == 0
assert display.FiberInterpolation == 'Linear'
default_pixels = non_background_pixels(shoot(view, 'FiberRepresentationDefault.png'))
assert default_pixels > 1000, default_pixels

use_test_material(display)
display.FiberArray1 = ['POINTS', 'f1']
display.FiberArray2 = ['POINTS', 'f2']
# The shipped helper module writes the same three properties from nested lists.
import fibersurfaces
fibersurfaces.set_polygons(display, [[(VASE[i + 1], VASE[i + 2]) for i in range(0, len(VASE), 3)]],
                           colors=[BLUE[:3]], closed=[True])
assert list(display.FiberPolygons) == VASE, list(display.FiberPolygons)
assert list(display.FiberPolygonColors) == BLUE, list(display.FiberPolygonColors)
assert list(display.FiberPolygonClosed) == [1], list(display.FiberPolygonClosed)
assert fibersurfaces.get_polygons(display) == [[(VASE[i + 1], VASE[i + 2]) for i in range(0, 12, 3)]]
for bad in ([[(0.1, 0.2)]], [[(0.1, 0.2, 0.3), (0.2, 0.3)]]):
    try:
        fibersurfaces.set_polygons(display, bad)
        raise AssertionError('accepted %r' % (bad,))
    except ValueError as error:
        print('TestFiberSurfaceRepresentation: refused as expected: %s' % error)
# The helper raises what the representation's polygon codec reports (the panel's codec too).
try:
    fibersurfaces.set_polygons(display, [[(VASE[i + 1], VASE[i + 2]) for i in range(0, len(VASE), 3)]],
                               colors=[BLUE, BLUE])
    raise AssertionError('two colours for one polygon accepted')
except ValueError as error:
    assert 'FiberPolygonColors holds 2 colours for 1 polygon' in str(error), error
assert fibersurfaces.polygon_problems(display) == [], fibersurfaces.polygon_problems(display)
assert list(display.FiberPolygons) == VASE  # a refused call changes nothing
assert list(display.FiberPolygonColors) == BLUE, list(display.FiberPolygonColors)
display.FiberSegmentSize = 0.2
display.FiberMacrocellSize = 2
image = shoot(view, 'FiberRepresentationRevolution.png')
if write_baseline:
    import shutil
    shutil.copyfile(image, baseline)
error = image_error(image, baseline)
print('TestFiberSurfaceRepresentation: baseline error %g (threshold %g)' % (error, THRESHOLD))
assert error <= THRESHOLD, error

# Rendering again, and editing polygons, colours and uniforms, never modifies the mapper (a
# modified mapper rebuilds its shader).
mapper = fiber_mapper(view)
Render(view)
mtime = mapper.GetMTime()
Render(view)
assert mapper.GetMTime() == mtime, (mapper.GetMTime(), mtime)
moved = list(VASE)
moved[10] += 0.1  # the last vertex's value1: 0.35 -> 0.45
display.FiberPolygons = moved
display.FiberPolygonColors = [0.9, 0.45, 0.2, 1.0]
display.FiberSegmentSize = 0.3
Render(view)
assert mapper.GetMTime() == mtime, (mapper.GetMTime(), mtime)
display.FiberPolygonColors = BLUE
display.FiberSegmentSize = 0.2
moved_image = shoot(view, 'FiberRepresentationMoved.png')
moved_error = image_error(moved_image, baseline)
print('TestFiberSurfaceRepresentation: vertex moved by 0.1: error %g' % moved_error)
assert moved_error > THRESHOLD, moved_error
display.FiberPolygons = VASE

# Bad input: a clear error, nothing drawn, no crash; fixing it brings the surface back.
messages = []


@calldata_type(VTK_STRING)
def on_error(caller, event, text):
    messages.append(text)


representation = display.GetClientSideObject().GetActiveRepresentation()
assert representation.GetClassName() == 'vtkFiberSurfaceRepresentation'
observer = representation.AddObserver('ErrorEvent', on_error)
for bad, expected in ((['POINTS', 'no_such_array'], "no point array named 'no_such_array'"),
                      (['CELLS', 'f1'], "'f1' is a cell array, not a point array")):
    display.FiberArray1 = bad
    pixels = non_background_pixels(shoot(view, 'FiberRepresentationBad.png'))
    assert pixels == 0, (bad, pixels)
    assert any(expected in m for m in messages), (bad, messages)
    messages.clear()
display.FiberArray1 = ['POINTS', 'f1']
display.FiberPolygons = [0, 0.2, 0.1, 1, 0.3, 0.2, 0, 0.4, 0.3]  # index goes down
assert non_background_pixels(shoot(view, 'FiberRepresentationBad.png')) == 0
assert any('FiberPolygons' in m for m in messages), messages
representation.RemoveObserver(observer)
display.FiberPolygons = VASE
assert image_error(shoot(view, 'FiberRepresentationBack.png'), baseline) <= THRESHOLD

# Only image data offers the representation.
sphere = Sphere()
sphere_display = Show(sphere, view)
assert 'Fiber Surface' not in sphere_display.Representation.Available, \
    sphere_display.Representation.Available
assert 'Surface' in sphere_display.Representation.Available
Hide(sphere, view)
Delete(sphere)

# State round trip.
state = os.path.join(outdir, 'FiberRepresentationState.pvsm')
SaveState(state)
ResetSession()
LoadState(state)
view = GetActiveViewOrCreate('RenderView')
volume = FindSource('FiberTestVolume1')
assert volume is not None, GetSources()
display = GetDisplayProperties(volume, view)
assert display.Representation == 'Fiber Surface', display.Representation
assert list(display.FiberPolygons) == VASE, list(display.FiberPolygons)
assert abs(display.FiberSegmentSize - 0.2) < 1e-12, display.FiberSegmentSize
assert list(display.FiberPolygonColors) == BLUE, list(display.FiberPolygonColors)
view.ViewSize = [300, 300]
reloaded_error = image_error(shoot(view, 'FiberRepresentationReloaded.png'), baseline)
print('TestFiberSurfaceRepresentation: after LoadState: error %g' % reloaded_error)
assert reloaded_error <= THRESHOLD, reloaded_error

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceRepresentation: ok')
