# SPDX-License-Identifier: BSD-3-Clause
"""One image however the volume is cut (issue 21), in one process (pvpython, builtin):
the Revolution volume cut into 2, 3 and 4 Extract Subset blocks along each axis, blocks that
share their border planes, grouped, is drawn exactly as the whole volume: at most 0.01 % of
the pixels differ by more than 8 levels, on both backends, with an oblique camera and one
grazing along a cut, with a closed, an open and a translucent polygon. The same for the Isabel
pair of ../shared/data (two time steps paired with Append Attributes, cut at y = 62) when it is
there. Each comparison is also made block by block (FiberMergeBlocks off) and printed: that
is the drawing before the blocks were merged, and it shows the seams the test guards against.
Blocks with a gap of one cell between them are drawn block by block, with no surface in the gap.
Run as: pvpython TestFiberSurfaceBlocks.py PLUGIN.so OUTPUT_DIR [SHARED_DATA_DIR]"""
import os
import sys

from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import off_pixels, start_test, style_view

shared = sys.argv[3] if len(sys.argv) > 3 else ''
outdir, messages, check = start_test('TestFiberSurfaceBlocks', globals())
SIZE = [300, 300]
BOUND = 0.0001 * SIZE[0] * SIZE[1]  # 0.01 % of the pixels

view = CreateRenderView()
style_view(view, SIZE[0])


# The Revolution vase (closed, translucent), an opaque ring inside it and an open polyline.
REVOLUTION_POLYGONS = [0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7,
                       1, 0.1, -0.4, 1, 0.3, -0.4, 1, 0.3, 0.4, 1, 0.1, 0.4,
                       2, 0.9, -0.9, 2, 1.1, 0.0, 2, 0.9, 0.9]
REVOLUTION_COLORS = [0.25, 0.55, 0.9, 0.5, 0.9, 0.4, 0.2, 1.0, 0.3, 0.8, 0.3, 1.0]
REVOLUTION_CLOSED = [1, 1, 0]

