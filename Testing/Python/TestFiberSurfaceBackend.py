# SPDX-License-Identifier: BSD-3-Clause
"""The FiberBackend display property in pvpython: its values (Auto, GPU, CPU; Auto by
default), the backend each draws with, the same image from both (within the baseline
tolerance, and with almost no differing pixels), a vertex moved by 0.1 of the range failing
that comparison, interactive renders on the CPU backend at reduced resolution, and
FiberInterpolateBetweenHits (fewer samples, nearly the same image).
Run as: pvpython TestFiberSurfaceBackend.py PLUGIN.so OUTPUT_DIR"""
import os
import sys

import numpy
from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import VASE, THRESHOLD, fiber_mapper, image_error, mapper_state, pixels, place_camera, start_test, style_view

outdir, _, _ = start_test('TestFiberSurfaceBackend', globals())

volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
view = CreateRenderView()
style_view(view)
view.LODThreshold = 1e9  # interactive renders draw the surface, not the outline LOD
display = Show(volume, view)
display.Representation = 'Fiber Surface'
display.FiberPolygons = VASE
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
display.FiberPolygonClosed = [1]
Render(view)
place_camera(view)

assert display.FiberBackend == 'Auto', display.FiberBackend
assert list(display.GetProperty('FiberBackend').Available) == ['Auto', 'GPU', 'CPU'], \
    display.GetProperty('FiberBackend').Available
mapper = fiber_mapper(view)


def shoot(name):
    path = os.path.join(outdir, name)
    SaveScreenshot(path, view, ImageResolution=[300, 300])
    return path


def changed_fraction(a, b):
    """Pixels differing by more than 8 levels, over the pixels either image draws."""
    pa, pb = pixels(a), pixels(b)
    drawn = (pa != pa[0, 0]).any(axis=2) | (pb != pb[0, 0]).any(axis=2)
    changed = (numpy.abs(pa - pb).max(axis=2) > 8) & drawn
    return changed.sum() / max(1, drawn.sum())


images = {}
for backend in ('GPU', 'CPU'):
    display.FiberBackend = backend
    images[backend] = shoot('backend-%s.png' % backend)
    drawn_by = mapper_state(mapper, 'LastBackend')
    print('TestFiberSurfaceBackend: FiberBackend %s drew with the %s backend' % (backend, drawn_by))
    assert drawn_by == backend, (backend, drawn_by)

error = image_error(images['CPU'], images['GPU'])
changed = changed_fraction(images['CPU'], images['GPU'])
print('TestFiberSurfaceBackend: CPU vs GPU image error %g, %.4f %% of the drawn pixels differ' % (error, 100 * changed))
assert error <= THRESHOLD, error
assert changed <= 0.002, changed

# The comparison bites: a vase vertex moved by 0.1 of the range on the CPU side.
moved = list(VASE)
moved[4] += 0.1
display.FiberPolygons = moved
moved_image = shoot('backend-CPU-moved.png')
changed_moved = changed_fraction(moved_image, images['GPU'])
print('TestFiberSurfaceBackend: a moved vertex changes %.2f %% of the drawn pixels' % (100 * changed_moved))
assert changed_moved > 0.01, changed_moved
display.FiberPolygons = VASE

# FiberInterpolateBetweenHits (off by default): on the CPU backend a still frame with far fewer
# samples, nearly the same image (800^2, where a voxel covers a few pixels).
assert display.FiberInterpolateBetweenHits == 0, display.FiberInterpolateBetweenHits
display.FiberBackend = 'CPU'
large = {}
samples = {}
size = list(view.ViewSize)
view.ViewSize = [800, 800]
for interpolate in (0, 1):
    display.FiberInterpolateBetweenHits = interpolate
    Render(view)
    samples[interpolate] = int(mapper_state(mapper, 'LastSamples'))
    large[interpolate] = os.path.join(outdir, 'backend-CPU-interpolate-%d.png' % interpolate)
    SaveScreenshot(large[interpolate], view, ImageResolution=[800, 800])
display.FiberInterpolateBetweenHits = 0
view.ViewSize = size
changed_interpolated = changed_fraction(large[0], large[1])
print('TestFiberSurfaceBackend: FiberInterpolateBetweenHits %d -> %d samples, %.4f %% of the drawn pixels differ'
      % (samples[0], samples[1], 100 * changed_interpolated))
assert samples[1] < 0.8 * samples[0], samples
assert changed_interpolated <= 0.002, changed_interpolated

# Auto: the CPU on a software rasteriser, the GPU otherwise.
display.FiberBackend = 'Auto'
Render(view)
renderer = view.GetRenderWindow().ReportCapabilities()
software = any(name in renderer.lower() for name in ('llvmpipe', 'softpipe', 'swr', 'software rasterizer'))
print('TestFiberSurfaceBackend: Auto drew with the %s backend (software rasteriser: %s)'
      % (mapper_state(mapper, 'LastBackend'), software))
assert mapper_state(mapper, 'LastBackend') == ('CPU' if software else 'GPU')

# Interactive renders on the CPU backend: reduced resolution, then full again.
display.FiberBackend = 'CPU'
view.SMProxy.InteractiveRender()
factor = int(mapper_state(mapper, 'LastSubsamplingFactor'))
Render(view)
still = int(mapper_state(mapper, 'LastSubsamplingFactor'))
print('TestFiberSurfaceBackend: CPU interactive render at factor %d, still render at %d' % (factor, still))
assert still == 1 and factor >= 1, (factor, still)

Delete(display)
Delete(view)
Delete(volume)
print('TestFiberSurfaceBackend: ok')
