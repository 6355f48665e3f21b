"""A flat plank's outline as every workshop output draws it: the closed outline of a development
simplified to OUTLINE_TOLERANCE (the end cuts' corners and the extremes kept exactly), its
centreline and ruling marks, polygons clipped across the plank, and positions along it. The
foundation the panels' layout, the gridshell's laths, the nesting and the workshop files build on.

Headless:
    from freecad.geodesic_patterns.compute import outlines
    ring = outlines.flat_outline(flat, outlines.OUTLINE_TOLERANCE)   # N x 2, mm
    outlines.polygon_area(ring)
"""

import numpy as np

# mm: the workshop outputs (drawings, nesting, DXF, schedule, the flat layout) draw a plank's
# outline and centreline simplified to this: every point left out lies within it of what is drawn
# (half the 0.1 mm the drawings and the schedule print; a plank's overall length and width and its
# end cuts' corners are kept exactly), so that what is drawn no longer grows with the mesh
OUTLINE_TOLERANCE = 0.05


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def clip(poly, x, keep_above):
    """Sutherland-Hodgman against the half-plane X >= x (or X <= x)."""
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        ina = a[0] >= x if keep_above else a[0] <= x
        inb = b[0] >= x if keep_above else b[0] <= x
        if ina:
            out.append(a)
        if ina != inb:
            t = (x - a[0]) / (b[0] - a[0])
            out.append(a + t * (b - a))
    return np.asarray(out)


def clip_segment(a, b, x0, x1):
    """The part of segment a-b with x0 <= X <= x1, or None."""
    (ax, _), (bx, _) = a, b
    if max(ax, bx) < x0 or min(ax, bx) > x1:
        return None
    ts = [0.0, 1.0]
    if bx != ax:
        for x in (x0, x1):
            t = (x - ax) / (bx - ax)
            if 0 < t < 1:
                ts.append(t)
    ts = sorted(ts)
    pts = [a + t * (b - a) for t in ts]
    inside = [p for p in pts if x0 - 1e-9 <= p[0] <= x1 + 1e-9]
    return (inside[0], inside[-1]) if len(inside) >= 2 else None


def simplified(points, tolerance, keep=()):
    """Indices of the points of the open polyline ``points`` (N x d) that Douglas-Peucker keeps at
    ``tolerance``: its ends, the indices in ``keep`` and enough others that every point left out
    lies within ``tolerance`` of the polyline through those kept (measured to its segments, so a
    point where the line turns back is kept). Ascending."""
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    if n <= 2:
        return np.arange(n)
    kept = np.zeros(n, dtype=bool)
    kept[[0, n - 1]] = True
    kept[[k for k in keep if 0 <= k < n]] = True
    fixed = np.flatnonzero(kept)
    stack = list(zip(fixed[:-1], fixed[1:]))
    while stack:  # each split keeps one more point: at most n rounds
        i, j = stack.pop()
        if j - i < 2:
            continue
        a, ab, p = pts[i], pts[j] - pts[i], pts[i + 1 : j]
        t = np.clip((p - a) @ ab / max(float(ab @ ab), 1e-300), 0.0, 1.0)
        d = np.linalg.norm(a + t[:, None] * ab - p, axis=1)
        k = int(np.argmax(d))
        if d[k] > tolerance:
            m = i + 1 + k
            kept[m] = True
            stack += [(i, m), (m, j)]
    return np.flatnonzero(kept)


def flat_outline(flat, tolerance=None):
    """The closed outline of a flat plank (a geopat.FlatPanel): its left edge, then its right edge
    backwards (N x 2), without repeated points (a plank cut to a point at an oblique border has
    its left and right ends meet there), simplified to ``tolerance`` (mm; None: 1e-9 of its size,
    which leaves out only the points on the straight line through their neighbours, such as the
    stations a border cut puts along the long edges). The end cuts' corners and the points where
    the outline reaches its extremes in X and Y are always kept: the drawings dimension them, and
    a plank's overall length and width are the same at every tolerance. Every point left out lies
    within the tolerance of the outline. Kept for the last planks asked (a plank never changes)."""
    key = (id(flat), tolerance)
    if key in _OUTLINES and _OUTLINES[key][0] is flat:
        return _OUTLINES[key][1]
    out = _flat_outline(flat, tolerance)
    out.flags.writeable = False  # shared by every caller
    _OUTLINES[key] = (flat, out)  # the plank held, so that its id names no other
    while len(_OUTLINES) > _OUTLINES_KEPT:
        _OUTLINES.pop(next(iter(_OUTLINES)))
    return out


