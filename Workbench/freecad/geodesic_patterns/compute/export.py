"""What the workshop cuts from: planks split into pieces of stock length, nested onto boards or
sheets (first-fit decreasing on shelves), DXF files (lines, arcs and polylines only, on layers
CUT, MARK and TEXT) written with ezdxf, and a CSV schedule.

Headless:
    from freecad.geodesic_patterns import export
    pieces = export.plank_pieces(flats, ids, max_length=6000)
    boards = export.nest(pieces, board_length=6000, board_width=2000, kerf=5)
    export.write_dxf("out/panels.dxf", boards)             # or per_board=True: one file a board
    export.write_schedule_csv("out/schedule.csv", schedule_rows(...))
"""

import csv
import math
import os
from dataclasses import dataclass

import numpy as np

from .. import RESOURCES
from .resources import layered_entries, user_file

BOARDS_FILE = os.path.join(RESOURCES, "stock", "boards.json")

LAYERS = {"CUT": 1, "MARK": 5, "TEXT": 3}  # AutoCAD colour indices: red, blue, green
MIN_PIECE_AREA = 1.0  # mm^2: smaller pieces are not cut
# mm: the workshop outputs (drawings, nesting, DXF, schedule, the flat layout) draw a plank's
# outline and centreline simplified to this: every point left out lies within it of what is drawn
# (half the 0.1 mm the drawings and the schedule print; a plank's overall length and width and its
# end cuts' corners are kept exactly), so that what is drawn no longer grows with the mesh
OUTLINE_TOLERANCE = 0.05


class Piece:
    """A piece of a flat plank: its outline (N x 2, closed implicitly), centreline and ruling
    marks clipped to it, its label, its own length along the plank and its area."""

    def __init__(self, label, outline, centre, marks, x0):
        self.label = label
        self.outline = outline
        self.centre = centre
        self.marks = marks
        self.x0 = x0  # where it starts along its plank
        self.plank, self.plank_start = label.rsplit("-", 1)[0], x0  # its plank's ID and start (set by plank_pieces)
        lo, hi = outline.min(axis=0), outline.max(axis=0)
        self.length, self.width = float(hi[0] - lo[0]), float(hi[1] - lo[1])
        self.area = polygon_area(outline)
        self.board = -1
        self.offset = np.zeros(2)  # placement: translation on its board
        self.turned = False  # placement: turned by 180 degrees about its bounding box's centre first
        self.start_cut = self.end_cut = None  # set-back of a plank end cut it carries (mm)
        self.middle = 0.5 * (lo + hi)
        self.placed_outline, self.box_end = None, 0.0  # where nest() put it, and its right end there
        self._oriented, self.probes, self.probes_placed = {}, {}, {}  # (caches of nest())

    def oriented(self, turned):
        """Its outline, ``turned`` end for end or not, moved so that its bounding box starts at
        (0, 0) (kept: it never changes)."""
        if turned not in self._oriented:
            pts = 2.0 * self.middle - self.outline if turned else np.asarray(self.outline, dtype=float)
            self._oriented[turned] = pts - pts.min(axis=0)
        return self._oriented[turned]

    def placed(self, pts):
        pts = np.asarray(pts, dtype=float)
        if self.turned:
            pts = 2.0 * self.middle - pts
        return pts + self.offset


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _clip(poly, x, keep_above):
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


def _clip_segment(a, b, x0, x1):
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


def _on_plank(flat, panel, x):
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


def _along_plank(flat, panel, p):
    """The flat abscissa of the point of the centreline of ``panel`` nearest to the 3D point p."""
    return nearest_along(panel.centre, flat.centre[:, 0], p)[0]