CAMERAS = {
    'oblique': ([3.2, -4.0, 2.6], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
    # Looking along the cut plane through the volume's centre (x = 0 for the x cuts, and so on).
    'grazing-x': ([0.0, -5.5, 0.4], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
    'grazing-y': ([-5.5, 0.0, 0.4], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
    'grazing-z': ([-4.0, 3.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
}


def show(source, polygons, colors, closed, arrays=None):
    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    if arrays:
        display.FiberArray1 = ['POINTS', arrays[0]]
        display.FiberArray2 = ['POINTS', arrays[1]]
    display.FiberPolygons = polygons
    display.FiberPolygonColors = colors
    display.FiberPolygonClosed = closed
    return display


def shoot(display, name, camera, backend):
    display.FiberBackend = backend
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = camera
    view.CameraViewAngle = 30.0
    path = os.path.join(outdir, name + '.png')
    SaveScreenshot(path, view, ImageResolution=SIZE)
    return path


def pieces(whole_extent, axis, count, gap=0):
    """VOIs of `count` blocks along `axis` that share their border planes (gap 0), or leave
    `gap` cells between them."""
    lo, hi = whole_extent[2 * axis], whole_extent[2 * axis + 1]
    cuts = [lo + round((hi - lo) * i / count) for i in range(count + 1)]
    vois = []
    for i in range(count):
        voi = list(whole_extent)
        voi[2 * axis] = cuts[i] + (gap if i > 0 else 0)
        voi[2 * axis + 1] = cuts[i + 1]
        vois.append(voi)
    return vois


def compare(volume, whole_extent, axis, count, polygons, colors, closed, arrays, cameras, tag):
    """Renders the whole volume and its blocks; returns the worst off-pixel counts (merged,
    block by block)."""
    worst = [0, 0]
    blocks = [ExtractSubset(Input=volume, VOI=voi) for voi in pieces(whole_extent, axis, count)]
    group = GroupDatasets(Input=blocks)
    for backend in ('GPU', 'CPU'):
        whole = show(volume, polygons, colors, closed, arrays)
        Render(view)
        references = {c: shoot(whole, '%s-whole-%s-%s' % (tag, c, backend), CAMERAS[c], backend)
                      for c in cameras}
        Hide(volume, view)
        grouped = show(group, polygons, colors, closed, arrays)
        for merge in (1, 0):
            grouped.FiberMergeBlocks = merge
            for c in cameras:
                png = shoot(grouped, '%s-%d-%s-%s-%s' % (tag, count, 'merged' if merge else 'blocks',
                                                         c, backend), CAMERAS[c], backend)
                off = off_pixels(png, references[c])
                worst[1 - merge] = max(worst[1 - merge], off)
                print('  %s, %d blocks along %s, %s, %s camera, %s backend: %d pixels off'
                      % (tag, count, 'xyz'[axis], 'merged' if merge else 'block by block', c, backend, off))
        grouped.FiberMergeBlocks = 1
        Hide(group, view)
    for proxy in [group] + blocks:
        Delete(proxy)
    return worst


volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
volume.UpdatePipeline()
extent = [0, 47, 0, 47, 0, 47]
before = 0
for axis in range(3):
    for count in (2, 3, 4):
        merged, block_by_block = compare(volume, extent, axis, count, REVOLUTION_POLYGONS,
                                         REVOLUTION_COLORS, REVOLUTION_CLOSED, None,
                                         ['oblique', 'grazing-' + 'xyz'[axis]], 'revolution')
        before = max(before, block_by_block)
        check(merged <= BOUND, '%d blocks along %s: %d pixels off (block by block: %d)'
              % (count, 'xyz'[axis], merged, block_by_block))
print('TestFiberSurfaceBlocks: block by block (before merging) the worst case had %d pixels off' % before)
check(not any('rror' in m for m in messages), 'no error: %s' % messages)

# Blocks with a gap of one cell: not one volume, so drawn block by block; nothing is drawn in
# the gap (those cells have no data), and the merge does not pretend otherwise.
gapped = [ExtractSubset(Input=volume, VOI=voi) for voi in pieces(extent, 0, 2, gap=1)]
group = GroupDatasets(Input=gapped)
display = show(group, REVOLUTION_POLYGONS, REVOLUTION_COLORS, REVOLUTION_CLOSED)
shoot(display, 'gap', CAMERAS['oblique'], 'CPU')
mappers = [view.GetRenderer().GetVolumes().GetItemAsObject(i).GetMapper()
           for i in range(view.GetRenderer().GetVolumes().GetNumberOfItems())]
states = [str(m) for m in mappers if m is not None and m.GetClassName() == 'vtkFiberSurfaceBlockMapper']
check(states and 'DrawsMergedBlocks: 0' in states[0] and 'NumberOfBlockMappers: 2' in states[0],
      'blocks with a one-cell gap are drawn block by block')
Hide(group, view)

# The Isabel pair, when ../shared/data has it: two time steps paired, cut at y = 62.
isabel = [os.path.join(shared, 'isabel_%d.vti' % step) for step in (30, 31)]
if all(os.path.exists(p) for p in isabel):
    readers = [XMLImageDataReader(FileName=[p]) for p in isabel]
    pair = AppendAttributes(Input=readers)
    pair.UpdatePipeline()
    names = pair.PointData.keys()
    arrays = [n for n in names if n.startswith('velocityMag')][:2]
    boxes = [0, 6, 10, 0, 50, 54, 0, 45, 70, 0, 2, 20, 1, 10, 6, 1, 54, 50, 1, 70, 45, 1, 20, 2]
    colors = [0.9, 0.35, 0.25, 1.0, 0.25, 0.5, 0.9, 0.5]
    isabel_extent = pair.GetDataInformation().GetExtent()
    CAMERAS['isabel'] = ([-150.0, -700.0, 450.0], [250.0, 250.0, 50.0], [0.0, 0.0, 1.0])
    CAMERAS['isabel-grazing'] = ([-600.0, 249.0, 60.0], [250.0, 249.0, 50.0], [0.0, 0.0, 1.0])
    merged, block_by_block = compare(pair, list(isabel_extent), 1, 2, boxes, colors, [1, 1], arrays,
                                     ['isabel', 'isabel-grazing'], 'isabel')
    check(merged <= BOUND, 'the Isabel pair in 2 blocks: %d pixels off (block by block: %d)'
          % (merged, block_by_block))
else:
    print('TestFiberSurfaceBlocks: no Isabel pair in %r, that case is skipped' % shared)

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceBlocks: ok')
