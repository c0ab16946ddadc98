# SPDX-License-Identifier: BSD-3-Clause
"""How far an image drawn on N MPI ranks is from one process's, for fiber surfaces and for
ParaView's own representations of the same data, with the view's FXAA off and on.

  pvpython fiber_ranks_agreement.py PLUGIN.so OUTDIR [DATA|- [MPIEXEC [RANKS ...]]]
      runs `pvbatch` on 1 rank and on each of RANKS (default 2 3) through MPIEXEC (default
      mpiexec), then prints a Markdown table of the pixels that differ from one process's image.
      DATA: ../shared/data; when it holds the Isabel pair, its scenes are drawn too.
  pvbatch fiber_ranks_agreement.py PLUGIN.so OUTDIR render DATA
      (what the driver runs on every rank count) draws the scenes into OUTDIR/rRANKS-*.png.
  FIBERSURFACES_TEST_BACKEND=gpu|cpu picks the fiber surfaces' backend, as in the tests
  (default: what FiberBackend Auto picks).

Why (issue 21): the fiber surfaces' translucent scenes with FXAA on keep a few pixels off by
more than 8 levels between 1 and N ranks. IceT, in ParaView 5.11, blends the ranks' colour
in 8 bits (vtkIceTCompositePass asks for float colour only for its value pass), while one
process blends a pixel's layers in float. Where layers from two ranks meet in one pixel, the
two differ by 1-3 levels; FXAA's edge thresholds turn a few of those into larger changes.
ParaView's own translucent representations meet the same compositing, and this table puts
them beside the fiber surfaces on the same volume, camera and size. Nothing is asserted: it
is a measurement (Benchmarks.RanksAgreementQuick checks that the table is printed)."""
import os
import shutil
import subprocess
import sys

# The tests' helpers (fibertesting: the display, the backend, the PNG reader), beside this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'Python'))

SIZE = [300, 300]
OFF_LEVELS = 8  # issue 21's measure: a pixel off by more than 8 levels in some channel
# The Revolution polygons of TestFiberSurfaceParallel: a translucent closed vase, an opaque
# ring and an open polyline.
REVOLUTION_POLYGONS = [0, 0.25, -0.7, 0, 0.6, -0.7, 0, 0.8, 0.1, 0, 0.35, 0.7,
                       1, 0.1, -0.4, 1, 0.3, -0.4, 1, 0.3, 0.4, 1, 0.1, 0.4,
                       2, 0.9, -0.9, 2, 1.1, 0.0, 2, 0.9, 0.9]
REVOLUTION_COLORS = [0.25, 0.55, 0.9, 0.5, 0.9, 0.4, 0.2, 1.0, 0.3, 0.8, 0.3, 1.0]
# (name, what the row says it is)
SCENES = [
    ('fiber-translucent', 'Fiber Surface: translucent vase, opaque ring, open polyline'),
    ('fiber-opaque', 'Fiber Surface: the same, all opaque'),
    ('contour-translucent', 'Contour of f1 (0.55, 0.9) and f2 (0.3), Surface, opacity 0.5'),
    ('contour-opaque', 'Contour: the same, opaque'),
    ('volume', 'Volume of f1, 1D transfer function, translucent'),
]
# With the Isabel pair (velocity magnitude at t30 and t31, 125 x 125 x 25 points, cut along y):
# TestFiberSurfaceParallel's two boxes, one translucent, and two translucent Contours.
ISABEL_SCENES = [
    ('isabel-fiber', 'Isabel, Fiber Surface: two boxes, one translucent'),
    ('isabel-contour', 'Isabel, Contour of t30 (8) and t31 (45), Surface, opacity 0.5'),
]


def isabel_files(data):
    if not data:
        return None
    files = [os.path.join(data, 'isabel_%d.vti' % step) for step in (30, 31)]
    return files if all(os.path.exists(f) for f in files) else None