_OUTLINES, _OUTLINES_KEPT = {}, 2048


def _flat_outline(flat, tolerance):
    left, right = np.asarray(flat.left), np.asarray(flat.right)
    ring = np.vstack([left, right[::-1]])
    (sl, sr), (el, er) = flat.end_corners
    n = len(left)
    exact = 1e-9 * (1.0 + np.abs(ring).max())
    tol = exact if tolerance is None else max(float(tolerance), exact)
    # repeated points go (each stands for the run it starts; the closing point is the first)
    new = np.concatenate([[True], np.linalg.norm(np.diff(ring, axis=0), axis=1) > exact])
    index = np.cumsum(new) - 1
    ring = ring[new]
    if len(ring) > 1 and np.linalg.norm(ring[-1] - ring[0]) <= exact:
        index[index == len(ring) - 1] = 0
        ring = ring[:-1]
    corners = {int(index[i]) for i in (sl, el, n + len(right) - 1 - sr, n + len(right) - 1 - er)}
    corners |= {int(f(ring[:, c])) for f in (np.argmin, np.argmax) for c in (0, 1)}
    loop = np.vstack([ring, ring[:1]])  # closed, simplified between the corners
    return ring[simplified(loop, tol, sorted(corners))[:-1]]


def shop_centreline(flat):
    """A flat plank's centreline (N x 2) as the workshop outputs draw it: simplified to
    OUTLINE_TOLERANCE."""
    centre = np.asarray(flat.centre)
    return centre[simplified(centre, OUTLINE_TOLERANCE)]


def drawn_rulings(flat):
    """Indices of the rulings of a flat plank that the workshop outputs draw: the first and the last,
    and in between one each half of its smallest width along it (rulings of no length left out), so
    that a drawing carries the same marks whatever the mesh the plank was made on."""
    left, right = np.asarray(flat.left), np.asarray(flat.right)
    ok = np.flatnonzero(np.linalg.norm(left - right, axis=1) > 1e-9)
    if len(ok) <= 2:
        return ok
    x = 0.5 * (left[ok, 0] + right[ok, 0])
    step = max(0.5 * float(flat.min_width), 1e-9 * (1.0 + float(np.ptp(x))))
    _, first = np.unique(np.floor((x - x[0]) / step), return_index=True)
    return np.unique(np.concatenate([ok[first], ok[[0, -1]]]))


def _inside(poly, pts):
    """Even-odd test of the points (K x 2) against the closed polygon ``poly`` (N x 2)."""
    a, b = poly, np.roll(poly, -1, axis=0)
    x, y = pts[:, 0][:, None], pts[:, 1][:, None]
    crosses = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return (crosses & (x < xs)).sum(axis=1) % 2 == 1