def staggered_joints(flats, panels, pairs, max_length, stagger, ids=None):
    """Where each plank is cut into stock lengths (ascending flat abscissae of the joints), each
    joint at least ``stagger`` away, along the plank, from every joint of its neighbour before it
    (``pairs`` of neighbouring plank indices, each (i, j) with i < j; a joint of plank i is carried
    over to plank j as the nearest point of j's centreline). Plank by plank, each joint is the
    farthest from the last that keeps the piece within ``max_length`` and the stagger, so the
    planks keep the fewest pieces the stagger allows. ValueError when the stagger leaves no room
    (it must stay within a third of the stock length)."""
    if not (max_length > 0 and 0 <= stagger <= max_length / 3.0):
        raise ValueError(
            "the joint stagger must be >= 0 and at most a third of the stock length (got %r mm with a stock length "
            "of %r mm): lower the stagger or use a longer stock" % (stagger, max_length)
        )
    ids = ids or ["P%02d" % (i + 1) for i in range(len(flats))]
    before = {}
    for i, j in pairs:
        before.setdefault(max(i, j), []).append(min(i, j))
    joints = []
    for j, f in enumerate(flats):
        outline = flat_outline(f, OUTLINE_TOLERANCE)
        lo, hi = float(outline[:, 0].min()), float(outline[:, 0].max())
        forbidden = sorted(
            _along_plank(f, panels[j], _on_plank(flats[i], panels[i], x)) for i in before.get(j, ()) for x in joints[i]
        )
        cuts, last = [], lo
        while hi - last > max_length + 1e-9:
            top = last + max_length
            # the farthest point in [last + stagger, top] outside every (x - stagger, x + stagger)
            candidates = [top] + [x - stagger for x in forbidden if last + stagger <= x - stagger <= top]
            ok = [
                c
                for c in candidates
                if c >= last + stagger - 1e-9 and all(abs(c - x) >= stagger - 1e-9 for x in forbidden)
            ]
            if not ok:
                raise ValueError(
                    "plank %s cannot be cut within %.0f mm of stock with its joints %.0f mm from its neighbours': "
                    "lower the joint stagger" % (ids[j], max_length, stagger)
                )
            last = max(ok)
            cuts.append(last)
        joints.append(cuts)
    return joints


def plank_pieces(flats, ids, max_length, equal=False, joints=None):
    """Every flat plank (geopat.FlatPanel, centreline along +X from the origin) cut square to
    its centreline into the fewest pieces no longer than ``max_length``: full stock lengths and
    the rest (or, with ``equal``, pieces of equal length; or at ``joints``, each plank's flat
    abscissae of its cuts, as staggered_joints gives them), labelled ID-1, ID-2, ..."""
    if not max_length > 0:
        raise ValueError("the stock length must be positive (got %r)" % (max_length,))
    pieces = []
    for i, (f, pid) in enumerate(zip(flats, ids)):
        outline, centre = flat_outline(f, OUTLINE_TOLERANCE), shop_centreline(f)
        left, right = np.asarray(f.left), np.asarray(f.right)  # (each read converts the whole array)
        rulings = [(left[r], right[r]) for r in drawn_rulings(f)]
        lo, hi = outline[:, 0].min(), outline[:, 0].max()
        n = max(1, int(math.ceil((hi - lo) / max_length - 1e-9)))
        if joints is not None:
            cuts = [lo] + list(joints[i]) + [hi]
            n = len(cuts) - 1
        elif equal:
            cuts = [lo + k * (hi - lo) / n for k in range(n + 1)]
        else:
            cuts = [lo + k * max_length for k in range(n)] + [hi]
        for k in range(n):
            x0, x1 = cuts[k], cuts[k + 1]
            poly = _clip(_clip(outline, x0, True), x1, False)
            if len(poly) < 3 or polygon_area(poly) < MIN_PIECE_AREA:
                continue  # nothing there (a plank end trimmed to a point)
            cl = clip_to_outline(centre, poly)
            marks = [s for s in (_clip_segment(a, b, x0, x1) for a, b in rulings) if s]
            label = pid if n == 1 else "%s-%d" % (pid, k + 1)
            pc = Piece(
                label,
                poly - [x0, 0.0],
                [(a - [x0, 0.0], b - [x0, 0.0]) for a, b in cl],
                [(a - [x0, 0.0], b - [x0, 0.0]) for a, b in marks],
                x0,
            )
            pc.plank, pc.plank_start = pid, float(lo)
            # a plank's end cuts, on its first and last piece: how far each is set back along it
            (sl, sr), (el, er) = f.end_corners
            if k == 0:
                pc.start_cut = abs(float(f.left[sl][0] - f.right[sr][0]))
            if k == n - 1:
                pc.end_cut = abs(float(f.left[el][0] - f.right[er][0]))
            pieces.append(pc)
    return pieces


