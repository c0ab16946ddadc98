# SPDX-License-Identifier: BSD-3-Clause
"""The 'Fiber Surface' representation in client-server mode: this script starts a pvserver on
a free localhost port, connects pvpython to it, loads the plugin on both sides, renders the
Revolution vase and compares it with the builtin-mode baseline. The server renders (remote
rendering), so the client must never hold the volume: its copy of the representation's mapper
input stays empty.
With MPIEXEC, a rank count and the one-rank run's image, the server runs on that many MPI ranks
(issue 21): the volume is split over them, and the image must still be one server process's
(at most 0.01 % of the pixels off by more than 8 levels), with the Color By range over the
drawn surfaces gathered from every rank.
Run as: pvpython TestFiberSurfaceClientServer.py PVSERVER PLUGIN.so BASELINE.png OUTPUT_DIR
        [MPIEXEC RANKS ONE_RANK_IMAGE.png]"""
import os
import socket
import subprocess
import sys
import time

from paraview.simple import *
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import (VASE, THRESHOLD, fiber_mapper, image_error, load_plugin, off_pixels, output_dir,
                         place_camera, show_fiber_surface, style_view)

# Not start_test: pvserver comes first in argv, and the plugin loads after Connect, on both sides.
pvserver, baseline = sys.argv[1], sys.argv[3]
outdir = output_dir(4)
mpiexec = sys.argv[5] if len(sys.argv) > 7 else None
ranks = int(sys.argv[6]) if len(sys.argv) > 7 else 1
one_rank_image = sys.argv[7] if len(sys.argv) > 7 else None


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


port = free_port()
log_path = os.path.join(outdir, 'pvserver.log')
log = open(log_path, 'w')
command = [pvserver, '--force-offscreen-rendering', '--server-port=%d' % port]
if mpiexec:
    # --allow-run-as-root and --oversubscribe are Open MPI's: CI runs as root on 2 cores.
    command = [mpiexec, '--allow-run-as-root', '--oversubscribe', '-np', str(ranks)] + command
# pvpython is an MPI singleton itself: Open MPI's variables in its environment would make the
# server's mpiexec think it runs inside that job.
environment = {k: v for k, v in os.environ.items()
               if not k.startswith(('OMPI_', 'PMIX_', 'PRTE_', 'OPAL_'))}