def render(plugin, outdir, data):
    """Draws every scene with FXAA off and on into OUTDIR/rRANKS-SCENE-fxaaF.png."""
    from paraview.simple import (LoadPlugin, CreateRenderView, Show, Hide, Render, SaveScreenshot, Contour,
                                 ColorBy, GetOpacityTransferFunction, XMLImageDataReader, AppendAttributes)
    from paraview import servermanager
    from fibertesting import show_fiber_surface, use_test_backend
    LoadPlugin(plugin, ns=globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    volume = FiberTestVolume(Preset='Revolution', Dimensions=[48, 48, 48])  # noqa: F821 (the plugin's)
    view = CreateRenderView()
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]

    def shoot(tag, camera=([3.2, -4.0, 2.6], [0.0, 0.0, 0.0])):
        Render(view)
        view.CameraPosition, view.CameraFocalPoint = camera
        view.CameraViewUp = [0.0, 0.0, 1.0]
        view.CameraViewAngle = 30.0
        for fxaa in (0, 1):
            view.UseFXAA = fxaa
            # A frame first: ParaView's first frame after Show may come before the translucent
            # geometry is redistributed over the ranks for ordered compositing.
            Render(view)
            SaveScreenshot(os.path.join(outdir, 'r%d-%s-fxaa%d.png' % (ranks, tag, fxaa)), view,
                           ImageResolution=SIZE)
        view.UseFXAA = 0

    # The parallel test's display: the tests' material, step 0.2 voxel, macrocells of 2.
    fiber = show_fiber_surface(volume, view)
    fiber.FiberPolygons = REVOLUTION_POLYGONS
    fiber.FiberPolygonClosed = [1, 1, 0]
    fiber.FiberPolygonColors = REVOLUTION_COLORS
    shoot('fiber-translucent')
    fiber.FiberPolygonColors = [c if i % 4 != 3 else 1.0 for i, c in enumerate(REVOLUTION_COLORS)]
    shoot('fiber-opaque')
    Hide(volume, view)

    shells = []
    for array, value, color in (('f1', 0.55, [0.25, 0.55, 0.9]), ('f1', 0.9, [0.9, 0.4, 0.2]),
                                ('f2', 0.3, [0.3, 0.8, 0.3])):
        shell = Contour(Input=volume, ContourBy=['POINTS', array], Isosurfaces=[value])
        shown = Show(shell, view)
        ColorBy(shown, None)
        shown.DiffuseColor = color
        shown.Opacity = 0.5
        shells.append((shell, shown))
    shoot('contour-translucent')
    for _, shown in shells:
        shown.Opacity = 1.0
    shoot('contour-opaque')
    for shell, _ in shells:
        Hide(shell, view)

    stock = Show(volume, view)
    stock.Representation = 'Volume'
    ColorBy(stock, ('POINTS', 'f1'))
    GetOpacityTransferFunction('f1').Points = [0.03, 0.0, 0.5, 0.0, 0.5, 0.05, 0.5, 0.0, 0.9, 0.3, 0.5, 0.0,
                                              1.42, 0.6, 0.5, 0.0]
    shoot('volume')
    Hide(volume, view)
    drawn = len(SCENES)

    files = isabel_files(data)
    if files:
        pair = AppendAttributes(Input=[XMLImageDataReader(FileName=[f]) for f in files])
        arrays = [n for n in pair.PointData.keys() if n.startswith('velocityMag')][:2]
        camera = ([-150.0, -700.0, 450.0], [250.0, 250.0, 50.0])
        boxes = Show(pair, view)
        boxes.Representation = 'Fiber Surface'
        use_test_backend(boxes)
        boxes.FiberArray1 = ['POINTS', arrays[0]]
        boxes.FiberArray2 = ['POINTS', arrays[1]]
        boxes.FiberPolygons = [0, 6, 10, 0, 50, 54, 0, 45, 70, 0, 2, 20, 1, 10, 6, 1, 54, 50, 1, 70, 45, 1, 20, 2]
        boxes.FiberPolygonColors = [0.9, 0.35, 0.25, 1.0, 0.25, 0.5, 0.9, 0.5]
        shoot('isabel-fiber', camera)
        Hide(pair, view)
        for array, value, color in ((arrays[0], 8.0, [0.9, 0.35, 0.25]), (arrays[1], 45.0, [0.25, 0.5, 0.9])):
            shown = Show(Contour(Input=pair, ContourBy=['POINTS', array], Isosurfaces=[value]), view)
            ColorBy(shown, None)
            shown.DiffuseColor = color
            shown.Opacity = 0.5
        shoot('isabel-contour', camera)
        drawn += len(ISABEL_SCENES)
    print('fiber_ranks_agreement: drew %d scenes on %d rank(s)' % (drawn, ranks))


