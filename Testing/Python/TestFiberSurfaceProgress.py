# SPDX-License-Identifier: BSD-3-Clause
"""Progress while a volume is set up for its first frame (issue 23 item 8), as ParaView's
progress bar gets it. The Fiber Surface representation reports progress with a text for each
pass over the data (the ranges, the joint histogram for the default polygon, packing the two
fields, macrocell ranges, speed bounds), in order, from 0 to 1; the session's progress
handler, between PrepareProgress and CleanupPendingProgress as the GUI's renders run, passes
them on (it drops events less than 10 ms apart, so it is checked to get some). A second frame
with nothing changed reports nothing; switching to the B-spline filter reports the macrocell
passes again. Builtin session, both backends.
Run as: pvpython TestFiberSurfaceProgress.py PLUGIN.so"""
import os
import sys

from paraview.simple import *
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import start_test, use_test_backend

_, _, check = start_test('TestFiberSurfaceProgress', globals(), outdir_arg=None)

session = servermanager.ActiveConnection.Session
handler = session.GetProgressHandler()
handler.SetProgressInterval(0.0)  # its minimum, 10 ms (the GUI's bar uses 0.5 s)
passed_on = []
handler.AddObserver('ProgressEvent',
                    lambda h, e: passed_on.append(h.GetLastProgressText() or ''))
received = []


def render_with_progress(view):
    """A render as the GUI's pqView::forceRender makes it: progress is on around it. The
    representation's own events, with a text from the plugin."""
    del received[:]
    del passed_on[:]
    session.PrepareProgress()
    Render(view)
    session.CleanupPendingProgress()
    return [text for text, _ in received]


volume = FiberTestVolume(Preset='Molecular Orbital', Dimensions=[96, 96, 96])
volume.UpdatePipeline()
view = CreateRenderView()
view.ViewSize = [200, 200]
display = Show(volume, view)
display.Representation = 'Fiber Surface'
use_test_backend(display)
representation = display.GetClientSideObject().GetActiveRepresentation()
representation.AddObserver(
    'ProgressEvent', lambda o, e: received.append((o.GetProgressText(), o.GetProgress()))
    if (o.GetProgressText() or '').startswith('Fiber Surface') else None)
texts = render_with_progress(view)
stages = ["the two fields' ranges", 'joint histogram for the default polygon',
          'packing the two fields', 'macrocell ranges', 'macrocell speed bounds', 'ready']
order = [next((i for i, text in enumerate(texts) if stage in text), None) for stage in stages]
check(None not in order and order == sorted(order),
      'the first frame reports each pass, in order: %s' % sorted(set(texts), key=texts.index))
fractions = [p for _, p in received]
check(all(0.0 <= p <= 1.0 for p in fractions) and fractions[-1] == 1.0,
      'progress runs from 0 to 1: %s' % ['%.2f' % p for p in fractions])
check(any(text.startswith('Fiber Surface') for text in passed_on),
      "ParaView's progress handler passes them on: %s" % passed_on)

texts = render_with_progress(view)
check(texts == [], 'a second frame with nothing changed reports nothing: %s' % texts)

display.FiberInterpolation = 'Cubic B-Spline'
texts = render_with_progress(view)
check(any('macrocell ranges' in t for t in texts) and not any('packing' in t for t in texts),
      'the B-spline switch reports the macrocell passes, not the packing: %s'
      % sorted(set(texts), key=texts.index))

for v in GetViews():
    Delete(v)
print('TestFiberSurfaceProgress: ok')