def joints_text(joints):
    """A plank's joints as every output writes them: mm from its start, space-separated."""
    return " ".join("%.0f" % x for x in joints)


def joints_of(pieces, ids):
    """(ID, joints) of each plank: where along it (mm from its start, the outline's first point)
    its pieces meet, from the pieces plank_pieces cut."""
    starts = {}
    for p in pieces:
        if p.x0 > p.plank_start + 1e-9:
            starts.setdefault(p.plank, []).append(p.x0 - p.plank_start)
    return [(pid, sorted(starts.get(pid, []))) for pid in ids]


class Board:
    def __init__(self, index, length, width):
        self.index, self.length, self.width = index, length, width
        self.pieces = []
        self.shelves = []  # Shelf each

    @property
    def used_area(self):
        return sum(p.area for p in self.pieces)


class _Shelf:
    """A row of pieces along a board: its lower edge y and height, and the pieces on it."""

    def __init__(self, y, height):
        self.y, self.height, self.pieces = y, height, []
        # no piece can start left of this: the rightmost of the pieces' narrowest right extents
        self.free_from = 0.0
        self.box_end = 0.0  # the right end of the pieces' bounding boxes


def _row_extents(poly, ys):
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


def _slide_left(piece, turned, shelf, kerf):
    """The smallest x offset at which ``piece`` (``turned`` or not), lying on ``shelf``, keeps
    ``kerf`` from the board's left edge and from every piece on the shelf, measured on their
    outlines (not their bounding boxes: slanted ends slide past each other). Each point of the
    piece keeps ``kerf`` in x from every point of the others within ``kerf`` of its height, so
    the outlines stay at least ``kerf`` apart (Euclidean). The extents are piecewise linear: the
    horizontal lines through the vertices, and through the others' vertices shifted by
    +-``kerf``, are where the clearance needed can peak, so testing them is exact."""
    mine = piece.oriented(turned) + [0.0, shelf.y]
    x = kerf
    # the others from the rightmost: one whose bounding box ends before x - kerf cannot push further
    for other in sorted(shelf.pieces, key=lambda o: -o.box_end):
        if other.box_end + kerf <= x:
            break
        theirs = other.placed_outline
        y0 = max(mine[:, 1].min(), theirs[:, 1].min() - kerf)
        y1 = min(mine[:, 1].max(), theirs[:, 1].max() + kerf)
        if y1 < y0:
            continue
        tv = theirs[:, 1]
        ys = np.concatenate([mine[:, 1], tv, tv - kerf, tv + kerf, [y0, y1]])
        ys = np.unique(ys[(ys >= y0) & (ys <= y1)])
        left, _ = _row_extents(mine, ys)
        # the others' rightmost x within kerf of each height: at the window's ends or at a vertex in it
        _, r_lo = _row_extents(theirs, ys - kerf)
        _, r_hi = _row_extents(theirs, ys + kerf)
        inside = np.abs(tv[None, :] - ys[:, None]) <= kerf
        r_v = np.where(inside, theirs[:, 0][None, :], -np.inf).max(axis=1)
        right = np.fmax(np.fmax(r_lo, r_hi), r_v)
        need = right + kerf - left
        need = need[np.isfinite(need)]
        if need.size:
            x = max(x, float(need.max()))
    return x


