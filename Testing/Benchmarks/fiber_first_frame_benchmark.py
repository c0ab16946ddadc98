# SPDX-License-Identifier: BSD-3-Clause
"""The first frame of a large volume in a ParaView view: Show, the Fiber Surface
representation and the first render, with the data already in memory (the source executed and
its data information gathered, as after a reader's Apply); then the next frame, the switch to
the Cubic B-Spline filter, and the resident memory the display added. One run per size (the
first frame happens once); a measuring script: it asserts nothing.

  pvpython --force-offscreen-rendering fiber_first_frame_benchmark.py PLUGIN.so [N ...]

The Molecular Orbital test volume (float32 pair) at N^3 (default 128 256 512), 800x600."""
import os
import sys
import time

from paraview.simple import *

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'Python'))
from fibertesting import resident_mib  # noqa: E402 (after the path)

plugin = sys.argv[1]
sizes = [int(a) for a in sys.argv[2:]] or [128, 256, 512]
LoadPlugin(plugin, remote=False, ns=globals())


print('| volume | first frame s | next frame ms | B-spline switch s | memory added MiB | data MiB |')
print('|---|---|---|---|---|---|')
for n in sizes:
    source = FiberTestVolume(Preset='Molecular Orbital', Dimensions=[n, n, n])
    source.UpdatePipeline()
    source.GetDataInformation().GetNumberOfPoints()
    data_mib = source.GetDataInformation().GetMemorySize() / 1024.0
    view = CreateRenderView()
    view.ViewSize = [800, 600]
    before = resident_mib()
    start = time.perf_counter()
    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    Render(view)
    first = time.perf_counter() - start
    added = resident_mib() - before
    start = time.perf_counter()
    Render(view)
    following = 1e3 * (time.perf_counter() - start)
    display.FiberInterpolation = 'Cubic B-Spline'
    start = time.perf_counter()
    Render(view)
    switch = time.perf_counter() - start
    print('| Molecular Orbital %d^3 | %.2f | %.0f | %.2f | %.0f | %.0f |' % (n, first, following, switch, added, data_mib))
    Delete(display)
    Delete(view)
    Delete(source)
print('fiber_first_frame_benchmark: done')