def compare(outdir, counts, scenes):
    import numpy
    from fibertesting import pixels
    print('Pixels of an image on N ranks against one process, %dx%d, the Revolution volume 48^3 cut into '
          'slabs along z, an oblique camera; "off" = more than %d levels in some channel; bound of issue 21: '
          '0.01 %% = %d pixels; fiber surfaces drawn by the %s backend\n'
          % (SIZE[0], SIZE[1], OFF_LEVELS, SIZE[0] * SIZE[1] // 10000,
             os.environ.get('FIBERSURFACES_TEST_BACKEND', '') or 'Auto'))
    print('| scene | ranks | FXAA | pixels drawn | pixels that differ | pixels off | off % of image | '
          'largest difference |')
    print('|---|---|---|---|---|---|---|---|')
    for tag, label in scenes:
        for ranks in counts:
            for fxaa in (0, 1):
                one = pixels(os.path.join(outdir, 'r1-%s-fxaa%d.png' % (tag, fxaa)))
                many = pixels(os.path.join(outdir, 'r%d-%s-fxaa%d.png' % (ranks, tag, fxaa)))
                difference = numpy.abs(one - many).max(axis=2)
                drawn = int((one != one[0, 0]).any(axis=2).sum())
                off = int((difference > OFF_LEVELS).sum())
                print('| %s | %d | %s | %d | %d | %d | %.4f | %d |'
                      % (label, ranks, 'on' if fxaa else 'off', drawn, int((difference > 0).sum()), off,
                         100.0 * off / difference.size, int(difference.max())))
    print('\nfiber_ranks_agreement: done')


def main():
    plugin, outdir = sys.argv[1], sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    if len(sys.argv) > 3 and sys.argv[3] == 'render':
        render(plugin, outdir, sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] != '-' else None)
        return
    data = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] != '-' else None
    mpiexec = sys.argv[4] if len(sys.argv) > 4 else (shutil.which('mpiexec') or 'mpiexec')
    counts = [int(n) for n in sys.argv[5:]] or [2, 3]
    pvbatch = shutil.which('pvbatch') or 'pvbatch'
    script = os.path.abspath(__file__)
    worker = [pvbatch, '--force-offscreen-rendering', script, plugin, outdir, 'render', data or '-']
    runs = [worker] + [[mpiexec, '--allow-run-as-root', '--oversubscribe', '-np', str(ranks)] + worker
                       for ranks in counts]
    # pvpython is itself an MPI process (a singleton): its children must not inherit its
    # Open MPI and PMIx settings, or mpiexec takes them for its own job's and fails.
    environment = {k: v for k, v in os.environ.items() if not k.startswith(('OMPI_', 'PMIX_', 'OPAL_'))}
    for command in runs:
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                                env=environment)
        if result.returncode != 0 or 'fiber_ranks_agreement: drew' not in result.stdout:
            sys.exit('fiber_ranks_agreement: %s failed:\n%s' % (' '.join(command), result.stdout[-4000:]))
    compare(outdir, counts, SCENES + (ISABEL_SCENES if isabel_files(data) else []))


if __name__ == '__main__':
    main()
