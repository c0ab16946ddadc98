# SPDX-License-Identifier: BSD-3-Clause
"""pvpython helpers for the FiberSurfaces plugin's 'Fiber Surface' representation.

Shipped inside FiberSurfaces.so: after LoadPlugin(...), `import fibersurfaces`.

    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    fibersurfaces.set_polygons(display, [[(0.25, -0.7), (0.6, -0.7), (0.8, 0.1)]],
                               colors=[(0.25, 0.55, 0.9)], closed=[True])

Polygons are lists of (value1, value2) vertices in data units of FiberArray1/FiberArray2.
What a polygon list means, and what is refused, is decided by the representation's polygon
codec (vtkFiberPolygonSet::SetFromProperties, the one the GUI panel uses too); this module
only turns Python lists into the three flat properties and raises what the codec reports.
"""


def _as_vertex(vertex, polygon, index):
    try:
        a, b = vertex
        return float(a), float(b)
    except (TypeError, ValueError):
        raise ValueError('polygon %d, vertex %d: expected a (value1, value2) pair, got %r'
                         % (polygon, index, vertex)) from None


def _as_rgba(color, polygon):
    try:
        rgba = [float(c) for c in color]
    except (TypeError, ValueError):
        raise ValueError('colour %d: expected (r, g, b[, a]), got %r' % (polygon, color)) from None
    if len(rgba) == 3:
        rgba.append(1.0)
    if len(rgba) != 4:
        raise ValueError('colour %d: expected (r, g, b[, a]), got %r' % (polygon, color))
    return rgba


def polygon_problems(display):
    """What the representation's polygon codec says about the display's three polygon
    properties as they are set now: a list of sentences (empty when every polygon is usable)."""
    display.SMProxy.UpdatePropertyInformation()
    text = display.GetProperty('FiberPolygonsProblems').GetData()
    return [line for line in (text or '').split('\n') if line]


def set_polygons(display, polygons, colors=None, closed=None):
    """Sets FiberPolygons (and FiberPolygonColors / FiberPolygonClosed when given).

    colors: one (r, g, b) or (r, g, b, a) per polygon, components in [0, 1] (a < 1: translucent).
    closed: one bool per polygon (False: an open polyline).
    Raises ValueError, leaving the display as it was, when the representation's codec refuses
    the list or finds a polygon that cannot give a surface (too few vertices, zero area) or
    lists that do not match."""
    flat = []
    polygons = list(polygons)
    for p, polygon in enumerate(polygons):
        for i, (a, b) in enumerate(_as_vertex(v, p, i) for i, v in enumerate(polygon)):
            flat += [p, a, b]
    rgba = None
    if colors is not None:
        rgba = [c for p, color in enumerate(colors) for c in _as_rgba(color, p)]
    flags = None
    if closed is not None:
        flags = [1 if c else 0 for c in closed]
    before = (list(display.FiberPolygons), list(display.FiberPolygonColors),
              list(display.FiberPolygonClosed))
    display.FiberPolygons = flat
    if rgba is not None:
        display.FiberPolygonColors = rgba
    if flags is not None:
        display.FiberPolygonClosed = flags
    given = ['FiberPolygons', 'polygon ']
    if rgba is not None:
        given.append('FiberPolygonColors')
    if flags is not None:
        given.append('FiberPolygonClosed')
    problems = [line for line in polygon_problems(display) if line.startswith(tuple(given))]
    if problems:
        display.FiberPolygons, display.FiberPolygonColors, display.FiberPolygonClosed = before
        raise ValueError(' '.join(problems))


def _information(display, name):
    """An information property of what the display draws, read where the data is: through a
    data-server proxy (FiberSurfacePublished), since the display's own information
    properties are read from the client's object, which in client-server mode has no data."""
    from paraview import servermanager
    published = servermanager.misc.FiberSurfacePublished(Representation=display)
    published.UpdatePropertyInformation()
    return published.GetProperty(name).GetData()


def get_default_polygon(display):
    """The polygon the representation draws while FiberPolygons is empty (a box around the
    densest region of the joint histogram, placed at the last data update), as a list of
    (value1, value2) vertices; [] before the display has data."""
    flat = list(_information(display, 'FiberDefaultPolygon'))
    vertices = [(flat[i + 1], flat[i + 2]) for i in range(0, len(flat) - 2, 3)]
    if not vertices or any(v != v for vertex in vertices for v in vertex):  # NaN: no data yet
        return []
    return vertices


