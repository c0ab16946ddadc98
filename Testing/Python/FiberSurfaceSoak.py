# SPDX-License-Identifier: BSD-3-Clause
"""Soak test (not part of CI): many random polygon edits and camera moves against one
'Fiber Surface' representation in pvpython. Every frame must show a surface, no edit may
modify the mapper (which would rebuild its shader), and the process's resident memory must
stop growing once warm.

  pvpython --force-offscreen-rendering Testing/Python/FiberSurfaceSoak.py PLUGIN.so [FRAMES]

(under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"). Prints a table and 'soak: ok'."""
import os
import random
import sys
import time

from paraview.simple import *
from vtkmodules.util import numpy_support
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import fiber_mapper, load_plugin, resident_mib as rss_mib

# load_plugin, not start_test: sys.argv[2] is a frame count, and no list of messages grows
# while the resident memory is measured.
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
load_plugin(globals())


volume = FiberTestVolume(Preset='Revolution', Dimensions=[64, 64, 64])
view = CreateRenderView()
view.ViewSize = [256, 256]
view.OrientationAxesVisibility = 0
display = Show(volume, view)
display.Representation = 'Fiber Surface'
# The Revolution vase (Data/Revolution.fsp) and a translucent inner ring, in data units.
base = [[0, 0.25, -0.7], [0, 0.6, -0.7], [0, 0.8, 0.1], [0, 0.35, 0.7],
        [1, 0.1, -0.3], [1, 0.2, -0.3], [1, 0.2, 0.3], [1, 0.1, 0.3]]
count = 2
display.FiberPolygons = [x for v in base for x in v]
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0, 0.9, 0.45, 0.2, 0.5]
Render(view)


mapper = fiber_mapper(view)

grab = vtkWindowToImageFilter()
grab.SetInput(view.GetRenderWindow())
grab.ReadFrontBufferOff()


def surface_pixels():
    grab.Modified()
    grab.Update()
    pixels = numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
    return int((pixels != pixels[0]).any(axis=1).sum())


rng = random.Random(20261214)
current = [list(v) for v in base]
mapper_mtime = None
rows = []
empty_frames = 0
start = time.time()
for frame in range(frames + 1):
    # A random edit: jitter vertices of one polygon (a drag), or scale one about its centroid.
    p = rng.randrange(count)
    indices = [i for i, v in enumerate(current) if v[0] == p]
    if rng.random() < 0.7:
        for i in indices:
            current[i][1] = base[i][1] + rng.uniform(-0.03, 0.03)
            current[i][2] = base[i][2] + rng.uniform(-0.03, 0.03)
    else:
        s = rng.uniform(0.9, 1.1)
        cx = sum(current[i][1] for i in indices) / len(indices)
        cy = sum(current[i][2] for i in indices) / len(indices)
        for i in indices:
            current[i][1] = cx + s * (base[i][1] - cx)
            current[i][2] = cy + s * (base[i][2] - cy)
    display.FiberPolygons = [x for v in current for x in v]
    view.CameraPosition = [3.0 * rng.uniform(0.8, 1.2), -4.0, 2.5 * rng.uniform(-1, 1)]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    Render(view)
    pixels = surface_pixels()
    if pixels < 500:
        empty_frames += 1
    if frame == 10:
        # Warm. A modified mapper rebuilds its shader: edits and camera moves must not.
        mapper_mtime = mapper.GetMTime()
        warm_rss = rss_mib()
    if frame % max(1, frames // 10) == 0:
        rows.append((frame, rss_mib(), pixels, time.time() - start))

print('| frame | RSS (MiB) | surface pixels | elapsed (s) |')
print('|---|---|---|---|')
for row in rows:
    print('| %d | %.1f | %d | %.1f |' % row)
growth = rss_mib() - warm_rss
print('soak: %d frames, %d empty, RSS growth after warm-up %.1f MiB, %.1f ms per frame'
      % (frames, empty_frames, growth, 1000 * (time.time() - start) / (frames + 1)))
assert empty_frames == 0, empty_frames
assert mapper.GetMTime() == mapper_mtime, 'an edit or camera move modified the mapper'
assert growth < 20.0, 'resident memory grew by %.1f MiB' % growth
for v in GetViews():
    Delete(v)
print('soak: ok')
