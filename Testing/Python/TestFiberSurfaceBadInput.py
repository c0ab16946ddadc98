# SPDX-License-Identifier: BSD-3-Clause
"""Bad and awkward input to the 'Fiber Surface' representation in pvpython (builtin session):
each case asserts the message ParaView shows (errors and warnings reach vtkOutputWindow) and
what is drawn (nothing, or the same surface as a clean equivalent input), never a crash.
Run as: pvpython TestFiberSurfaceBadInput.py PLUGIN.so OUTPUT_DIR"""
import math
import os
import sys

from paraview.simple import *
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData, vtkUnstructuredGrid
import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import THRESHOLD, image_error, place_camera, start_test, style_view, surface_pixels

# messages: everything vtkOutputWindow shows (what the GUI's output window and pvpython print).
outdir, messages, _ = start_test('TestFiberSurfaceBadInput', globals())

# The Revolution vase of Data/Revolution.fsp (value1 = radius, value2 = z).
VASE = [(0.25, -0.7), (0.6, -0.7), (0.8, 0.1), (0.35, 0.7)]
SIZE = 32


def said(fragment):
    return any(fragment in m for m in messages)


def triplets(polygons):
    flat = []
    for index, polygon in enumerate(polygons):
        for a, b in polygon:
            flat += [index, a, b]
    return flat


view = CreateRenderView()
style_view(view, 200)
shots = [0]


def shoot(name):
    shots[0] += 1
    path = os.path.join(outdir, '%02d-%s.png' % (shots[0], name))
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[200, 200])
    return path


def producer_of(data):
    """A pipeline source holding `data` (builtin session: the client's object is the server's)."""
    source = TrivialProducer()
    source.GetClientSideObject().SetOutput(data)
    source.UpdatePipeline()
    return source


def revolution_image(transform=None, types=('float32', 'float32')):
    """The Revolution fields (radius, z) on SIZE^3 over [-1, 1]^3, optionally transformed."""
    image = vtkImageData()
    image.SetDimensions(SIZE, SIZE, SIZE)
    h = 2.0 / (SIZE - 1)
    image.SetOrigin(-1, -1, -1)
    image.SetSpacing(h, h, h)
    z, y, x = numpy.meshgrid(*(numpy.linspace(-1, 1, SIZE),) * 3, indexing='ij')
    f1 = numpy.sqrt(x * x + y * y).ravel()
    f2 = z.ravel().copy()
    if transform:
        f1, f2 = transform(f1, f2)
    for name, values, kind in (('f1', f1, types[0]), ('f2', f2, types[1])):
        array = numpy_support.numpy_to_vtk(numpy.ascontiguousarray(values.astype(kind)), deep=1)
        array.SetName(name)
        image.GetPointData().AddArray(array)
    return image


def show_fiber(source, polygons=None, arrays=('f1', 'f2')):
    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    if arrays:
        display.FiberArray1 = ['POINTS', arrays[0]]
        display.FiberArray2 = ['POINTS', arrays[1]]
    if polygons is not None:
        display.FiberPolygons = triplets(polygons)
    return display


def case(title):
    messages.clear()
    print('TestFiberSurfaceBadInput: ' + title)


# Reference: the clean vase.
clean = producer_of(revolution_image())
display = show_fiber(clean, [VASE])
Render(view)
place_camera(view)
reference = shoot('reference')
assert surface_pixels(reference) > 2000, surface_pixels(reference)
assert not any('rror' in m for m in messages), messages

# -- polygons ------------------------------------------------------------------------------
case('clockwise and counter-clockwise vertex order: the same surface')
display.FiberPolygons = triplets([list(reversed(VASE))])
assert image_error(shoot('clockwise'), reference) <= THRESHOLD

case('repeated vertices are dropped: the same surface')
display.FiberPolygons = triplets([[VASE[0], VASE[0], VASE[1], VASE[2], VASE[2], VASE[3]]])
assert image_error(shoot('repeated'), reference) <= THRESHOLD

for count in (1, 2):
    case('a closed polygon with %d vertices: refused, nothing drawn' % count)
    display.FiberPolygons = triplets([VASE[:count]])
    assert surface_pixels(shoot('%d-vertices' % count)) == 0
    assert said('polygon 0 is ignored'), messages

case('zero area (all vertices on one line): refused, nothing drawn')
display.FiberPolygons = triplets([[(0.2, -0.5), (0.4, 0.0), (0.6, 0.5)]])
assert surface_pixels(shoot('zero-area')) == 0
assert said('zero area'), messages

case('self-intersecting bow tie: drawn with the even-odd rule, with a warning')
display.FiberPolygons = triplets([[(0.2, -0.6), (0.7, 0.6), (0.7, -0.6), (0.2, 0.6)]])
assert surface_pixels(shoot('bow-tie')) > 1000
assert said('intersects itself'), messages

