# SPDX-License-Identifier: BSD-3-Clause
"""Helpers shared by the pvpython/pvbatch tests (imported from the tests' own folder)."""
import os
import sys

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

# The Revolution vase of Data/Revolution.fsp, as (polygon index, value1, value2) triplets.
VASE = [0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7]
# vtkImageDifference's thresholded error that an identical image passes; moving one vase
# vertex by 0.1 of the range gives about 5 (TestFiberSurfaceRepresentation shows it).
THRESHOLD = 0.5


def resident_mib():
    """Resident memory of this process in MiB (Linux: VmRSS of /proc/self/status); NaN
    elsewhere."""
    try:
        with open('/proc/self/status') as status:
            for line in status:
                if line.startswith('VmRSS:'):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float('nan')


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


def volume_mappers(view, shown_only=True):
    """The mappers of the view's volumes (this process's copies), in the renderer's order;
    shown_only: those of shown representations only (Hide keeps a volume in the renderer)."""
    volumes = view.GetRenderer().GetVolumes()
    found = [volumes.GetItemAsObject(i) for i in range(volumes.GetNumberOfItems())]
    return [v.GetMapper() for v in found
            if v.GetMapper() is not None and (v.GetVisibility() or not shown_only)]


def fiber_mapper(view):
    """The view's vtkFiberSurfaceVolumeMapper (this process's copy): a shown one before one
    whose representation is hidden."""
    for shown_only in (True, False):
        found = [m for m in volume_mappers(view, shown_only) if m.GetClassName() == 'vtkFiberSurfaceVolumeMapper']
        if found:
            return found[0]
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


def use_test_material(display):
    """The C++ rendering tests' material (their baselines' lighting) on a display."""
    display.Ambient = 0.25
    display.Diffuse = 0.75
    display.Specular = 0.25
    display.SpecularPower = 24.0


def show_fiber_surface(source, view, segment=0.2, macrocell=2):
    """Shows `source` as 'Fiber Surface' on the run's backend with the tests' material, a fine
    fixed step and small macrocells (the Revolution baselines' settings)."""
    from paraview.simple import Show
    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    use_test_backend(display)
    use_test_material(display)
    display.FiberSegmentSize = segment
    display.FiberMacrocellSize = macrocell
    return display


def mapper_state(mapper, key):
    """A value from the mapper's PrintSelf (the plugin's classes are not Python-wrapped)."""
    for line in str(mapper).splitlines():
        if line.strip().startswith(key + ':'):
            return line.split(':', 1)[1].strip()
    raise AssertionError('no %s in the mapper\'s PrintSelf' % key)


def collect_messages():
    """A list that receives every error and warning vtkOutputWindow shows (what the GUI's
    output window and pvpython print) from now on."""
    messages = []

    # vtkOutputWindow passes the text as call data; observe it through a Python callable
    # that declares the call-data type.
    @calldata_type(VTK_STRING)
    def collect(caller, event, text):
        messages.append(text)

    window = vtkOutputWindow.GetInstance()
    window.AddObserver(vtkCommand.ErrorEvent, collect)
    window.AddObserver(vtkCommand.WarningEvent, collect)
    return messages


def off_pixels(path, reference):
    """Pixels that differ from the reference by more than 8 levels in some channel (issue 21's
    measure; seam_pixels leaves out those near edges)."""
    return int((numpy.abs(pixels(path) - pixels(reference)).max(axis=2) > 8).sum())


def seam_pixels(path, reference):
    """Pixels that differ by more than 8 levels away from the reference's edges (silhouettes
    and creases, where sub-pixel differences flip whole pixels). vtkImageDifference forgives a
    one-pixel seam, so seams between MPI pieces or blocks are counted with this."""
    a, b = pixels(path), pixels(reference)
    edge = numpy.zeros(b.shape[:2], bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            edge |= numpy.abs(b - numpy.roll(numpy.roll(b, dy, 0), dx, 1)).max(axis=2) > 24
    near_edge = edge.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            near_edge |= numpy.roll(numpy.roll(edge, dy, 0), dx, 1)
    return int((~near_edge & (numpy.abs(a - b).max(axis=2) > 8)).sum())


def output_dir(position=2):
    """The test's output folder, sys.argv[position], made if it is not there."""
    outdir = sys.argv[position]
    os.makedirs(outdir, exist_ok=True)
    return outdir


def load_plugin(namespace, position=1, remote=False):
    """Loads the plugin sys.argv[position] into `namespace` (the test's globals(), where its
    proxies become names). remote: connected to a pvserver, load it on the server first, then
    on the client (a client-server session needs both)."""
    from paraview.simple import LoadPlugin
    plugin = sys.argv[position]
    if remote:
        LoadPlugin(plugin, remote=True, ns=namespace)
    LoadPlugin(plugin, remote=False, ns=namespace)


def start_test(name, namespace, outdir_arg=2, brief=False):
    """The shared start of a test run as `pvpython TEST.py PLUGIN.so OUTPUT_DIR [...]`: makes
    OUTPUT_DIR, loads the plugin into `namespace` (the test's globals(), where its proxies
    become names) and starts collecting messages. Returns (output dir, messages, check), where
    check(condition, what) asserts and prints 'name: what'.
    outdir_arg: where OUTPUT_DIR is in sys.argv (None: the test takes no output folder, and the
    output dir returned is None).
    brief: check prints `what` only up to its first ':' (the values after it go with a failed
    assertion only)."""
    outdir = output_dir(outdir_arg) if outdir_arg is not None else None
    load_plugin(namespace)
    messages = collect_messages()

    def check(condition, what):
        assert condition, what
        print(name + ': ' + (what.split(':')[0] if brief else what))

    return outdir, messages, check