def get_ranges(display):
    """The finite ranges of the two fields drawn, over the whole dataset (all blocks and
    ranks): ((min1, max1), (min2, max2)), or None before the display has data."""
    r = list(_information(display, 'FiberRanges'))
    if any(v != v for v in r):
        return None
    return (r[0], r[1]), (r[2], r[3])


def get_no_data_counts(display):
    """The points without data (NaN or infinite values) of the two fields drawn, over the
    whole dataset, each point counted once however the volume is split over ranks:
    (count1, count2)."""
    c = list(_information(display, 'FiberNoDataCounts'))
    return int(c[0]), int(c[1])


def get_arrays(display):
    """The two point arrays drawn: FiberArray1/FiberArray2, or the ones the representation
    chose for them."""
    return _information(display, 'FiberArray1Drawn'), _information(display, 'FiberArray2Drawn')


def get_polygons(display):
    """The polygons the display draws, as a list of [(value1, value2), ...] lists: those of
    FiberPolygons, or the default polygon while FiberPolygons is empty."""
    flat = list(display.FiberPolygons)
    if not flat:
        default = get_default_polygon(display)
        return [default] if default else []
    # As the codec reads the list: a new polygon where the index changes (gaps make none).
    polygons, previous = [], None
    for i in range(0, len(flat) - 2, 3):
        if flat[i] != previous:
            polygons.append([])
            previous = flat[i]
        polygons[-1].append((flat[i + 1], flat[i + 2]))
    return polygons


def box_around(display, centre, half_widths=None):
    """A box polygon (four counter-clockwise vertices, data units) centred on
    `centre` = (value1, value2), reaching half_widths = (w1, w2) to each side; without
    half_widths, 10 % of each field's range (FiberRanges). Pass it to set_polygons."""
    (c1, c2) = (float(centre[0]), float(centre[1]))
    if half_widths is None:
        ranges = get_ranges(display)
        if ranges is None:
            raise ValueError('the display has no data yet (Render first), so its ranges are '
                             'unknown: give half_widths')
        half_widths = (0.1 * (ranges[0][1] - ranges[0][0]), 0.1 * (ranges[1][1] - ranges[1][0]))
    w1, w2 = abs(float(half_widths[0])), abs(float(half_widths[1]))
    if not (w1 > 0 and w2 > 0):
        raise ValueError('half_widths must be positive, not %r' % (half_widths,))
    return [(c1 - w1, c2 - w2), (c1 + w1, c2 - w2), (c1 + w1, c2 + w2), (c1 - w1, c2 + w2)]


def _convex_hull(points):
    """Counter-clockwise convex hull (Andrew's monotone chain) of (x, y) points."""
    points = sorted(set(points))
    if len(points) < 3:
        return points

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in points:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(points):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _histogram_proxies(display, bins):
    """Fiber Joint Histogram of the display's drawn arrays over its global ranges, summed over
    the ranks (as the panel's histogram): the proxies, for Fetch."""
    from paraview import servermanager
    arrays = get_arrays(display)
    ranges = get_ranges(display)
    if ranges is None or not all(arrays):
        raise ValueError('the display draws nothing yet (Render it first, with usable arrays)')
    histogram = servermanager.filters.FiberJointHistogram(
        Input=display.Input,
        Array1=['POINTS', arrays[0]], Array2=['POINTS', arrays[1]], NumberOfBins=[bins, bins],
        LogScale=0, UseCustomRanges=1, Range1=list(ranges[0]), Range2=list(ranges[1]))
    reduction = servermanager.filters.ReductionFilter(
        Input=histogram, PostGatherHelperName='vtkImageMathematics')
    return histogram, reduction


def joint_histogram(display, bins=256):
    """The joint histogram of the display's two fields over their global ranges, on this
    (client) process: a vtkImageData of bins x bins points at the bin centres, with Count and
    LogCount and the field data FiberRange1/FiberRange2 (vtkFiberJointHistogram's layout)."""
    from paraview import servermanager
    from vtkmodules.vtkCommonDataModel import vtkImageData
    histogram, reduction = _histogram_proxies(display, bins)
    counts = vtkImageData()
    counts.DeepCopy(servermanager.Fetch(reduction))
    # The reduction keeps the counts only: rebuild LogCount and the ranges from the geometry.
    image = vtkImageData()
    image.CopyStructure(counts)
    count = counts.GetPointData().GetScalars()
    count.SetName('Count')
    image.GetPointData().AddArray(count)
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    import math
    log_count = vtkDoubleArray()
    log_count.SetName('LogCount')
    log_count.SetNumberOfTuples(count.GetNumberOfTuples())
    for i in range(count.GetNumberOfTuples()):
        log_count.SetValue(i, math.log10(1.0 + count.GetTuple1(i)))
    image.GetPointData().AddArray(log_count)
    origin, spacing = image.GetOrigin(), image.GetSpacing()
    for c, name in enumerate(('FiberRange1', 'FiberRange2')):
        r = vtkDoubleArray()
        r.SetName(name)
        r.InsertNextValue(origin[c] - 0.5 * spacing[c])
        r.InsertNextValue(origin[c] + (bins - 0.5) * spacing[c])
        image.GetFieldData().AddArray(r)
    return image


