# SPDX-License-Identifier: BSD-3-Clause
"""Colour and depth of the 'Fiber Surface' representation describe the same pixels in a
ParaView render view: every pixel with the surfaces' colour has a depth below 1 and the
reverse, for the presets and several cameras, in still renders and in interactive renders
(which the mapper ray casts at reduced resolution, writing the depth of every pixel).

The depth is read when the scene's renderer ends. ParaView's orientation-axes renderer
(layer 1, viewport [0, 0, 0.25, 0.25], Erase on) clears the depth of the lower-left block
afterwards, hidden axes or not: a depth buffer read after the whole render shows colour
without depth there for any representation, ParaView's own Surface included (checked
below), which was the reported "block of pixels with colour but depth 1".
Run as: pvpython TestFiberSurfaceDepthCoverage.py PLUGIN.so"""
import os
import sys

import numpy as np
from paraview.simple import *
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import fiber_mapper, mapper_state, start_test, style_view

start_test('TestFiberSurfaceDepthCoverage', globals(), outdir_arg=None)  # no output folder
SIZE = 256
BACKGROUND = np.array([0.1, 0.1, 0.15]) * 255.0
CAMERAS = [(2.6, -1.8, 1.4), (1.3, 0.4, 2.9), (-2.2, 2.4, -1.1)]


def make_view():
    view = CreateRenderView()
    style_view(view, SIZE)  # its background is BACKGROUND
    view.LODThreshold = 1e9  # never the outline LOD: interactive renders draw the surface
    # FXAA blends an opaque surface's silhouette into background pixels, which then have
    # colour without depth, for fiber surfaces as for any surface (TestFiberSurfaceFXAA).
    view.UseFXAA = 0
    return view


class SceneDepth:
    """The depth buffer as the scene renderer leaves it (before the annotation layers)."""

    def __init__(self, view):
        self.window = view.GetRenderWindow()
        self.depth = None
        view.GetRenderer().AddObserver('EndEvent', self.grab)

    def grab(self, caller, event):
        values = vtkFloatArray()
        self.window.GetZbufferData(0, 0, SIZE - 1, SIZE - 1, values)
        self.depth = numpy_support.vtk_to_numpy(values).reshape(SIZE, SIZE).copy()


def window_buffer(view, kind):
    """The view's window buffer as it is (no re-render): kind 'RGB' or 'ZBuffer'."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    getattr(grab, 'SetInputBufferTypeTo' + kind)()
    grab.Update()
    return numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())


def colour(view):
    rgb = window_buffer(view, 'RGB')
    return (np.abs(rgb.reshape(SIZE, SIZE, 3).astype(float) - BACKGROUND) > 1.5).any(axis=2)


def final_depth(view):
    return window_buffer(view, 'ZBuffer').reshape(SIZE, SIZE)


def place(view, position):
    view.CameraPosition = list(position)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0


failures = []
for preset, backend in [('Revolution', 'GPU'), ('Molecular Orbital', 'GPU'), ('Prism', 'GPU'),
                        ('Revolution', 'CPU'), ('Molecular Orbital', 'CPU')]:
    volume = FiberTestVolume(Preset=preset, Dimensions=[128, 128, 128])
    view = make_view()
    display = Show(volume, view)
    display.Representation = 'Fiber Surface'
    # Both backends: the GLSL (at reduced resolution in interactive renders, as frames on
    # llvmpipe are far too slow for the interactive rate) and the CPU backend.
    display.FiberBackend = backend
    scene = SceneDepth(view)
    Render(view)
    mapper = fiber_mapper(view)
    renderer = view.GetRenderWindow().ReportCapabilities().lower()
    slow_backend = backend == 'GPU' and any(name in renderer for name in ('llvmpipe', 'softpipe', 'swr'))
    for position in CAMERAS:
        place(view, position)
        for interactive in (False, True):
            if interactive:
                view.SMProxy.InteractiveRender()
            else:
                Render(view)
            coloured = colour(view)
            deep = scene.depth < 1.0
            without_depth = int((coloured & ~deep).sum())
            without_colour = int((deep & ~coloured).sum())
            factor = int(mapper_state(mapper, 'LastSubsamplingFactor'))
            print(f'{preset} {backend} {position} {"interactive" if interactive else "still"} (factor {factor}): '
                  f'{int(coloured.sum())} coloured, {without_depth} without depth, {without_colour} depth '
                  f'without colour', flush=True)
            if coloured.sum() < 1000 or without_depth or without_colour:
                failures.append((preset, position, interactive))
            # The factor adapts: full resolution when a full frame fits the interactive
            # update rate. The GLSL on llvmpipe never fits at 256^2 (the CPU backend may).
            if interactive and factor < 2 and slow_backend:
                failures.append((preset, position, 'interactive render at full resolution'))
    Delete(display)
    Delete(view)
    Delete(volume)

# The cause of the reported block: the final depth buffer of a stock Surface representation
# has colour without depth in the lower-left quarter block, and only there.
sphere = Sphere(Radius=1.0, ThetaResolution=64, PhiResolution=64)
view = make_view()
Show(sphere, view)
scene = SceneDepth(view)
Render(view)
place(view, (1.3, 0.4, 2.9))
Render(view)
coloured = colour(view)
after = coloured & ~(final_depth(view) < 1.0)
during = coloured & ~(scene.depth < 1.0)
block = SIZE // 4
print(f'stock Surface: {int(after[:block, :block].sum())} pixels with colour but no final depth in the '
      f'lower-left block, {int(after.sum() - after[:block, :block].sum())} elsewhere; '
      f'{int(during.sum())} at the scene renderer\'s end', flush=True)
if after[:block, :block].sum() < 1000:
    failures.append('the stock Surface representation no longer shows the cleared block')
Delete(view)
Delete(sphere)

assert not failures, failures
print('TestFiberSurfaceDepthCoverage: ok')
