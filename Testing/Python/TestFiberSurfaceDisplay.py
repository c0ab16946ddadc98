# SPDX-License-Identifier: BSD-3-Clause
"""ParaView's standard display controls on the 'Fiber Surface' representation (pvpython,
builtin session), on the GPU and on the CPU backend:
- Opacity scales every polygon's alpha: at 0.5 the surface is translucent (the image changes,
  the inner wall shows through, no pixel is brighter than the opaque one plus blending), and
  at 1 the image is the opaque one again;
- Color By a point array colours each surface by that array at the hit through the display's
  lookup table: with an all-red table every surface pixel is red (no green or blue, specular
  off), with a red-to-blue table over f2 the top of the vase is bluer than its bottom, and a
  scalar bar of that table can be shown; Solid Color returns to the polygon colours (the image
  of before, error 0).
Run as: pvpython TestFiberSurfaceDisplay.py PLUGIN.so OUTPUT_DIR"""
import os
import sys

from paraview.simple import *
import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import VASE, pixels, place_camera, start_test, style_view

outdir, _, check = start_test('TestFiberSurfaceDisplay', globals())

volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
view = CreateRenderView()
style_view(view)
# The colours are checked pixel by pixel: without FXAA, which blends every opaque surface's
# silhouette with the background (TestFiberSurfaceFXAA tests it).
view.UseFXAA = 0
display = Show(volume, view)
display.Representation = 'Fiber Surface'
display.FiberPolygons = VASE
display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
display.Ambient = 0.25
display.Diffuse = 0.75
display.Specular = 0.0
Render(view)
place_camera(view)


def shoot(name):
    path = os.path.join(outdir, name + '.png')
    SaveScreenshot(path, view, ImageResolution=[300, 300])
    return path


def changed(path, reference):
    """How many pixels differ by more than 2 levels (vtkImageDifference forgives smooth
    changes such as a translucent blend: it scores them 0)."""
    return int((numpy.abs(pixels(path) - pixels(reference)).max(axis=2) > 2).sum())


def surface(path):
    """The image's pixels and the mask of those that are not background."""
    p = pixels(path)
    return p, (p != p[0, 0]).any(axis=2)


for backend in ('GPU', 'CPU'):
    display.FiberBackend = backend
    opaque = shoot('opaque-' + backend)
    p, mask = surface(opaque)
    check(mask.sum() > 5000 and (p[mask][:, 2] > p[mask][:, 0]).mean() > 0.99,
          '%s: the opaque vase in its blue polygon colour' % backend)

    display.Opacity = 0.5
    translucent = shoot('translucent-' + backend)
    q, qmask = surface(translucent)
    # vtkImageDifference forgives the smooth change (it scores 0 here), so count pixels.
    moved = (numpy.abs(q - p).max(axis=2)[mask] > 8).mean()
    check(moved > 0.3, '%s: Opacity 0.5 changes %.0f%% of the surface pixels by more than 8 '
          'levels' % (backend, 100.0 * moved))
    check(q[mask].sum() < p[mask].sum() and qmask.sum() > 0.9 * mask.sum(),
          '%s: the translucent vase blends with the dark background (%.0f%% of the opaque '
          'brightness)' % (backend, 100.0 * q[mask].sum() / p[mask].sum()))
    display.Opacity = 1.0
    again = changed(shoot('opaque-again-' + backend), opaque)
    check(again == 0, '%s: Opacity 1 is the opaque image again (%d pixels differ)' % (backend, again))

    # Color By f2 through an all-red table: every surface pixel is red.
    ColorBy(display, ('POINTS', 'f2'))
    table = GetColorTransferFunction('f2')
    table.RGBPoints = [-1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0]
    red = shoot('red-' + backend)
    r, rmask = surface(red)
    check(rmask.sum() > 5000 and (r[rmask][:, 1:].max(axis=1) <= 2).mean() > 0.99
          and (r[rmask][:, 0] > 20).mean() > 0.95,
          '%s: Color By f2 through an all-red table draws every surface pixel red' % backend)
    # A red-to-blue table over f2 (z, up in the image): the top is bluer than the bottom.
    table.RGBPoints = [-1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]
    ramp = shoot('ramp-' + backend)
    g, gmask = surface(ramp)
    rows = numpy.nonzero(gmask.any(axis=1))[0]  # row 0 is the bottom (VTK image order)
    bottom = gmask.copy()
    bottom[rows[0] + (rows[-1] - rows[0]) // 3:] = False
    top = gmask.copy()
    top[:rows[-1] - (rows[-1] - rows[0]) // 3] = False
    blueness = lambda m: g[m][:, 2].sum() / max(1, g[m][:, 0].sum() + g[m][:, 2].sum())
    check(blueness(top) > blueness(bottom) + 0.15,
          '%s: red-to-blue over f2: the top is bluer (%.2f) than the bottom (%.2f)'
          % (backend, blueness(top), blueness(bottom)))
    display.SetScalarBarVisibility(view, True)
    Render(view)
    display.SetScalarBarVisibility(view, False)
    # Solid Color: the polygon colours again.
    ColorBy(display, None)
    solid = changed(shoot('solid-' + backend), opaque)
    check(solid == 0, '%s: Solid Color returns to the polygon colour (%d pixels differ)' % (backend, solid))

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceDisplay: ok')