case('vertices far outside the data range: no surface, no crash, a warning naming the ranges')
display.FiberPolygons = triplets([[(50, 50), (60, 50), (60, 60)]])
assert surface_pixels(shoot('far-outside')) == 0
assert said("polygon 0 lies entirely outside the fields' ranges (f1 in [0.0456198, 1.41421], f2 in [-1, 1])"), messages
case('a polygon enclosing the whole range: no surface, a warning')
display.FiberPolygons = triplets([[(-5, -5), (5, -5), (5, 5), (-5, 5)]])
assert surface_pixels(shoot('enclosing')) == 0
assert said("polygon 0 encloses the fields' whole ranges"), messages
case('vertices beyond what can be normalised (1e300): refused with a message')
display.FiberPolygons = triplets([[(0.2, -0.5), (1e300, -0.5), (0.5, 0.5)]])
assert surface_pixels(shoot('huge')) == 0
assert said('polygon 0 is ignored'), messages

case('10 000 vertices: drawn from the distance texture, with a warning')
circle = [(0.5 + 0.3 * math.cos(2 * math.pi * k / 10000), 0.3 * math.sin(2 * math.pi * k / 10000))
          for k in range(10000)]
display.FiberPolygons = triplets([circle])
assert surface_pixels(shoot('10000-vertices')) > 1000
assert said('Polygon 0 has 10000 vertices, more than the exact-distance budget has left'), messages

case('six polygons, more than the four drawn: a warning naming the ones left out')
rings = [[(0.1 + 0.12 * p, -0.8), (0.16 + 0.12 * p, -0.8), (0.16 + 0.12 * p, 0.8), (0.1 + 0.12 * p, 0.8)]
         for p in range(6)]
display.FiberPolygons = triplets(rings)
assert surface_pixels(shoot('six-polygons')) > 1000
assert said('polygons 4 to 5 are not drawn'), messages

case('polygon indices that go down: refused')
display.FiberPolygons = [1, 0.2, 0.1, 0, 0.3, 0.2, 0, 0.4, 0.3]
assert surface_pixels(shoot('bad-indices')) == 0
assert said('smaller than the index'), messages

case('a list that is not triplets: refused with its own message')
display.FiberPolygons = [0, 0.2, 0.1, 0, 0.3]
assert surface_pixels(shoot('not-triplets')) == 0
assert said('FiberPolygons holds 5 numbers, which are not (polygon index, value1, value2) triplets'), messages

case('an index that is not a whole number: refused with its own message')
display.FiberPolygons = [0.5, 0.2, 0.1, 0.5, 0.3, 0.2, 0.5, 0.4, 0.3]
assert surface_pixels(shoot('half-index')) == 0
assert said('has polygon index 0.5; an index is a whole number'), messages

display.FiberPolygons = triplets([VASE])
case('colours that are not RGBA: a warning, default colours')
display.FiberPolygonColors = [0.9, 0.2, 0.2]
shoot('rgb')
assert said('FiberPolygonColors holds 3 numbers, not RGBA'), messages
display.FiberPolygonColors = []

for size, used in ((0, 0.001), (-1, 0.001), (1e-4, 0.001), (1000, 64)):
    case('FiberSegmentSize %g: clamped to %g, with a warning that says so' % (size, used))
    display.FiberSegmentSize = size
    assert said('FiberSegmentSize %g is outside [0.001, 64] voxels: the segment is clamped to %g'
                % (size, used)), messages
display.FiberSegmentSize = 0.25
domain = display.GetProperty('FiberSegmentSize').SMProperty.GetDomain('range')
assert (domain.GetMinimum(0), domain.GetMaximum(0)) == (0.001, 64.0), 'the XML domain is the clamp'

assert image_error(shoot('back'), reference) <= THRESHOLD
Hide(clean, view)

# -- arrays and values -------------------------------------------------------------------------
def fresh(title, image, polygons=(VASE,), arrays=('f1', 'f2')):
    case(title)
    source = producer_of(image)
    shown = show_fiber(source, list(polygons), arrays)
    return source, shown, shoot(title.split(':')[0].replace(' ', '-'))


for types in (('float64', 'float64'), ('int32', 'int32'), ('uint8', 'uint8')):
    scale = {'float64': 1.0, 'int32': 1000.0, 'uint8': 100.0}[types[0]]
    offset = {'float64': 0.0, 'int32': 0.0, 'uint8': 127.0}[types[0]]  # z: 27 .. 227
    image = revolution_image(lambda a, b: (a * scale, b * scale + offset), types)
    polygon = [(a * scale, b * scale + offset) for a, b in VASE]
    source, shown, png = fresh('%s arrays: the same surface as float' % types[0], image, [polygon])
    error = image_error(png, reference)
    print('  image error against float: %g' % error)
    # uint8 rounds the fields to 1/100 of a unit (1/6 voxel): allow that much change.
    assert error <= (THRESHOLD if types[0] != 'uint8' else 10 * THRESHOLD), error
    assert not any('rror' in m for m in messages), messages
    Hide(source, view)
    Delete(source)