def polygon_from_histogram_region(display, range1, range2, min_count=1, bins=256):
    """A polygon (data units) around the part of the joint histogram inside the region
    range1 x range2 = (lo1, hi1) x (lo2, hi2) that holds data: the convex hull of the bins
    there with at least `min_count` samples. Pass it to set_polygons. Raises ValueError when
    no bin of the region holds that many."""
    from vtkmodules.util import numpy_support
    image = joint_histogram(display, bins)
    counts = numpy_support.vtk_to_numpy(image.GetPointData().GetArray('Count'))
    nx, ny, _ = image.GetDimensions()
    origin, spacing = image.GetOrigin(), image.GetSpacing()
    lo1, hi1 = sorted(float(v) for v in range1)
    lo2, hi2 = sorted(float(v) for v in range2)
    corners = []
    for j in range(ny):
        v2 = origin[1] + j * spacing[1]
        for i in range(nx):
            v1 = origin[0] + i * spacing[0]
            if counts[i + nx * j] >= min_count and lo1 <= v1 <= hi1 and lo2 <= v2 <= hi2:
                h1, h2 = 0.5 * spacing[0], 0.5 * spacing[1]
                corners += [(v1 - h1, v2 - h2), (v1 + h1, v2 - h2), (v1 + h1, v2 + h2),
                            (v1 - h1, v2 + h2)]
    if not corners:
        raise ValueError('no bin of [%g, %g] x [%g, %g] holds %d samples'
                         % (lo1, hi1, lo2, hi2, min_count))
    # Clipped to the region: the hull of the bins' corners may reach half a bin beyond it.
    return [(min(max(a, lo1), hi1), min(max(b, lo2), hi2)) for a, b in _convex_hull(corners)]


def save_histogram(display, path, size=(400, 400), bins=256):
    """Writes the joint histogram of the display's two fields, with the polygons it draws
    (its default polygon while FiberPolygons is empty), as the Fiber Polygons panel shows
    them: the editor's own chart (vtkFiberHistogramChart) and colours, rendered where the
    data is (the server) into a PNG at `path` on this machine."""
    from paraview import servermanager
    from vtkmodules.vtkIOImage import vtkPNGWriter
    histogram, reduction = _histogram_proxies(display, bins)
    flat = list(display.FiberPolygons)
    if not flat:
        flat = [c for v in get_default_polygon(display) for c in (0.0, v[0], v[1])]
    arrays = get_arrays(display)
    chart = servermanager.filters.FiberHistogramChartImage(
        Input=reduction, Size=[int(size[0]), int(size[1])], FieldName1=arrays[0],
        FieldName2=arrays[1], FiberPolygons=flat,
        FiberPolygonColors=list(display.FiberPolygonColors),
        FiberPolygonClosed=list(display.FiberPolygonClosed))
    image = servermanager.Fetch(chart)
    if image is None or image.GetNumberOfPoints() == 0:
        raise RuntimeError('the chart image is empty (see the output messages)')
    writer = vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(image)
    writer.Write()
    return path