def nest(pieces, board_length=6000.0, board_width=2000.0, kerf=5.0, turn=True, slide=True):
    """First-fit decreasing on shelves: pieces by decreasing length, each onto the first shelf of
    the first board where it fits (a new shelf on that board, or a new board, otherwise). Every
    piece lies along its board's length, ``kerf`` apart and from the edges. On a shelf each piece
    slides left until its outline comes within ``kerf`` of the pieces there, and, with ``turn``,
    is turned end for end when that takes less length (a slanted end then pairs with its
    neighbour's); without ``slide``, pieces stand at their bounding boxes (faster, for ranking
    boards). Returns the boards."""
    if not (board_length > 0 and board_width > 0 and kerf >= 0):
        raise ValueError("the board length and width must be positive and the kerf not negative")
    boards = []
    for p in sorted(pieces, key=lambda q: (-q.length, -q.width)):
        if p.length + 2 * kerf > board_length + 1e-9 or p.width + 2 * kerf > board_width + 1e-9:
            raise ValueError(
                "piece %s (%.0f x %.0f mm) does not fit on a %.0f x %.0f mm board: use larger boards "
                "or a shorter stock length" % (p.label, p.length, p.width, board_length, board_width)
            )
        placed = False
        for b in boards:
            for sh in b.shelves:
                if p.width <= sh.height + 1e-9 and _place_on(p, b, sh, kerf, turn, slide):
                    placed = True
                    break
            if placed:
                break
            top = b.shelves[-1].y + b.shelves[-1].height + kerf if b.shelves else kerf
            if top + p.width + kerf <= board_width + 1e-9:
                sh = _Shelf(top, p.width)
                b.shelves.append(sh)
                placed = _place_on(p, b, sh, kerf, turn, slide)
                break
        if not placed:
            b = Board(len(boards), board_length, board_width)
            boards.append(b)
            sh = _Shelf(kerf, p.width)
            b.shelves.append(sh)
            _place_on(p, b, sh, kerf, turn, slide)
    return boards


PROBE_STEP = 50.0  # mm: the heights _cannot_fit probes at are multiples of it (so they repeat)


