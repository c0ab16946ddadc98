# SPDX-License-Identifier: BSD-3-Clause
"""What a polygon drag costs in a ParaView view: per edit, FiberPolygons set and pushed, then a
frame, as the Fiber Polygons panel does while the mouse moves. Still frames (what the panel
rendered before) and interactive frames (what it renders now during a drag: the mapper
subsamples to fit ParaView's interactive frame time) are interleaved edit by edit, so both see
the same machine load. Medians after 3 warm-up edits. A measuring script: it asserts nothing.

  pvpython --force-offscreen-rendering fiber_drag_benchmark.py PLUGIN.so [EDITS]

The Isabel pair of ../shared/data (two time steps of the wind speed) with two box polygons,
one translucent, at 800x600 and 1024x1024; the analytic Molecular Orbital volume when the
data are absent."""
import os
import statistics
import sys
import time

from paraview.simple import *
from paraview import servermanager

plugin = sys.argv[1]
edits = int(sys.argv[2]) if len(sys.argv) > 2 else 20
LoadPlugin(plugin, remote=False, ns=globals())
import fibersurfaces

shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'data')
if os.path.exists(os.path.join(shared, 'isabel_30.vti')):
    source, names = fibersurfaces.pair_files(os.path.join(shared, 'isabel_30.vti'),
                                             os.path.join(shared, 'isabel_31.vti'))
    scene = 'Isabel pair (125 x 125 x 25)'
    boxes = [(8.0, 8.0, 30.0, 30.0), (30.0, 30.0, 55.0, 55.0)]
else:
    source = FiberTestVolume(Preset='Molecular Orbital', Dimensions=[128, 128, 128])
    names = ('f1', 'f2')
    scene = 'Molecular Orbital 128^3'
    boxes = [(0.2, 0.2, 0.5, 0.5), (0.5, 0.5, 0.8, 0.8)]

view = CreateRenderView()
view.OrientationAxesVisibility = 0
display = Show(source, view)
display.Representation = 'Fiber Surface'
display.FiberArray1 = ['POINTS', names[0]]
display.FiberArray2 = ['POINTS', names[1]]
display.FiberPolygonColors = [0.23, 0.51, 0.93, 1.0, 0.93, 0.55, 0.2, 0.5]


def set_boxes(shift):
    values = []
    for p, (a, b, c, d) in enumerate(boxes):
        c += shift if p == 0 else 0.0  # the drag moves the first box's right edge
        values += [p, a, b, p, c, b, p, c, d, p, a, d]
    display.FiberPolygons = values


print('| view | edits | still frame + edit ms | interactive frame + edit ms | ratio |')
print('|---|---|---|---|---|')
for size in ([800, 600], [1024, 1024]):
    view.ViewSize = size
    set_boxes(0.0)
    ResetCamera(view)
    Render(view)
    times = {'still': [], 'interactive': []}
    for k in range(edits + 3):
        for mode in ('still', 'interactive'):
            start = time.perf_counter()
            set_boxes(0.05 * (k % 7))  # the property push is part of an edit
            if mode == 'still':
                view.SMProxy.StillRender()
            else:
                view.SMProxy.InteractiveRender()
            elapsed = 1e3 * (time.perf_counter() - start)
            if k >= 3:
                times[mode].append(elapsed)
    still = statistics.median(times['still'])
    interactive = statistics.median(times['interactive'])
    print('| %s, %dx%d | %d | %.0f | %.0f | %.1f |' % (scene, size[0], size[1], edits, still, interactive,
                                                      still / interactive))
print('fiber_drag_benchmark: done')
