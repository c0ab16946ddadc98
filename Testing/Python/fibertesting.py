# SPDX-License-Identifier: BSD-3-Clause
"""Helpers shared by the pvpython/pvbatch tests (imported from the tests' own folder)."""
import os

from vtkmodules.util import numpy_support
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

# The Revolution vase of Data/Revolution.fsp, as (polygon index, value1, value2) triplets.
VASE = [0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7]
# vtkImageDifference's thresholded error that an identical image passes; moving one vase
# vertex by 0.1 of the range gives about 5 (TestFiberSurfaceRepresentation shows it).
THRESHOLD = 0.5


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader


def image_error(png, reference):
    """vtkImageDifference's thresholded error of two PNGs (0 for identical images)."""
    readers = [read_png(png), read_png(reference)]  # alive until the difference ran
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    return difference.GetThresholdedError()


def pixels(png):
    """The PNG as a (height, width, 3) integer numpy array."""
    reader = read_png(png)
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return values.reshape(ny, nx, -1)[:, :, :3].astype(int)


def surface_pixels(png):
    """How many pixels differ from the first one (the background)."""
    p = pixels(png).reshape(-1, 3)
    return int((p != p[0]).any(axis=1).sum())


def fiber_mapper(view):
    """The view's vtkFiberSurfaceVolumeMapper (this process's copy)."""
    volumes = view.GetRenderer().GetVolumes()
    for i in range(volumes.GetNumberOfItems()):
        mapper = volumes.GetItemAsObject(i).GetMapper()
        if mapper is not None and mapper.GetClassName() == 'vtkFiberSurfaceVolumeMapper':
            return mapper
    raise AssertionError('no vtkFiberSurfaceVolumeMapper in the view')


def style_view(view, size=300):
    """The tests' view: no orientation axes, a fixed dark background."""
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]


def place_camera(view):
    """The camera of the C++ rendering tests (call after the view's first Render, which
    resets the camera)."""
    view.CameraPosition = [3.2, -4.0, 2.6]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0


def test_backend():
    """The backend a test run asks for (FIBERSURFACES_TEST_BACKEND=gpu|cpu), or None."""
    name = os.environ.get('FIBERSURFACES_TEST_BACKEND', '').upper()
    return name if name in ('GPU', 'CPU') else None


def use_test_backend(display):
    """Sets the display's FiberBackend to the run's backend, if the run asks for one."""
    backend = test_backend()
    if backend:
        display.FiberBackend = backend
    return backend


def mapper_state(mapper, key):
    """A value from the mapper's PrintSelf (the plugin's classes are not Python-wrapped)."""
    for line in str(mapper).splitlines():
        if line.strip().startswith(key + ':'):
            return line.split(':', 1)[1].strip()
    raise AssertionError('no %s in the mapper\'s PrintSelf' % key)
