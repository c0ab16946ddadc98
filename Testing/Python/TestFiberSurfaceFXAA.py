# SPDX-License-Identifier: BSD-3-Clause
"""The render view's FXAA reaches fiber surfaces in one process as it reaches other geometry
(issue 21), on both backends (pvpython, builtin):
- turning FXAA on changes about as many silhouette pixels of an opaque fiber surface as of a
  stock Surface of similar size (it changed none before: VTK runs FXAA before volumes, and
  fiber surfaces were drawn as volumes; opaque ones are now drawn with the opaque geometry);
- with a stock sphere cutting through the surface, FXAA on and off differ only along edges:
  the surface and the sphere still occlude each other as before;
- a translucent fiber surface stays in the volume pass (opaque geometry drawn after it would
  cover its layers); the view's FXAA then runs on the finished frame instead (as under MPI), so
  it changes about as many of its pixels too (it changed none before).
Run as: pvpython TestFiberSurfaceFXAA.py PLUGIN.so OUTPUT_DIR"""
import os
import sys

from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import VASE, off_pixels, place_camera, seam_pixels, start_test, style_view

outdir, messages, check = start_test('TestFiberSurfaceFXAA', globals())

view = CreateRenderView()
style_view(view, 300)



def shoot(name, fxaa):
    view.UseFXAA = fxaa
    path = os.path.join(outdir, '%s-fxaa%d.png' % (name, fxaa))
    SaveScreenshot(path, view, ImageResolution=[300, 300])
    return path


def changed(name):
    """Pixels that FXAA changes by more than 8 levels."""
    off, on = shoot(name, 0), shoot(name, 1)
    return off_pixels(on, off), off, on


def fiber_actor_state(key='LastDrawnWithOpaqueGeometry'):
    volumes = view.GetRenderer().GetVolumes()
    for i in range(volumes.GetNumberOfItems()):
        text = str(volumes.GetItemAsObject(i))
        if key in text:
            return text.split(key + ':')[1].split()[0]
    raise AssertionError('no vtkFiberSurfaceLODVolume in the view')


volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
fiber = Show(volume, view)
fiber.Representation = 'Fiber Surface'
fiber.FiberPolygons = VASE
fiber.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
Render(view)
place_camera(view)
Hide(volume, view)

# The stock reference: a sphere of about the vase's size, as a Surface.
sphere = Sphere(Radius=0.75, ThetaResolution=96, PhiResolution=96)
stock = Show(sphere, view)
stock.DiffuseColor = [0.9, 0.5, 0.2]
stock_changed, _, _ = changed('sphere')
Hide(sphere, view)
check(stock_changed > 100, 'FXAA changes %d pixels of a stock Surface' % stock_changed)

Show(volume, view)
for backend in ('GPU', 'CPU'):
    fiber.FiberBackend = backend
    fiber_changed, _, _ = changed('vase-' + backend)
    state = fiber_actor_state()
    check(state == '1', '%s backend: the opaque vase is drawn with the opaque geometry' % backend)
    check(fiber_changed >= 0.3 * stock_changed,
          '%s backend: FXAA changes %d pixels of the opaque fiber surface (%d of the sphere)'
          % (backend, fiber_changed, stock_changed))

    # The sphere through the vase: occlusion both ways, unchanged by where the vase is drawn.
    Show(sphere, view)
    stock.Opacity = 1.0
    _, off, on = changed('vase-and-sphere-' + backend)
    inner = seam_pixels(on, off)
    check(inner <= 20, '%s backend: with a sphere through the vase, FXAA on and off differ in %d '
          'pixels away from edges' % (backend, inner))
    Hide(sphere, view)

    fiber.FiberPolygonColors = [0.25, 0.55, 0.9, 0.5]
    translucent_changed, _, _ = changed('translucent-vase-' + backend)
    check(fiber_actor_state() == '0', '%s backend: a translucent vase stays in the volume pass'
          % backend)
    # ... and FXAA runs on the finished frame instead (as ParaView's MPI compositing does), so
    # it reaches the translucent surface too (it changed 0 pixels before).
    check(fiber_actor_state('LastDeferredFXAA') == '1' and translucent_changed >= 0.3 * stock_changed,
          '%s backend: FXAA changes %d pixels of the translucent fiber surface (%d of the sphere)'
          % (backend, translucent_changed, stock_changed))
    fiber.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]

view.UseFXAA = 0
shoot('fxaa-off-again', 0)
check(fiber_actor_state() == '0', 'without FXAA the surface is drawn in the volume pass, as before')
check(fiber_actor_state('LastDeferredFXAA') == '0', 'without FXAA nothing runs it at the end either')
check(not any('rror' in m for m in messages), 'no error: %s' % messages)

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceFXAA: ok')
