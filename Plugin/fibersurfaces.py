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
    display.SMProxy.UpdatePropertyInformation()
    return display.GetProperty(name).GetData()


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