def with_nan(a, b):
    a = a.copy()
    a[: a.size // 4] = numpy.nan  # the bottom quarter of the volume: no data
    a[a.size // 4] = numpy.inf
    a[a.size // 4 + 1] = -numpy.inf
    return a, b


source, shown, png = fresh('NaN and infinite values: no data there, surface elsewhere',
                           revolution_image(with_nan))
assert 1000 < surface_pixels(png) < surface_pixels(reference), surface_pixels(png)
assert said('NaN or infinite values'), messages
Hide(source, view)

source, shown, png = fresh('one constant field: widened range, a warning, no crash',
                           revolution_image(lambda a, b: (numpy.full_like(a, 0.5), b)))
assert said('constant'), messages
Hide(source, view)

source, shown, png = fresh('both fields constant: a warning, nothing drawn',
                           revolution_image(lambda a, b: (numpy.full_like(a, 0.5), numpy.full_like(b, 2.0))))
assert said('constant'), messages
assert surface_pixels(png) == 0
Hide(source, view)

image = revolution_image()
vectors = numpy_support.numpy_to_vtk(numpy.zeros((SIZE ** 3, 3), dtype='float32'), deep=1)
vectors.SetName('velocity')
image.GetPointData().AddArray(vectors)
source, shown, png = fresh('a 3-component array: refused', image, arrays=('velocity', 'f2'))
assert said("'velocity' has 3 components"), messages
assert surface_pixels(png) == 0
import fibersurfaces
drawn = fibersurfaces.get_arrays(shown)
assert drawn == ('', ''), ('get_arrays reports nothing drawn', drawn)
Hide(source, view)

source, shown, png = fresh('an array that does not exist: refused', revolution_image(),
                           arrays=('nope', 'f2'))
assert said("no point array named 'nope'"), messages
assert surface_pixels(png) == 0
Hide(source, view)

# Point arrays whose length is not the number of points (a broken reader, a hand-made image):
# refused with the lengths before anything reads them (the representation used to read past
# the end and crash in the default polygon's histogram).
for title, length in (('short', 1000), ('long', 2 * SIZE ** 3), ('empty', 0)):
    image = revolution_image()
    bad = numpy_support.numpy_to_vtk(numpy.linspace(0.0, 1.0, length).astype('float32'), deep=1)
    bad.SetName('f1')
    image.GetPointData().RemoveArray('f1')
    image.GetPointData().AddArray(bad)
    source, shown, png = fresh('a %s f1 array (%d values): refused' % (title, length), image)
    assert said("point array 'f1' holds %d values but the dataset has %d points" % (length, SIZE ** 3)), messages
    assert surface_pixels(png) == 0
    Hide(source, view)
    Delete(source)

huge = vtkImageData()
huge.SetDimensions(2048, 2048, 2048)  # 8.6e9 points: more than a 32-bit count holds
for name in ('f1', 'f2'):
    array = numpy_support.numpy_to_vtk(numpy.arange(8, dtype='float32'), deep=1)
    array.SetName(name)
    huge.GetPointData().AddArray(array)
source, shown, png = fresh('2048^3 points with 8-value arrays: refused, no crash', huge)
assert said("point array 'f1' holds 8 values but the dataset has 8589934592 points"), messages
assert surface_pixels(png) == 0
Hide(source, view)
Delete(source)

one = vtkImageData()
one.SetDimensions(8, 8, 8)
only = numpy_support.numpy_to_vtk(numpy.arange(512, dtype='float32'), deep=1)
only.SetName('only')
one.GetPointData().AddArray(only)
source, shown, png = fresh('one point array: both fields use it, with a warning', one, arrays=None)
assert said("FiberArray1 and FiberArray2 both use 'only'"), messages
Hide(source, view)

none = vtkImageData()
none.SetDimensions(8, 8, 8)
source, shown, png = fresh('no point arrays: refused', none, arrays=None)
assert said('the input has no point arrays at all'), messages
assert surface_pixels(png) == 0
Hide(source, view)

cells = vtkImageData()
cells.SetDimensions(8, 8, 8)
for name in ('c1', 'c2'):
    array = numpy_support.numpy_to_vtk(numpy.arange(343, dtype='float32'), deep=1)
    array.SetName(name)
    cells.GetCellData().AddArray(array)
case('cell data only: refused, pointing at Cell Data to Point Data')
source = producer_of(cells)
shown = Show(source, view)
shown.Representation = 'Fiber Surface'
shown.FiberArray1 = ['CELLS', 'c1']
shown.FiberArray2 = ['CELLS', 'c2']
assert surface_pixels(shoot('cells')) == 0
shoot('cells-again')
assert said('Cell Data to Point Data'), messages
cell_errors = [m for m in messages if "'c1' is a cell array, not a point array" in m]
assert len(cell_errors) == 1, ('reported once per change', messages)
Hide(source, view)

for kind, data in (('polydata', vtkPolyData()), ('unstructured grid', vtkUnstructuredGrid())):
    case('%s is not offered the representation' % kind)
    source = producer_of(data)
    shown = Show(source, view)
    assert 'Fiber Surface' not in shown.Representation.Available, shown.Representation.Available
    Hide(source, view)

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceBadInput: ok')