def pair_sources(first, second, array1=None, array2=None):
    """Two sources on the same grid (two files, two time steps of one reader, two filters)
    paired for a Fiber Surface display: field 1 is `array1` of `first`, field 2 `array2` of
    `second` (default: the first point array of each). Returns (paired source, (name1, name2)),
    the names under which the pair holds the two arrays: Append Attributes, which makes the
    pair, renames an array of the second input that the first input has too to
    '<name>_input_1'. Use them as FiberArray1 and FiberArray2. Raises ValueError when an array
    is missing or the grids differ in size."""
    from paraview import simple
    names = []
    for source, wanted, which in ((first, array1, 'first'), (second, array2, 'second')):
        source.UpdatePipeline()
        keys = list(source.PointData.keys())
        if not keys:
            raise ValueError('the %s source has no point arrays' % which)
        if wanted is not None and wanted not in keys:
            raise ValueError('the %s source has no point array %r (its point arrays: %s)'
                             % (which, wanted, ', '.join(repr(k) for k in keys)))
        names.append((wanted if wanted is not None else keys[0], keys))
    points = [source.GetDataInformation().GetNumberOfPoints() for source in (first, second)]
    if points[0] != points[1]:
        raise ValueError('the two sources have %d and %d points: a pair needs the same grid'
                         % (points[0], points[1]))
    paired = simple.AppendAttributes(Input=[first, second])
    paired.UpdatePipeline()
    name2 = names[1][0] if names[1][0] not in names[0][1] else names[1][0] + '_input_1'
    if name2 not in paired.PointData.keys():
        raise ValueError('Append Attributes did not keep %r as %r (its arrays: %s)'
                         % (names[1][0], name2, ', '.join(paired.PointData.keys())))
    return paired, (names[0][0], name2)


def pair_files(path1, path2, array1=None, array2=None):
    """pair_sources of two files opened with ParaView's readers (e.g. two time steps saved
    apart): field 1 from `path1`, field 2 from `path2`."""
    from paraview import simple
    readers = []
    for path in (path1, path2):
        reader = simple.OpenDataFile(str(path))
        if reader is None:
            raise ValueError('ParaView cannot open %r' % str(path))
        readers.append(reader)
    return pair_sources(readers[0], readers[1], array1, array2)


def extract(display, compute_volumes=True):
    """An Extract Fiber Surface filter of what a Fiber Surface display draws: the same input,
    arrays and polygons (the default polygon while FiberPolygons is empty). Its output is the
    meshes, with PolygonId, normals and the fields, and SurfaceArea and EnclosedVolume per
    polygon as field data. Returns the filter proxy."""
    from paraview import servermanager, simple
    names = get_arrays(display)
    polygons = get_polygons(display)
    flat = [c for p, polygon in enumerate(polygons) for v in polygon for c in (p, v[0], v[1])]
    closed = list(display.FiberPolygonClosed) if display.FiberPolygons else [1]
    # As paraview.simple makes its filters (registered, so that the GUI's pipeline shows it):
    # the plugin's filters are in the namespace LoadPlugin was given, not in simple itself.
    make = simple._create_func('ExtractFiberSurface', servermanager.filters)
    return make(Input=display.Input, FiberArray1=['POINTS', names[0]],
                FiberArray2=['POINTS', names[1]], FiberPolygons=flat, FiberPolygonClosed=closed,
                ComputeVolumes=int(compute_volumes))


def surface_color_range(display):
    """The range (min, max) of the display's Color By array over the fiber surfaces it draws
    (every drawn polygon, closed or open, with a non-zero alpha), summed over the MPI ranks:
    the values at the vertices of the meshes Extract Fiber Surface makes of them. None when
    the display is not coloured by a point array or draws no surface. ParaView's own Color By
    (and Rescale to Data Range) uses the whole input's range; rescale_color_to_surfaces uses
    this one."""
    from paraview import servermanager
    name = display.ColorArrayName[1] if display.ColorArrayName else ''
    if not name or display.ColorArrayName[0] != 'POINTS':
        return None
    # A fresh gather: the display's cached represented-data information only follows data
    # updates, not polygon edits.
    info = servermanager.vtkPVRepresentedDataInformation()
    display.SMProxy.GatherInformation(info)
    array = info.GetArrayInformation(name, 0) if info.GetNumberOfPoints() > 0 else None
    if array is None:
        return None
    low, high = array.GetComponentRange(0)
    return (low, high) if low <= high else None


def rescale_color_to_surfaces(display):
    """Sets the display's colour map to surface_color_range(display) (what the GUI's Fiber
    Polygons panel does on its own while the map rescales automatically). Returns the range,
    or None (the map is left as it is) when there is none."""
    span = surface_color_range(display)
    if span is not None:
        low, high = span
        if high <= low:
            high = low + max(abs(low), 1.0) * 1e-6  # one value: a colour map needs a span
        display.LookupTable.RescaleTransferFunction(low, high)
    return span


def color_by(display, array):
    """Colours the display by the point array `array` over the range of its values on the
    drawn fiber surfaces (rescale_color_to_surfaces); ParaView's ColorBy would give the whole
    volume's range. Returns that range (None: ParaView's range was kept)."""
    from paraview import simple
    simple.ColorBy(display, ('POINTS', array))
    return rescale_color_to_surfaces(display)