def clip_to_outline(points, outline):
    """The parts of the polyline ``points`` (N x 2) inside the closed ``outline``, as segments
    ((a, b) pairs): a plank's centreline, where the border cut it off at an end, stops at the cut."""
    pts, poly = np.asarray(points, dtype=float), np.asarray(outline, dtype=float)
    if len(pts) < 2 or len(poly) < 3:
        return []
    a, d = pts[:-1], np.diff(pts, axis=0)  # segments a + t d
    e0 = poly
    f = np.roll(poly, -1, axis=0) - poly  # edges e0 + u f
    w = e0[None, :, :] - a[:, None, :]
    den = d[:, None, 0] * f[None, :, 1] - d[:, None, 1] * f[None, :, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[..., 0] * f[None, :, 1] - w[..., 1] * f[None, :, 0]) / den
        u = (w[..., 0] * d[:, None, 1] - w[..., 1] * d[:, None, 0]) / den
    hit = np.isfinite(t) & (t > 0) & (t < 1) & (u >= 0) & (u <= 1)
    pieces = []  # (segment, t0, t1)
    for k in range(len(a)):
        ts = np.unique(np.concatenate([[0.0, 1.0], t[k][hit[k]]]))
        pieces += [(k, t0, t1) for t0, t1 in zip(ts[:-1], ts[1:]) if t1 - t0 > 1e-12]
    if not pieces:
        return []
    idx = np.array([p[0] for p in pieces])
    t0, t1 = np.array([p[1] for p in pieces]), np.array([p[2] for p in pieces])
    mids = a[idx] + (0.5 * (t0 + t1))[:, None] * d[idx]
    keep = _inside(poly, mids)
    return [(a[k] + x * d[k], a[k] + y * d[k]) for k, x, y, ok in zip(idx, t0, t1, keep) if ok]


def on_plank(flat, panel, x):
    """The 3D point of the centreline of ``panel`` at flat abscissa ``x`` of its development
    ``flat`` (the development keeps the centreline's points in order; beyond its ends, the end
    segments go on straight)."""
    fx = flat.centre[:, 0]
    k = int(np.clip(np.searchsorted(fx, x) - 1, 0, len(fx) - 2))
    t = (x - fx[k]) / (fx[k + 1] - fx[k]) if fx[k + 1] != fx[k] else 0.0
    return panel.centre[k] + t * (panel.centre[k + 1] - panel.centre[k])


def nearest_along(points, values, p):
    """(value, distance) of the point of the polyline ``points`` (N x 3) nearest to p: ``values``
    (one per point: an arc length, an abscissa) interpolated there, and its distance from p."""
    c = np.asarray(points, dtype=float)
    a, b = c[:-1], c[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0.0, 1.0)
    d = np.linalg.norm(a + t[:, None] * ab - p, axis=1)
    k = int(np.argmin(d))
    return float(values[k] + t[k] * (values[k + 1] - values[k])), float(d[k])


def along_plank(flat, panel, p):
    """The flat abscissa of the point of the centreline of ``panel`` nearest to the 3D point p."""
    return nearest_along(panel.centre, flat.centre[:, 0], p)[0]


def row_extents(poly, ys):
    """Leftmost and rightmost x where the horizontal lines at ``ys`` cross the closed polygon
    (N x 2); nan where a line misses it."""
    a, b = poly, np.roll(poly, -1, axis=0)
    ys = np.asarray(ys, dtype=float)[:, None]
    ay, by = a[:, 1][None, :], b[:, 1][None, :]
    cross = (ay - ys) * (by - ys) <= 0
    dy = by - ay
    flat = dy == 0
    t = np.where(flat, 0.0, (ys - ay) / np.where(flat, 1.0, dy))
    xs = a[:, 0][None, :] + t * (b[:, 0] - a[:, 0])[None, :]
    lo = np.where(cross, xs, np.inf).min(axis=1)
    hi = np.where(cross, xs, -np.inf).max(axis=1)
    # a horizontal edge on the line: its far end counts too
    hi = np.maximum(hi, np.where(cross & flat, b[:, 0][None, :], -np.inf).max(axis=1))
    lo = np.minimum(lo, np.where(cross & flat, b[:, 0][None, :], np.inf).min(axis=1))
    miss = ~cross.any(axis=1)
    lo[miss], hi[miss] = np.nan, np.nan
    return lo, hi


def cut_across(outline, x):
    """(lowest, highest) y where the vertical line at ``x`` crosses the closed ``outline`` (N x 2),
    or None where it misses it: the ends of a joint's line across a flat plank."""
    lo, hi = row_extents(np.asarray(outline, dtype=float)[:, ::-1], [x])
    return None if np.isnan(lo[0]) else (float(lo[0]), float(hi[0]))
