# SPDX-License-Identifier: BSD-3-Clause
"""Fiber Range Distance and Extract Fiber Surface under pvbatch, serial and on 2 MPI ranks:
the ranks normalise over the global ranges (one MAX reduction in every rank's execution) and
sum the measures (SUM), so the pieces give the serial volume's mesh, area and enclosed volume.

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
print('TestFiberFiltersParallel: %d rank(s): %s' % (ranks, measures))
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
    for key in ('area', 'volume', 'distance_range'):
        for a, b in zip(measures[key], serial[key]):
            assert abs(a - b) <= 1e-9 * max(1.0, abs(b)), (key, measures, serial)
    print('TestFiberFiltersParallel: %d ranks give the serial mesh and measures' % ranks)
print('TestFiberFiltersParallel: ok')
