# SPDX-License-Identifier: BSD-3-Clause
"""The 'Fiber Surface' representation in client-server mode: this script starts a pvserver on
a free localhost port, connects pvpython to it, loads the plugin on both sides, renders the
Revolution vase and compares it with the builtin-mode baseline. The server renders (remote
rendering), so the client must never hold the volume: its copy of the representation's mapper
input stays empty.
Run as: pvpython TestFiberSurfaceClientServer.py PVSERVER PLUGIN.so BASELINE.png OUTPUT_DIR"""
import os
import socket
import subprocess
import sys
import time

from paraview.simple import *
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for fibertesting
from fibertesting import (VASE, THRESHOLD, fiber_mapper, image_error, load_plugin, output_dir, place_camera,
                         style_view, use_test_backend)

# Not start_test: pvserver comes first in argv, and the plugin loads after Connect, on both sides.
pvserver, baseline = sys.argv[1], sys.argv[3]
outdir = output_dir(4)


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


port = free_port()
log_path = os.path.join(outdir, 'pvserver.log')
log = open(log_path, 'w')
server = subprocess.Popen([pvserver, '--force-offscreen-rendering', '--server-port=%d' % port],
                          stdout=log, stderr=subprocess.STDOUT)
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
    display = Show(volume, view)
    display.Representation = 'Fiber Surface'
    use_test_backend(display)
    display.Ambient = 0.25
    display.Diffuse = 0.75
    display.Specular = 0.25
    display.SpecularPower = 24.0
    display.FiberPolygons = VASE
    display.FiberPolygonColors = [0.25, 0.55, 0.9, 1.0]
    display.FiberSegmentSize = 0.2
    display.FiberMacrocellSize = 2
    Render(view)
    place_camera(view)
    image = os.path.join(outdir, 'FiberClientServer.png')
    SaveScreenshot(image, view, ImageResolution=[300, 300])
    error = image_error(image, baseline)
    print('TestFiberSurfaceClientServer: server on port %d, baseline error %g (threshold %g)'
          % (port, error, THRESHOLD))
    assert error <= THRESHOLD, error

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
