# SPDX-License-Identifier: BSD-3-Clause
"""Composite inputs to the 'Fiber Surface' representation and the filters (pvpython, builtin):
- Group Datasets of two image halves of the Revolution volume draws block by block the image
  of the whole volume (the same image, no seam at the blocks' shared plane), with the ranges
  and the default polygon of the whole volume;
- a vtkPartitionedDataSetCollection of the same halves (with a vtkPartitionedDataSet inside)
  draws the same image;
- a block that lacks the arrays is skipped with one warning that names it, and the other
  blocks are drawn;
- Fiber Joint Histogram makes one histogram over all blocks (the whole volume's counts);
  Fiber Macrocell Grid keeps the block structure.
Run as: pvpython TestFiberSurfaceComposite.py PLUGIN.so OUTPUT_DIR"""
import os
import sys

from paraview.simple import *
from paraview import servermanager
from vtkmodules.vtkCommonDataModel import (vtkImageData, vtkPartitionedDataSet,
                                           vtkPartitionedDataSetCollection)
import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import (VASE, THRESHOLD, image_error, pixels, place_camera, seam_pixels, start_test, style_view,
                         volume_mappers)

outdir, messages, check = start_test('TestFiberSurfaceComposite', globals())
import fibersurfaces

view = CreateRenderView()
style_view(view)


def shoot(display, name):
    display.FiberPolygons = VASE
    display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
    display.FiberSegmentSize = 0.2
    path = os.path.join(outdir, name + '.png')
    SaveScreenshot(path, view, ImageResolution=[300, 300])
    return path


def fiber(source):
    display = Show(source, view)
    check('Fiber Surface' in display.Representation.Available,
          '%s offers Fiber Surface' % source.GetXMLLabel())
    display.Representation = 'Fiber Surface'
    return display


# The whole volume: the reference image, ranges and default polygon.
volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
whole = fiber(volume)
Render(view)
place_camera(view)
whole_ranges = fibersurfaces.get_ranges(whole)
whole_default = fibersurfaces.get_default_polygon(whole)
reference = shoot(whole, 'whole')
Hide(volume, view)

# Two halves sharing the plane x = 0, grouped.
left = ExtractSubset(Input=volume, VOI=[0, 24, 0, 47, 0, 47])
right = ExtractSubset(Input=volume, VOI=[24, 47, 0, 47, 0, 47])
group = GroupDatasets(Input=[left, right])
messages.clear()
grouped = fiber(group)
Render(view)
check(fibersurfaces.get_ranges(grouped) == whole_ranges, 'the ranges are the whole volume\'s: %s'
      % (fibersurfaces.get_ranges(grouped),))
check(fibersurfaces.get_default_polygon(grouped) == whole_default,
      'the default polygon is placed on the histogram of all blocks')
mappers = [m.GetClassName() for m in volume_mappers(view)]
check(mappers == ['vtkFiberSurfaceBlockMapper'], 'drawn by the block mapper: %s' % mappers)
path = shoot(grouped, 'grouped')
error, seams = image_error(path, reference), seam_pixels(path, reference)
check(error <= THRESHOLD and seams <= 20,
      'two blocks drawn block by block give the whole image: error %g, %d seam pixels' % (error, seams))
check(not any('rror' in m for m in messages), 'no error: %s' % messages)
for backend in ('GPU', 'CPU'):
    grouped.FiberBackend = backend
    path = shoot(grouped, 'grouped-' + backend)
    error, seams = image_error(path, reference), seam_pixels(path, reference)
    check(error <= THRESHOLD and seams <= 20, 'block by block on the %s backend: error %g, %d seam '
          'pixels' % (backend, error, seams))
grouped.FiberBackend = 'Auto'

# A block without the arrays: skipped, named once. (A block that is not image data, such as
# polydata, makes ParaView offer its geometry representations instead; the C++ tests of the
# filters cover that case.)
bare = Wavelet(WholeExtent=[0, 4, 0, 4, 0, 4])  # RTData only: no f1/f2
mixed = GroupDatasets(Input=[left, right, bare])
Hide(group, view)
messages.clear()
shown = fiber(mixed)
shown.FiberArray1 = ['POINTS', 'f1']
shown.FiberArray2 = ['POINTS', 'f2']
path = shoot(shown, 'mixed')
Render(view)
skipped = [m for m in messages if 'is skipped' in m]
check(len(skipped) == 1, 'one warning for the skipped blocks: %s' % messages)
check("1 of 3 blocks is skipped: 'Wavelet1' (FiberArray1: the input has no point array named "
      "'f1' (its point arrays: 'RTData'))" in skipped[0], skipped[0])
error = image_error(path, reference)
check(error <= THRESHOLD, 'the image blocks are drawn as before: error %g' % error)
Hide(mixed, view)

# A vtkPartitionedDataSetCollection of the same halves (one vtkPartitionedDataSet each).
left.UpdatePipeline()
right.UpdatePipeline()
collection = vtkPartitionedDataSetCollection()
for index, half in enumerate((left, right)):
    image = vtkImageData()
    image.ShallowCopy(servermanager.Fetch(half))
    partitions = vtkPartitionedDataSet()
    partitions.SetPartition(0, image)
    collection.SetPartitionedDataSet(index, partitions)
producer = TrivialProducer()
producer.GetClientSideObject().SetOutput(collection)
producer.UpdatePipeline()
partitioned = fiber(producer)
path = shoot(partitioned, 'partitioned')
error, seams = image_error(path, reference), seam_pixels(path, reference)
check(error <= THRESHOLD and seams <= 20,
      'a partitioned dataset collection gives the same image: error %g, %d seam pixels' % (error, seams))
Hide(producer, view)

# The filters: one histogram over all blocks; macrocells block by block.
halves = GroupDatasets(Input=[ExtractSubset(Input=volume, VOI=[0, 23, 0, 47, 0, 47]),
                              ExtractSubset(Input=volume, VOI=[24, 47, 0, 47, 0, 47])])
histogram = FiberJointHistogram(Input=halves, NumberOfBins=[64, 64], LogScale=0)
whole_histogram = FiberJointHistogram(Input=volume, NumberOfBins=[64, 64], LogScale=0)
counts = [numpy.array(servermanager.Fetch(h).GetPointData().GetArray('Count'))
          for h in (histogram, whole_histogram)]
check(counts[0].sum() == 48 ** 3 and numpy.array_equal(counts[0], counts[1]),
      'one histogram over both blocks is the whole volume\'s (%d points)' % counts[0].sum())
messages.clear()
grid = servermanager.Fetch(FiberMacrocellGrid(Input=mixed, MacrocellSize=8))
check(grid.IsA('vtkMultiBlockDataSet') and grid.GetNumberOfBlocks() == 3,
      'Fiber Macrocell Grid keeps the block structure: %s of %d blocks'
      % (grid.GetClassName(), grid.GetNumberOfBlocks()))
check(grid.GetBlock(0).GetCellData().GetArray('MacrocellRange') is not None and
      grid.GetBlock(2) is None, 'grids for the image blocks, none for the skipped ones')
check(sum("Fiber Macrocell Grid: 1 of 3 blocks is skipped: 'Wavelet1'" in m for m in messages) == 1,
      'one warning for the skipped blocks: %s' % messages)

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceComposite: ok')
