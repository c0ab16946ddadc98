# SPDX-License-Identifier: BSD-3-Clause
"""The plugin loads in pvpython and its proxies work: Fiber Test Volume, Fiber Joint
Histogram, Fiber Macrocell Grid. Run as: pvpython TestPluginLoads.py PLUGIN.so"""
import sys

from paraview.simple import *

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())

volume = FiberTestVolume(Preset='Revolution', Dimensions=[17, 17, 9])
volume.UpdatePipeline()
info = volume.GetDataInformation()
assert info.GetExtent() == (0, 16, 0, 16, 0, 8), info.GetExtent()
f1 = volume.PointData['f1'].GetRange()
f2 = volume.PointData['f2'].GetRange()
# Revolution: f1 = sqrt(x^2 + y^2) over [-1, 1]^2, f2 = z over [-1, 1].
assert abs(f1[0]) < 1e-6 and abs(f1[1] - 2 ** 0.5) < 1e-6, f1
assert f2 == (-1.0, 1.0), f2

histogram = FiberJointHistogram(Input=volume, NumberOfBins=[8, 4])
histogram.Array1 = ['POINTS', 'f1']
histogram.Array2 = ['POINTS', 'f2']
histogram.UpdatePipeline()
assert histogram.GetDataInformation().GetExtent() == (0, 7, 0, 3, 0, 0)
assert sorted(histogram.PointData.keys()) == ['Count', 'LogCount'], histogram.PointData.keys()
total = servermanager.Fetch(histogram).GetPointData().GetArray('Count')
assert sum(total.GetValue(i) for i in range(total.GetNumberOfTuples())) == 17 * 17 * 9

grid = FiberMacrocellGrid(Input=volume, MacrocellSize=4)
grid.Array1 = ['POINTS', 'f1']
grid.Array2 = ['POINTS', 'f2']
grid.UpdatePipeline()
# 16 x 16 x 8 cells in blocks of 4: 4 x 4 x 2 macrocells (5 x 5 x 3 points).
assert grid.GetDataInformation().GetExtent() == (0, 4, 0, 4, 0, 2), grid.GetDataInformation().GetExtent()
ranges = grid.CellData['MacrocellRange']
assert ranges.GetNumberOfComponents() == 4
# Two macrocells along z cover z in [-1, 0] and [0, 1] (the shared point row in both):
# their Min2 are -1 and 0, their Max2 0 and 1.
assert ranges.GetRange(2) == (-1.0, 0.0), ranges.GetRange(2)
assert ranges.GetRange(3) == (0.0, 1.0), ranges.GetRange(3)

for proxy in (grid, histogram, volume):
    Delete(proxy)
print('TestPluginLoads: ok')
