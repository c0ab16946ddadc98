# SPDX-License-Identifier: BSD-3-Clause
"""pvpython helpers for the FiberSurfaces plugin's 'Fiber Surface' representation.

Shipped inside FiberSurfaces.so: after LoadPlugin(...), `import fibersurfaces`.

    display = Show(source, view)
    display.Representation = 'Fiber Surface'
    fibersurfaces.set_polygons(display, [[(0.25, -0.7), (0.6, -0.7), (0.8, 0.1)]],
                               colors=[(0.25, 0.55, 0.9)], closed=[True])

Polygons are lists of (value1, value2) vertices in data units of FiberArray1/FiberArray2.
"""


def _as_vertex(vertex, polygon, index):
    try:
        a, b = vertex
        return float(a), float(b)
    except (TypeError, ValueError):
        raise ValueError('polygon %d, vertex %d: expected a (value1, value2) pair, got %r'
                         % (polygon, index, vertex)) from None


def set_polygons(display, polygons, colors=None, closed=None):
    """Sets FiberPolygons (and FiberPolygonColors / FiberPolygonClosed when given).

    colors: one (r, g, b) or (r, g, b, a) per polygon, components in [0, 1] (a < 1: translucent).
    closed: one bool per polygon (False: an open polyline)."""
    flat = []
    polygons = list(polygons)
    for p, polygon in enumerate(polygons):
        vertices = [_as_vertex(v, p, i) for i, v in enumerate(polygon)]
        if len(vertices) < 2:
            raise ValueError('polygon %d has %d vertices; a polyline needs 2 and a closed '
                             'polygon 3' % (p, len(vertices)))
        for a, b in vertices:
            flat += [p, a, b]
    if colors is not None:
        colors = list(colors)
        if len(colors) != len(polygons):
            raise ValueError('%d colours for %d polygons' % (len(colors), len(polygons)))
        rgba = []
        for p, color in enumerate(colors):
            color = [float(c) for c in color]
            if len(color) == 3:
                color.append(1.0)
            if len(color) != 4 or not all(0.0 <= c <= 1.0 for c in color):
                raise ValueError('colour %d must be (r, g, b[, a]) in [0, 1], got %r' % (p, color))
            rgba += color
    if closed is not None:
        closed = [1 if c else 0 for c in closed]
        if len(closed) != len(polygons):
            raise ValueError('%d closed flags for %d polygons' % (len(closed), len(polygons)))
    display.FiberPolygons = flat
    if colors is not None:
        display.FiberPolygonColors = rgba
    if closed is not None:
        display.FiberPolygonClosed = closed


def get_polygons(display):
    """The display's polygons as a list of [(value1, value2), ...] lists."""
    flat = list(display.FiberPolygons)
    polygons = []
    for i in range(0, len(flat) - 2, 3):
        index = int(flat[i])
        while len(polygons) <= index:
            polygons.append([])
        polygons[index].append((flat[i + 1], flat[i + 2]))
    return polygons