def _cannot_fit(p, turned, shelf, b, kerf):
    """True when ``p`` (``turned`` or not) surely does not fit on the shelf's free length: the
    clearance it needs from the rightmost piece at one height within both bounds the slide from
    below. A cheap test before the exact slide; the extents at each height are kept."""
    other = max(shelf.pieces, key=lambda o: o.box_end)
    h = PROBE_STEP * max(1, int(0.5 * min(p.width, other.width) // PROBE_STEP))
    if h >= min(p.width, other.width):
        return False
    if (turned, h) not in p.probes:
        p.probes[(turned, h)] = _row_extents(p.oriented(turned), [h])[0][0]
    if h not in other.probes_placed:
        other.probes_placed[h] = _row_extents(other.placed_outline, [shelf.y + h])[1][0]
    left, right = p.probes[(turned, h)], other.probes_placed[h]
    if not (np.isfinite(left) and np.isfinite(right)):
        return False
    return right + kerf - left + p.length > b.length - kerf + 1e-9


def _place_on(p, b, shelf, kerf, turn, slide=True):
    """Puts piece p on the shelf, as far left as its outline allows (turned end for end when that
    is shorter); False, and p left unplaced, when it does not fit within the board's length."""
    if shelf.free_from + kerf + p.length > b.length - kerf + 1e-9:
        return False  # (a bound: at the height of p's leftmost point the shelf reaches free_from at least)
    best = None
    for turned in (False, True) if turn and slide else (False,):
        if slide and shelf.pieces and _cannot_fit(p, turned, shelf, b, kerf):
            continue
        if slide:
            x = _slide_left(p, turned, shelf, kerf)
        else:
            x = shelf.box_end + kerf if shelf.pieces else kerf
        end = x + p.length
        if end <= b.length - kerf + 1e-9 and (best is None or end < best[0] - 1e-9):
            best = (end, turned, x)
    if best is None:
        return False
    _, turned, x = best
    # turned or not, the placed outline's bounding box starts where the outline's does
    p.turned = turned
    p.offset = np.array([x, shelf.y]) - p.outline.min(axis=0)
    p.board = b.index
    shelf.pieces.append(p)
    b.pieces.append(p)
    placed = p.placed(p.outline)
    p.placed_outline, p.box_end, p.probes_placed = placed, float(placed[:, 0].max()), {}
    shelf.box_end = max(shelf.box_end, p.box_end)
    if slide:
        _, right = _row_extents(placed, np.unique(placed[:, 1]))
        shelf.free_from = max(shelf.free_from, float(np.nanmin(right)))
    else:
        shelf.free_from = shelf.box_end
    return True


@dataclass(frozen=True)
class StockBoard:
    """A stock board or sheet of the catalogue (mm)."""

    name: str
    length: float
    width: float


def user_boards_file():
    """Where a user's own board catalogue is looked for (the format of Resources/stock)."""
    return user_file("boards.json")


def load_boards(path=None):
    """The board catalogue: the bundled one, updated by the user's file and by ``path`` when
    given (same names replace bundled ones): a dict from name to StockBoard."""
    table = {}
    for p, name, b in layered_entries(BOARDS_FILE, user_boards_file(), path, "boards", "board catalogue"):
        try:
            length, width = float(b["length"]), float(b["width"])
        except (KeyError, TypeError, ValueError):
            raise ValueError("board %r in %r needs a length and a width in mm" % (name, p))
        if not (math.isfinite(length) and math.isfinite(width) and length > 0 and width > 0):
            raise ValueError("board %r in %r: length and width must be positive (mm)" % (name, p))
        table[name] = StockBoard(name, length, width)
    return table


BOARD_CHOICES = ("auto", "custom")  # before the catalogue's boards: the best of it, or a size given


def board_choices(path=None):
    """What a Board choice offers: auto, custom and the catalogue's boards (with ``path``'s; the
    bundled catalogue alone when that file is unreadable, the recompute then saying why)."""
    try:
        names = sorted(load_boards(path))
    except ValueError:
        names = sorted(load_boards())
    return list(BOARD_CHOICES) + names


@dataclass(frozen=True)
class NestingResult:
    """The planks cut and nested onto one kind of board: the board, the pieces, the boards used
    (Board, with the pieces placed), and the other boards tried with their yields."""

    board: StockBoard
    pieces: tuple
    boards: tuple
    tried: tuple = ()  # (board name, yield or the reason it was left out)

    @property
    def material_yield(self):
        return material_yield(self.boards)

    @property
    def lower_bound(self):
        """The fewest boards the pieces' area allows."""
        area = sum(p.area for p in self.pieces)
        return max(1, int(math.ceil(area / (self.board.length * self.board.width) - 1e-9)))

    @property
    def max_yield(self):
        """The yield on lower_bound boards: no nesting can do better."""
        return sum(p.area for p in self.pieces) / (self.lower_bound * self.board.length * self.board.width)


NESTED_CANDIDATES = 3  # boards of the catalogue nested in full, the best estimated first


def _estimated_yield(pieces, board, kerf):
    """The yield ``board`` would give if its shelves were filled end to end: the pieces' lengths
    (with a kerf each) over the shelves' lengths, as many shelves a board as the median piece's
    width allows, and no fewer boards than their bounding boxes' area needs. A ranking, not a
    result: only nest() says what fits."""
    rows = max(1, int((board.width - kerf + 1e-9) // (float(np.median([p.width for p in pieces])) + kerf)))
    shelves = sum(p.length + kerf for p in pieces) / (board.length - kerf)
    boxes = sum((p.length + kerf) * (p.width + kerf) for p in pieces) / ((board.length - kerf) * (board.width - kerf))
    n = max(1, math.ceil(max(shelves / rows, boxes) - 1e-9))
    return sum(p.area for p in pieces) / (n * board.length * board.width)


def nest_planks(
    flats, ids, choices, kerf=5.0, stock_length=0.0, stagger=0.0, panels=None, pairs=(), outlines=True, progress=None
):
    """The planks cut into stock lengths (``stock_length``, 0: each board's length less two kerfs;
    joints staggered by ``stagger`` between the neighbours ``pairs`` of ``panels``) and nested on
    the board of ``choices`` (StockBoard each) that gives the best yield (the fewest boards on a
    tie), on the pieces' ``outlines`` (else on their bounding boxes). Boards the widest plank does
    not fit on are left out; ValueError when none is left. ``progress`` (fraction -> bool, or None)
    is told after each board tried and each nesting; geopat.Cancelled when it returns False."""
    from .progress import Told

    told, steps = Told(progress, "nesting"), [0, len(choices) + min(NESTED_CANDIDATES, len(choices)) + 1]

    def step():
        steps[0] += 1
        told(steps[0] / steps[1])

    widest = max((float(np.ptp(flat_outline(f, OUTLINE_TOLERANCE)[:, 1])) for f in flats), default=0.0)
    tried, ranked = [], []
    for board in choices:
        if widest + 2 * kerf > board.width + 1e-9:
            tried.append((board.name, "narrower than the widest plank"))
            continue
        stock = stock_length or board.length - 2 * kerf
        try:
            joints = staggered_joints(flats, panels, pairs, stock, stagger, ids) if stagger > 0 else None
            pieces = plank_pieces(flats, ids, stock, joints=joints)
        except ValueError as e:
            if len(choices) == 1:
                raise
            tried.append((board.name, str(e)))
            continue
        finally:
            step()
        ranked.append((_estimated_yield(pieces, board, kerf), board, pieces))
    # the boards most likely to do best (by the shelves their pieces' lengths fill) are nested
    ranked.sort(key=lambda r: -r[0])
    best = None
    alone = len(choices) == 1 and outlines  # one board: nested on outlines at once
    for _, board, pieces in ranked[:NESTED_CANDIDATES]:
        try:
            boards = nest(pieces, board.length, board.width, kerf, turn=alone, slide=alone)
        except ValueError as e:
            if len(choices) == 1:
                raise
            tried.append((board.name, str(e)))
            continue
        finally:
            step()
        y = material_yield(boards)
        tried.append((board.name, y))
        if best is None or (y, -len(boards)) > (best[0], -len(best[3])):
            best = (y, board, pieces, boards)
    for estimate, board, _ in ranked[NESTED_CANDIDATES:]:
        tried.append((board.name, "not nested: about %.0f %% by the shelves it would fill" % (100 * estimate)))
    if best is None:
        raise ValueError(
            "no board takes the widest plank (%.0f mm, %.0f mm with the kerfs): the widest of %d is %.0f mm; add a "
            "wider board to the catalogue (Resources/stock/boards.json, or a file of your own) or give the board's "
            "size (Board = custom)"
            % (widest, widest + 2 * kerf, len(choices), max((b.width for b in choices), default=0))
        )
    _, board, pieces, boards = best
    if outlines and not alone:  # ranked on bounding boxes: the one kept is nested again on its outlines
        slid = nest(pieces, board.length, board.width, kerf, turn=True, slide=True)
        boards = slid if len(slid) <= len(boards) else nest(pieces, board.length, board.width, kerf, slide=False)
    return NestingResult(board, tuple(pieces), tuple(boards), tuple(tried))


def material_yield(boards):
    """Area of the pieces over the area of the boards used."""
    total = sum(b.length * b.width for b in boards)
    return sum(b.used_area for b in boards) / total if total else 0.0


def end_cut_text(setback):
    """The text at a plank's end cut: how far it is set back across the plank (mm)."""
    return "end cut %.0f" % setback


def joint_text(piece):
    """The text at a piece's joint end: where along its plank it starts."""
    return "joint %s at %.0f" % (piece.plank, piece.x0 - piece.plank_start)


def cut_across(outline, x):
    """(lowest, highest) y where the vertical line at ``x`` crosses the closed ``outline`` (N x 2),
    or None where it misses it: the ends of a joint's line across a flat plank."""
    lo, hi = _row_extents(np.asarray(outline, dtype=float)[:, ::-1], [x])
    return None if np.isnan(lo[0]) else (float(lo[0]), float(hi[0]))


def board_name(index):
    """The name of the board of index ``index`` (0: the first) in every output: B01, B02, ..."""
    return "B%02d" % (index + 1)


def board_text(board, material=""):
    """What a board's label says: its name, material, size, yield and the pieces on it."""
    size = "%.0f x %.0f mm" % (board.length, board.width)
    used = "yield %.1f %%" % (100.0 * board.used_area / (board.length * board.width))
    pieces = "pieces " + " ".join(p.label for p in board.pieces)
    return "  ".join(t for t in (board_name(board.index), material, size, used, pieces) if t)


def dxf_paths(path, boards, per_board=False):
    """The files write_dxf writes for ``boards``."""
    if per_board:
        stem = os.path.splitext(path)[0]
        return ["%s_board%d.dxf" % (stem, b.index + 1) for b in boards]
    return [path]


def page_files(n, folder, stem="sheets"):
    """The files gui/sheets.export_pages writes for ``n`` pages: one SVG a page, and one PDF (one
    a page without pdfunite)."""
    import shutil

    svgs = [os.path.join(folder, "%s_%d.svg" % (stem, i + 1)) for i in range(n)]
    if shutil.which("pdfunite") or n == 1:
        return svgs + [os.path.join(folder, stem + ".pdf")]
    return svgs + [os.path.join(folder, "%s_%d.pdf" % (stem, i + 1)) for i in range(n)]


def refuse_overwrite(paths, overwrite):
    """FileExistsError naming the files of ``paths`` that exist, unless ``overwrite``; nothing is
    written before this check."""
    there = [p for p in paths if os.path.exists(p)]
    if there and not overwrite:
        raise FileExistsError(
            "%d file(s) exist already: %s; pass overwrite=True to replace them, or choose another folder"
            % (len(there), ", ".join(there))
        )


def new_dxf():
    """An empty DXF document in mm with the layers CUT, MARK and TEXT."""
    import ezdxf

    d = ezdxf.new("R2010", setup=True)
    d.units = ezdxf.units.MM
    for name, colour in LAYERS.items():
        d.layers.add(name, color=colour)
    return d


def write_dxf(path, boards, per_board=False, text_height=None, material="", overwrite=False):
    """DXF for cutting: per piece its outline (closed LWPOLYLINE) on CUT, its centreline
    (LWPOLYLINE) and ruling marks (LINE) on MARK, its label (TEXT) on TEXT, and each board's
    outline on MARK with its label below it on TEXT (board_text: name, ``material``, size, yield,
    its pieces); boards side by side in Y. ``per_board``: one file per board, named path's
    stem + "_board<N>" + ".dxf". Existing files are refused unless ``overwrite``. Returns the
    paths written."""
    paths = dxf_paths(path, boards, per_board)
    refuse_overwrite(paths, overwrite)

    def draw(msp, b, dy):
        msp.add_lwpolyline(
            [(0, dy), (b.length, dy), (b.length, dy + b.width), (0, dy + b.width)],
            close=True,
            dxfattribs={"layer": "MARK"},
        )
        for p in b.pieces:
            off = np.array([0.0, dy])
            msp.add_lwpolyline([tuple(q + off) for q in p.placed(p.outline)], close=True, dxfattribs={"layer": "CUT"})
            if p.centre:
                pts = [p.placed(p.centre[0][0]) + off] + [p.placed(s[1]) + off for s in p.centre]
                msp.add_lwpolyline([tuple(q) for q in pts], dxfattribs={"layer": "MARK"})
            for a, c in p.marks:
                msp.add_line(tuple(p.placed(a) + off), tuple(p.placed(c) + off), dxfattribs={"layer": "MARK"})
            h = text_height or 0.3 * p.width
            at = p.placed(p.outline.min(axis=0)) + off + [0.05 * p.length, 0.35 * p.width]
            msp.add_text(p.label, dxfattribs={"layer": "TEXT", "height": h, "insert": tuple(at)})
            for cut, at_x in ((p.start_cut, 0.02), (p.end_cut, 0.75)):  # a plank's end cut: its set-back
                if cut is not None:
                    at = p.placed(p.outline.min(axis=0) + [at_x * p.length, 0.65 * p.width]) + off
                    msp.add_text(
                        end_cut_text(cut), dxfattribs={"layer": "TEXT", "height": 0.5 * h, "insert": tuple(at)}
                    )
            if p.x0 > p.plank_start + 1e-9:  # a joint: where along its plank this piece starts
                at = p.placed(p.outline.min(axis=0)) + off + [0.05 * p.length, 0.1 * p.width]
                msp.add_text(joint_text(p), dxfattribs={"layer": "TEXT", "height": 0.5 * h, "insert": tuple(at)})
        h = text_height or 0.05 * b.width
        msp.add_text(board_text(b, material), dxfattribs={"layer": "TEXT", "height": h, "insert": (0.0, dy - 1.5 * h)})

    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    if per_board:
        for b, p in zip(boards, paths):
            d = new_dxf()
            draw(d.modelspace(), b, 0.0)
            d.saveas(p)
    else:
        d = new_dxf()
        dy = 0.0
        for b in boards:
            draw(d.modelspace(), b, dy)
            dy += b.width * 1.2
        d.saveas(path)
    return paths


@dataclass(frozen=True)
class Workshop:
    """What every workshop output (DXF, schedule, drawings) says of the planks besides their
    shapes: the material and thickness (from an admissibility check, or a text of the user's),
    each plank's utilisation (None: not checked) and the nested boards (empty: not nested)."""

    material: str = ""
    thickness: float = 0.0  # mm; 0: not known
    utilisation: tuple = None
    boards: tuple = ()

    @property
    def pieces(self):
        return [p for b in self.boards for p in b.pieces] if self.boards else None

    @property
    def material_text(self):
        """ "Timber 24 mm", or the material alone when the thickness is not known."""
        if self.material and self.thickness:
            return "%s %.0f mm" % (self.material, self.thickness)
        return self.material

    @property
    def board_yield(self):
        return material_yield(self.boards) if self.boards else None

    def schedule_rows(self, ids, flats):
        return schedule_rows(ids, flats, self.pieces, self.material, self.utilisation, self.thickness)


SCHEDULE_HEADER = [
    "Panel",
    "Length mm",
    "Min width mm",
    "Max width mm",
    "Area m2",
    "Material",
    "Thickness mm",
    "Utilisation",
    "Pieces",
    "Boards",
    "Joints mm",
]


def schedule_rows(ids, flats, pieces=None, material="", utilisation=None, thickness=None):
    """One row per panel: ID, length, smallest and largest width, area, material, thickness,
    utilisation, its pieces, the boards they are on (by board_name) and its joints (mm from its
    start, as joints_of gives them)."""
    rows = []
    joints = dict(joints_of(pieces or [], ids))
    for i, (pid, f) in enumerate(zip(ids, flats)):
        outline = flat_outline(f, OUTLINE_TOLERANCE)
        mine = [p for p in (pieces or []) if p.plank == pid]
        rows.append(
            [
                pid,
                "%.1f" % f.length,
                "%.1f" % f.min_width,
                "%.1f" % f.max_width,
                "%.4f" % (polygon_area(outline) / 1e6),
                material,
                "%.1f" % thickness if thickness else "",
                "%.3f" % utilisation[i] if utilisation is not None else "",
                str(len(mine)),
                " ".join(board_name(b) for b in sorted({p.board for p in mine})),
                joints_text(joints[pid]),
            ]
        )
    return rows


def write_schedule_csv(path, rows, overwrite=False):
    """The schedule as CSV (header first); an existing file is refused unless ``overwrite``."""
    refuse_overwrite([path], overwrite)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(SCHEDULE_HEADER)
        w.writerows(rows)
    return path
