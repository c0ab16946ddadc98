# SPDX-License-Identifier: BSD-3-Clause
"""Python Trace of the 'Fiber Surface' representation produces runnable code: trace a session
that sets every fiber property (as the GUI panel does), replay the trace in a fresh session,
and compare the images.
Run as: pvpython TestFiberSurfaceTrace.py PLUGIN.so OUTPUT_DIR"""
import os
import sys

from paraview.simple import *
from paraview import smtrace
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import THRESHOLD, image_error, place_camera, start_test

outdir, _, _ = start_test('TestFiberSurfaceTrace', globals())


def shoot(name):
    view = GetActiveView()
    view.ViewSize = [240, 240]
    view.OrientationAxesVisibility = 0
    place_camera(view)
    path = os.path.join(outdir, name)
    SaveScreenshot(path, view, ImageResolution=[240, 240])
    return path


smtrace.start_trace()
volume = FiberTestVolume(Preset='Revolution', Dimensions=[40, 40, 40])
view = CreateRenderView()
SetActiveView(view)
display = Show(volume, view)
# Property edits are traced the way the GUI's panel traces them (vtkSMTrace's
# PropertiesModified scope around the change); plain pvpython assignments are not traced.
edit = smtrace.PropertiesModified(display)
display.Representation = 'Fiber Surface'
display.FiberArray1 = ['POINTS', 'f1']
display.FiberArray2 = ['POINTS', 'f2']
display.FiberPolygons = [0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7,
                         1, 0.1, -0.9, 1, 0.2, 0.9]
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0, 0.9, 0.45, 0.2, 1.0]
display.FiberPolygonClosed = [1, 0]
display.FiberSegmentSize = 0.3
display.FiberMacrocellSize = 4
display.FiberInterpolation = 'Cubic B-Spline'
display.FiberGuaranteedHits = 1
edit.finalize()
Render(view)
trace = smtrace.stop_trace()
with open(os.path.join(outdir, 'trace.py'), 'w') as f:
    f.write(trace)
for name in ('FiberPolygons', 'FiberPolygonColors', 'FiberPolygonClosed', 'FiberSegmentSize',
             'FiberInterpolation', "'Fiber Surface'"):
    assert name in trace, (name, trace)
original = shoot('traced-session.png')

ResetSession()
exec(compile(trace, 'trace.py', 'exec'), {})
replayed = shoot('replayed-trace.png')
error = image_error(replayed, original)
print('TestFiberSurfaceTrace: replayed trace vs traced session: error %g' % error)
assert error <= THRESHOLD, error
replayed_display = GetDisplayProperties(FindSource('FiberTestVolume1'), GetActiveView())
assert replayed_display.FiberInterpolation == 'Cubic B-Spline'
assert list(replayed_display.FiberPolygonClosed) == [1, 0]
for v in GetViews():
    Delete(v)
print('TestFiberSurfaceTrace: ok')