server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=environment)
try:
    # Wait for the server to listen (it prints "Accepting connection(s)").
    deadline = time.time() + 60
    while time.time() < deadline and server.poll() is None:
        with open(log_path) as text:
            if 'Accepting connection' in text.read():
                break
        time.sleep(0.2)
    Connect('localhost', port)
    load_plugin(globals(), 2, remote=True)  # sys.argv[2], on the server and the client

    volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])
    view = CreateRenderView()
    style_view(view)
    view.RemoteRenderThreshold = 0  # render on the server whatever the data size
    display = show_fiber_surface(volume, view)
    display.FiberPolygons = VASE
    display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
    Render(view)
    place_camera(view)
    image = os.path.join(outdir, 'FiberClientServer.png')
    SaveScreenshot(image, view, ImageResolution=[300, 300])
    error = image_error(image, baseline)
    print('TestFiberSurfaceClientServer: server on port %d, %d rank(s), baseline error %g '
          '(threshold %g)' % (port, ranks, error, THRESHOLD))
    assert error <= THRESHOLD, error
    # Issue 21's scene of TestFiberSurfaceParallel: a vase, a ring and an open polyline with the
    # cubic B-spline (it reads two points past a piece's border), looking along the plane the
    # two ranks share (z index 23): 63 pixels off on 2 pvbatch ranks before ghost points.
    display.FiberPolygons = [0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7,
                             1, 0.1, -0.4, 1, 0.3, -0.4, 1, 0.3, 0.4, 1, 0.1, 0.4,
                             2, 0.9, -0.9, 2, 1.1, 0.0, 2, 0.9, 0.9]
    display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0, 0.9, 0.4, 0.2, 1.0, 0.3, 0.8, 0.3, 1.0]
    display.FiberPolygonClosed = [1, 1, 0]
    display.FiberInterpolation = 'Cubic B-Spline'
    plane = -1.0 + 2.0 * 23 / 47.0
    camera = (list(view.CameraPosition), list(view.CameraFocalPoint), list(view.CameraViewUp))
    view.CameraPosition, view.CameraFocalPoint = [-5.5, 0.3, plane], [0.0, 0.0, plane]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.UseFXAA = 0
    spline = os.path.join(outdir, 'FiberClientServerBSpline.png')
    SaveScreenshot(spline, view, ImageResolution=[300, 300])
    # The same volume as composite data (Group Datasets): on a server of N ranks its blocks
    # are the ranks' pieces, which must still be drawn, and binned, as the one volume.
    grouped = GroupDatasets(Input=[volume])
    shown_group = show_fiber_surface(grouped, view)
    for name in ('FiberPolygons', 'FiberPolygonColors', 'FiberPolygonClosed', 'FiberInterpolation'):
        shown_group.GetProperty(name).SetData(display.GetProperty(name).GetData())
    Hide(volume, view)
    group_spline = os.path.join(outdir, 'FiberClientServerGroupBSpline.png')
    SaveScreenshot(group_spline, view, ImageResolution=[300, 300])
    group_off = off_pixels(group_spline, spline)
    print('TestFiberSurfaceClientServer: Group Datasets on %d rank(s): %d pixels off by more than 8 '
          'levels against the volume itself' % (ranks, group_off))
    assert group_off <= 0.0001 * 300 * 300, group_off
    import fibersurfaces
    from vtkmodules.util import numpy_support
    group_count = numpy_support.vtk_to_numpy(
        fibersurfaces.joint_histogram(shown_group, 64).GetPointData().GetArray('Count')).sum()
    print('TestFiberSurfaceClientServer: the Group Datasets histogram counts %d of %d points'
          % (group_count, 48 ** 3))
    assert group_count == 48 ** 3, group_count
    Hide(grouped, view)
    Show(volume, view)
    display.FiberInterpolation = 'Linear'
    display.FiberPolygons = VASE
    display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
    display.FiberPolygonClosed = [1]
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = camera
    if ranks > 1:
        spline_off = off_pixels(
            spline, os.path.join(os.path.dirname(one_rank_image), 'FiberClientServerBSpline.png'))
        print('TestFiberSurfaceClientServer: cubic B-spline: %d pixels off by more than 8 levels '
              'against a one-rank server' % spline_off)
        assert spline_off <= 0.0001 * 300 * 300, spline_off
        # Split over the server's ranks: the pieces' points, summed by the data information,
        # count the shared border planes twice.
        summed = volume.GetDataInformation().GetNumberOfPoints()
        print('TestFiberSurfaceClientServer: the server\'s pieces hold %d points together (%d in '
              'the volume)' % (summed, 48 ** 3))
        assert summed > 48 ** 3, summed
        off = off_pixels(image, one_rank_image)
        print('TestFiberSurfaceClientServer: %d pixels off by more than 8 levels against a '
              'one-rank server' % off)
        assert off <= 0.0001 * 300 * 300, off
        # The server's pieces: the volume really is split (the data information sums them).
        import fibersurfaces
        ColorBy(display, ('POINTS', 'f2'))
        span = fibersurfaces.surface_color_range(display)
        print('TestFiberSurfaceClientServer: Color By f2 over the drawn surfaces, gathered from '
              '%d ranks: %s' % (ranks, span))
        assert span is not None and abs(span[0] + 0.7) < 0.02 and abs(span[1] - 0.7) < 0.02, span
        ColorBy(display, None)

    # The client's side of the representation: its fiber mapper got no volume.
    data = fiber_mapper(view).GetDataSetInput()
    held = data.GetNumberOfPoints() if data is not None else 0
    print('TestFiberSurfaceClientServer: the client holds %d of %d points' % (held, 48 ** 3))
    assert held == 0, held

    # An edit from the client reaches the server.
    moved = list(VASE)
    moved[10] += 0.1
    display.FiberPolygons = moved
    moved_image = os.path.join(outdir, 'FiberClientServerMoved.png')
    SaveScreenshot(moved_image, view, ImageResolution=[300, 300])
    moved_error = image_error(moved_image, baseline)
    print('TestFiberSurfaceClientServer: vertex moved by 0.1: error %g' % moved_error)
    assert moved_error > THRESHOLD, moved_error

    # The pvpython helpers against the server: the published polygon and ranges, and the
    # joint histogram chart rendered on the server, the same image as in builtin mode.
    import fibersurfaces
    display.FiberPolygons = VASE
    assert fibersurfaces.get_polygons(display)[0][0] == (VASE[1], VASE[2])
    assert fibersurfaces.get_ranges(display) is not None
    chart = fibersurfaces.save_histogram(display, os.path.join(outdir, 'FiberClientServerHistogram.png'))
    chart_error = image_error(chart, os.path.join(os.path.dirname(baseline), 'FiberSaveHistogram.png'))
    print('TestFiberSurfaceClientServer: save_histogram against the builtin baseline: error %g'
          % chart_error)
    assert chart_error <= THRESHOLD, chart_error

    for v in GetViews():
        Delete(v)
    print('TestFiberSurfaceClientServer: ok')
except BaseException:
    import traceback
    traceback.print_exc()  # the test fails: "ok" was not printed
finally:
    server.terminate()
    try:
        server.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.kill()
    log.close()
    # The session outlives Disconnect() while paraview.simple holds proxies, and pvpython's
    # shutdown would then write to the stopped server ("Broken pipe"): leave without it.
    sys.stdout.flush()
    os._exit(0)
