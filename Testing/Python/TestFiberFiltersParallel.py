# SPDX-License-Identifier: BSD-3-Clause
"""Fiber Range Distance and Extract Fiber Surface under pvbatch, serial and on 2 MPI ranks:
the ranks normalise over the global ranges (one MAX reduction in every rank's execution) and
sum the measures (SUM), so the pieces give the serial volume's mesh, area and enclosed volume.
Fiber Joint Histogram, summed over the ranks (as the panel's histogram), counts every point
once: the serial volume's counts for the split image and for the volume as composite data
(Group Datasets over each rank's piece: blocks that share their border planes).

  pvbatch TestFiberFiltersParallel.py PLUGIN.so OUTDIR reference
      writes the serial measures to OUTDIR/serial.json
  mpirun -np 2 pvbatch TestFiberFiltersParallel.py PLUGIN.so OUTDIR compare
      computes them on the split volume and compares (triangles equal, measures to 1e-9)."""
import json
import os
import sys

from paraview.simple import *
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import VASE, start_test

mode = sys.argv[3]
outdir, _, _ = start_test('TestFiberFiltersParallel', globals())
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

RING = [1, 0.1, -0.3, 1, 0.2, -0.3, 1, 0.2, 0.3, 1, 0.1, 0.3]
volume = FiberTestVolume(Preset='Revolution', Dimensions=[40, 40, 40])
extract = ExtractFiberSurface(Input=volume, FiberArray1=['POINTS', 'f1'], FiberArray2=['POINTS', 'f2'],
                              FiberPolygons=VASE + RING)
distance = FiberRangeDistance(Input=volume, FiberArray1=['POINTS', 'f1'], FiberArray2=['POINTS', 'f2'],
                              FiberPolygons=VASE + RING)
mesh = servermanager.Fetch(extract)
field = mesh.GetFieldData()
measures = {
    'triangles': mesh.GetNumberOfCells(),
    'area': [field.GetArray('SurfaceArea').GetValue(p) for p in range(2)],
    'volume': [field.GetArray('EnclosedVolume').GetValue(p) for p in range(2)],
    'distance_range': list(distance.PointData['FiberDistance0'].GetRange()),
}


def histogram_counts(source):
    """Fiber Joint Histogram of f1, f2 over their global ranges, summed over the ranks."""
    ranges = [list(volume.PointData[name].GetRange()) for name in ('f1', 'f2')]
    histogram = FiberJointHistogram(Input=source, Array1=['POINTS', 'f1'], Array2=['POINTS', 'f2'],
                                    NumberOfBins=[32, 32], LogScale=0, UseCustomRanges=1,
                                    Range1=ranges[0], Range2=ranges[1])
    reduction = servermanager.filters.ReductionFilter(Input=histogram,
                                                      PostGatherHelperName='vtkImageMathematics')
    image = servermanager.Fetch(reduction)
    scalars = image.GetPointData().GetScalars()
    counts = [int(scalars.GetTuple1(i)) for i in range(scalars.GetNumberOfTuples())]
    Delete(reduction)
    Delete(histogram)
    return counts


group = GroupDatasets(Input=[volume])
histograms = {'image': histogram_counts(volume), 'group': histogram_counts(group)}
print('TestFiberFiltersParallel: %d rank(s): joint histograms count %s of %d points'
      % (ranks, dict((k, sum(v)) for k, v in histograms.items()), 40 ** 3))
for key, counts in histograms.items():
    assert sum(counts) == 40 ** 3, (key, sum(counts))
measures['histogram'] = histograms['image']
print('TestFiberFiltersParallel: %d rank(s): %s' % (ranks, dict((k, v) for k, v in measures.items()
                                                                   if k != 'histogram')))
path = os.path.join(outdir, 'serial.json')
if mode == 'reference':
    assert ranks == 1, ranks
    with open(path, 'w') as out:
        json.dump(measures, out)
else:
    assert ranks > 1, 'the compare mode runs on several ranks'
    with open(path) as source:
        serial = json.load(source)
    assert measures['triangles'] == serial['triangles'], (measures, serial)
    for key, counts in histograms.items():
        differ = sum(a != b for a, b in zip(counts, serial['histogram']))
        print('TestFiberFiltersParallel: joint histogram of the %s on %d ranks: %d bins differ '
              'from one process\'s' % (key, ranks, differ))
        assert differ == 0, (key, differ)
    for key in ('area', 'volume', 'distance_range'):
        for a, b in zip(measures[key], serial[key]):
            assert abs(a - b) <= 1e-9 * max(1.0, abs(b)), (key, measures, serial)
    print('TestFiberFiltersParallel: %d ranks give the serial mesh and measures' % ranks)
print('TestFiberFiltersParallel: ok')
