# SPDX-License-Identifier: BSD-3-Clause
"""Issue 22's ParaView views at 1024x1024: a surface that fills the view, still frames and
interactive frames (a camera drag: the camera turns half a degree before every frame), and still
frames with FiberInterpolateBetweenHits on, the three kinds interleaved frame by frame so that all
see the same machine load; the interpolated frame's pixels off by more than 8 levels in a channel
against the traced one, at the first camera. Medians after 2
warm-up frames; the coverage (share of pixels the fiber surfaces cover) is read from a still
frame on a black background (the frame is written as fiber-view-SCENE.png to
$FIBER_VIEW_SCREENSHOTS, else the temporary folder). A measuring script: it asserts nothing.

  pvpython --force-offscreen-rendering fiber_view_benchmark.py PLUGIN.so [FRAMES] [SIZE]

Scenes: the analytic Revolution pair at 128^3 with its one polygon, zoomed until its surface
fills the view; the Isabel pair of ../shared/data (two time steps of the wind speed) with two
box polygons, one translucent, zoomed likewise (left out when the data are absent)."""
import os
import statistics
import sys
import tempfile
import time

from paraview.simple import *

# The tests' helpers: the mapper in the view, its PrintSelf values, PNG pixels.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'Python'))
import fibertesting

plugin = sys.argv[1]
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 7
size = int(sys.argv[3]) if len(sys.argv) > 3 else 1024
LoadPlugin(plugin, remote=False, ns=globals())
import fibersurfaces

shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'data')

view = CreateRenderView()
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.ViewSize = [size, size]


def coverage(path):
    """Share of pixels that are not the black background, in a still frame (saved to path)."""
    SaveScreenshot(path, view, ImageResolution=[size, size])
    return 100.0 * (fibertesting.pixels(path).max(axis=2) > 0).mean()


def measure(name, source, names, polygons, colors, zoom, elevation=0.0):
    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    display.FiberArray1 = ['POINTS', names[0]]
    display.FiberArray2 = ['POINTS', names[1]]
    if polygons is not None:
        fibersurfaces.set_polygons(display, polygons, colors)
    ResetCamera(view)
    camera = GetActiveCamera()
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(zoom)
    Render(view)
    folder = os.environ.get('FIBER_VIEW_SCREENSHOTS', tempfile.gettempdir())
    stem = os.path.join(folder, 'fiber-view-' + name.split(',')[0].split()[0])
    covered = coverage(stem + '.png')
    # FiberInterpolateBetweenHits: the same still frame with the pixels between traced ones
    # filled where that is safe; its pixels off by more than 8 levels against the traced one.
    display.FiberInterpolateBetweenHits = 1
    coverage(stem + '-interpolated.png')
    display.FiberInterpolateBetweenHits = 0
    exact, filled = fibertesting.pixels(stem + '.png'), fibertesting.pixels(stem + '-interpolated.png')
    off = 100.0 * (abs(exact.astype(int) - filled.astype(int)).max(axis=2) > 8).mean()
    mapper = fibertesting.fiber_mapper(view)
    times = {'still': [], 'interpolated': [], 'interactive': []}
    factors = []
    parts = {'caster': [], 'mapper': []}  # of the still frames (CPU backend; 0 on the GPU)
    for k in range(frames + 2):
        for mode in ('still', 'interpolated', 'interactive'):
            camera.Azimuth(0.5)
            display.FiberInterpolateBetweenHits = 1 if mode == 'interpolated' else 0
            start = time.perf_counter()
            if mode in ('still', 'interpolated'):
                view.SMProxy.StillRender()
            else:
                view.SMProxy.InteractiveRender()
            elapsed = 1e3 * (time.perf_counter() - start)
            if k >= 2:
                times[mode].append(elapsed)
                if mode == 'interactive':
                    factors.append(int(fibertesting.mapper_state(mapper, 'LastSubsamplingFactor')))
                elif mode == 'still':
                    for part in parts:
                        parts[part].append(float(fibertesting.mapper_state(
                            mapper, 'Last%sMilliseconds' % part.capitalize())))
                    samples = int(fibertesting.mapper_state(mapper, 'LastSamples'))
    Hide(source, view)
    print('| %s | %dx%d | %.0f | %.0f | %.0f | %.0f | %.1f | %.0f | %.3f | %.0f | %s |'
          % (name, size, size, covered, statistics.median(times['still']), statistics.median(parts['mapper']),
             statistics.median(parts['caster']), samples / float(size * size),
             statistics.median(times['interpolated']), off, statistics.median(times['interactive']),
             ' '.join(str(f) for f in sorted(set(factors)))))
    sys.stdout.flush()


# The still frame's parts: the mapper's whole share (depth read, rays, upload, draw) and its
# rays alone (FiberRayCaster::Render); the rest of the frame is ParaView's.
print('| scene | view | coverage % | still frame ms | of it the mapper ms | of that the rays ms | '
      'march samples per pixel | still frame, interpolated between hits, ms | its pixels off by > 8 levels % | '
      'interactive frame ms | subsampling |')
print('|---|---|---|---|---|---|---|---|---|---|---|')
revolution = FiberTestVolume(Preset='Revolution', Dimensions=[128, 128, 128])
measure('Revolution 128^3, its polygon', revolution, ('f1', 'f2'), None, None, 2.5, 60.0)
if os.path.exists(os.path.join(shared, 'isabel_30.vti')):
    source, names = fibersurfaces.pair_files(os.path.join(shared, 'isabel_30.vti'),
                                             os.path.join(shared, 'isabel_31.vti'))
    boxes = [[(8.0, 8.0), (30.0, 8.0), (30.0, 30.0), (8.0, 30.0)],
             [(30.0, 30.0), (55.0, 30.0), (55.0, 55.0), (30.0, 55.0)]]
    colors = [(0.23, 0.51, 0.93, 1.0), (0.93, 0.55, 0.2, 0.5)]
    measure('Isabel pair, two boxes (one translucent)', source, names, boxes, colors, 2.0)
print('fiber_view_benchmark: done')
