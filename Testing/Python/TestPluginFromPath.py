# SPDX-License-Identifier: BSD-3-Clause
"""With PV_PLUGIN_PATH naming the plugin's folder (and no LoadPlugin call), ParaView loads
FiberSurfaces at start-up: its source, filters and representation are there.
Run as: PV_PLUGIN_PATH=<plugin folder> pvpython TestPluginFromPath.py"""
from paraview.simple import *

for name in ('FiberTestVolume', 'FiberJointHistogram', 'FiberMacrocellGrid'):
    assert name in globals(), name + ' missing: the plugin was not loaded from PV_PLUGIN_PATH'
volume = FiberTestVolume(Dimensions=[8, 8, 8])
volume.UpdatePipeline()
assert volume.GetDataInformation().GetNumberOfPoints() == 512
view = CreateRenderView()
display = Show(volume, view)
assert 'Fiber Surface' in display.Representation.Available, display.Representation.Available
Delete(view)
print('TestPluginFromPath: ok')
