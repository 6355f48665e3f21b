"""Panels along a geodesic pattern: developable strips as B-spline ruled faces, their flat
developments, and their quality (gaps and overlaps between neighbours, distance to the surface).

Used by the parametric Panels and FlatPanels objects; callable headless:

    from freecad.geodesic_patterns import api
    from freecad.geodesic_patterns.compute import panels
    res = panels.panels_on_face(face, 1500.0, method="binormal")
    res.faces, res.flats, res.gaps, res.max_gap, res.max_deviation
    layout = panels.flat_layout(res.flats, res.ids, spacing=300.0)
"""

import math
from dataclasses import dataclass, fields

import numpy as np

import geopat

from .outlines import OUTLINE_TOLERANCE, clip_to_outline, drawn_rulings, flat_outline, polygon_area, shop_centreline
from .patterns import PatternSpec, pattern_on_face
from .progress import Told
from .surfaces import as_surface

PANEL_METHODS = ("binormal", "tangent developable")


@dataclass(frozen=True)
class PanelsSpec:
    """How the planks along a pattern are built, with the defaults: the one source of them for
    panels_on_face, the Panels object's properties (which cut at the border and add border rows:
    features.panels.DEFAULTS) and api.make_panels. Lengths in mm, angles in degrees.

    method "binormal": along each curve the rectifying developable, ``panel_width`` wide (None:
    the pattern's width), unrolling to a rectangle; rulings within ``min_ruling_angle`` of the
    tangent are capped. "tangent developable" (thesis Algorithm 5): the pattern traced at width /
    2, the even curves carry the panels, trimmed at the odd ones. ``tolerance``: of the B-spline
    faces fitted through the rulings. ``trim``: cut where the planks leave the face over its
    border; ``border_rows``: rows of planks beyond the outermost curves; ``max_standoff``: rulings
    standing off the surface more are cut away (0: STANDOFF_FACTOR times the planks' median)."""

    method: str = "binormal"
    panel_width: float = None
    min_ruling_angle: float = 20.0
    tolerance: float = 0.1
    trim: bool = False
    border_rows: bool = False
    max_standoff: float = 0.0

    def __post_init__(self):
        if self.method not in PANEL_METHODS:
            raise ValueError("unknown panel method %r: use one of %s" % (self.method, ", ".join(PANEL_METHODS)))
        if not 0 < self.min_ruling_angle < 90:
            raise ValueError(
                "the smallest ruling angle must be between 0 and 90 degrees (got %r)" % (self.min_ruling_angle,)
            )
        if not self.tolerance > 0:
            raise ValueError("the fitting tolerance must be positive (got %r)" % (self.tolerance,))
        if not self.max_standoff >= 0:
            raise ValueError(
                "the largest standoff must be a length >= 0 (got %r): 0 bounds it by %g times the planks' median"
                % (self.max_standoff, STANDOFF_FACTOR)
            )


PANELS_DEFAULTS = PanelsSpec()


@dataclass(frozen=True)
class BorderRows:
    """What border_rows did: planks added beyond the pattern's outermost rows, and how many were left
    out in whole or in part because they would stand off the surface more than the rows inside do
    there (the surface continued past its border bends away from the face), with the largest
    offset of a ruling left out (model units), and how many pieces were left out because they were
    slivers (smaller than a tenth of a square a width wide)."""

    added: int = 0
    left_out: int = 0
    largest_offset_left_out: float = 0.0
    slivers: int = 0


@dataclass(frozen=True)
class StandoffCuts:
    """What the standoff bound did: the bound applied (model units; the user's, or
    STANDOFF_FACTOR times the median of the planks' largest standoffs), the rulings cut away
    because they stood off the surface more than it, the planks they belonged to, and the
    largest standoff of a ruling cut away."""

    bound: float = 0.0
    rulings: int = 0
    planks: int = 0
    largest: float = 0.0


@dataclass(frozen=True)
class PanelsResult:
    """Panels on a base: the core's geopat.Panel of each, a B-spline ruled face per panel, the
    exact developments (geopat.FlatPanel), the gap between each pair of neighbours
    (geopat.PanelGap, between the panels named in pair_ids) and each panel's distance to the
    surface (geopat.SurfaceDeviation), in model units."""

    panels: tuple
    faces: tuple
    flats: tuple
    gaps: tuple
    pairs: tuple  # per gap: the indices (i, i + 1) of the two panels (on different curves, facing)
    deviation: tuple
    pattern: object  # the PatternResult the panels follow
    splits: tuple  # centre points of the rulings left out, (x, y, z) each
    border: object = None  # BorderRows: the rows added beyond the outermost curves (None: not asked for)
    base_area: float = 0.0  # the surface's area (its mesh's)
    standoff: StandoffCuts = StandoffCuts()  # the rulings cut away for standing off the surface

    @property
    def coverage(self):
        """The part of the surface the planks cover: their developments' area (which the planks
        keep) less the overlaps between neighbours, over the surface's area (0 when unknown)."""
        if not self.base_area > 0:
            return 0.0
        flat = sum(polygon_area(flat_outline(f)) for f in self.flats)
        return (flat - self.overlap_area) / self.base_area

    @property
    def ids(self):
        return ["P%02d" % (i + 1) for i in range(len(self.panels))]

    @property
    def pair_ids(self):
        ids = self.ids
        return [(ids[a], ids[b]) for a, b in self.pairs]

    @property
    def max_gap(self):
        return max((g.max_gap for g in self.gaps), default=0.0)

    @property
    def max_overlap(self):
        return max((g.max_overlap for g in self.gaps), default=0.0)

    @property
    def max_gap_where(self):
        worst = max(self.gaps, key=lambda g: g.max_gap, default=None)
        return tuple(worst.where) if worst is not None else None

    @property
    def gap_area(self):
        return sum(g.gap_area for g in self.gaps)

    @property
    def overlap_area(self):
        return sum(g.overlap_area for g in self.gaps)

    @property
    def max_deviation(self):
        return max((d.max for d in self.deviation), default=0.0)

    @property
    def mean_deviation(self):
        return (sum(d.mean for d in self.deviation) / len(self.deviation)) if self.deviation else 0.0

    @property
    def max_twist(self):
        return max((p.max_twist for p in self.panels), default=0.0)

    @property
    def capped(self):
        return sum(len(p.capped) for p in self.panels)

    @property
    def regression(self):
        return sum(len(p.regression) for p in self.panels)

    @property
    def length_error(self):
        return max((f.length_error for f in self.flats), default=0.0)

    @property
    def straightness(self):
        return max((f.centreline_deviation for f in self.flats), default=0.0)

    def __repr__(self):
        return "<PanelsResult %d panels, gap <= %.4g, overlap <= %.4g, off the surface <= %.4g>" % (
            len(self.panels),
            self.max_gap,
            self.max_overlap,
            self.max_deviation,
        )


def ruled_face(panel, tolerance):
    """A Part face for a panel. Untrimmed: a B-spline surface of degree 1 across the strip (its
    rulings) fitted along it through the rulings' ends within ``tolerance``. Trimmed at the border:
    the whole strip exactly (degree 1 both ways through every ruling, its planar quads: a smooth fit
    through the stations a border cut puts close together folds), cut to the trimmed outline (its
    (u, v) polygon on that surface), so that its area is its development's."""
    import Part
    from FreeCAD import Base, Vector

    if not panel.trimmed:
        rows = [[Vector(*l), Vector(*r)] for l, r in zip(panel.left, panel.right)]
        surf = Part.BSplineSurface()
        surf.approximate(
            Points=rows, DegMin=1, DegMax=3, Continuity=2, Tolerance=float(tolerance), ParamType="ChordLength"
        )
        return surf.toShape()
    FL, FR = np.asarray(panel.full_left, dtype=float), np.asarray(panel.full_right, dtype=float)
    step = 0.5 * (np.linalg.norm(np.diff(FL, axis=0), axis=1) + np.linalg.norm(np.diff(FR, axis=0), axis=1))
    keep = np.concatenate([[True], step > 1e-9 * (1.0 + np.abs(FL).max())])
    L, R, step = FL[keep], FR[keep], step[keep[1:]]
    knots = np.concatenate([[0.0], np.cumsum(step)])
    knots /= knots[-1]
    surf = Part.BSplineSurface()
    surf.buildFromPolesMultsKnots(
        [[Vector(*l), Vector(*r)] for l, r in zip(L, R)],
        [2] + [1] * (len(knots) - 2) + [2],
        [2, 2],
        [float(k) for k in knots],
        [0.0, 1.0],
        False,
        False,
        1,
        1,
    )
    ring = _ring_parameters(panel, FL, FR, knots[np.cumsum(keep) - 1], surf)
    edges = []
    for a, b in zip(ring, ring[1:] + ring[:1]):
        if (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 > 1e-18:
            edges.append(Part.Geom2d.Line2dSegment(Base.Vector2d(*a), Base.Vector2d(*b)).toShape(surf))
    face = Part.Face(surf, Part.Wire(edges))
    face.validate()
    if not face.isValid():
        raise ValueError("a trimmed panel's face is not valid: raise the fitting tolerance or turn trimming off")
    return face


def _ring_parameters(panel, FL, FR, u, surf):
    """The (u, v) of a trimmed panel's outline (its left ends, then its right ends backwards) on
    its bilinear surface through the full rulings FL[k] FR[k] at u[k]: a point on ruling k at the
    fraction t of it is (u[k], t) exactly. Points off their ruling (none, as the core cuts) are
    projected onto the surface by OpenCASCADE, 0.8 ms each: 5.7 s of 17.6 at 131k triangles."""
    from FreeCAD import Vector

    n = len(FL)
    k = np.concatenate([np.arange(n), np.arange(n)[::-1]])
    P = np.vstack([np.asarray(panel.left, dtype=float), np.asarray(panel.right, dtype=float)[::-1]])
    d = FR[k] - FL[k]
    dd = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", P - FL[k], d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    off = np.linalg.norm(FL[k] + t[:, None] * d - P, axis=1)
    exact = (dd > 0) & (off <= 1e-9 * (1.0 + np.abs(FL).max()))
    return [(float(u[k[i]]), float(t[i])) if exact[i] else tuple(surf.parameter(Vector(*P[i]))) for i in range(len(P))]


def cut_points(panel):
    """A panel's outline points split in two lists: those a border cut made (where a ruling was cut,
    on the border by construction) and the others (ruling ends as the strip has them)."""
    cut, kept = [], []
    if not panel.trimmed:
        return cut, list(panel.left) + list(panel.right)
    for end, full in ((panel.left, panel.full_left), (panel.right, panel.full_right)):
        for q, f in zip(end, full):
            (cut if np.linalg.norm(np.asarray(q) - np.asarray(f)) > 1e-9 * (1.0 + np.abs(f).max()) else kept).append(q)
    return cut, kept


def border_offsets(face, points):
    """For 3D points near a Part face (the corners of planks' outlines, mm): how far inside its
    border each one's foot on the surface lies (OpenCASCADE's projection onto the face's surface,
    then its distance to the face's wires), or, negative, how far it hangs over the border (the
    foot outside the face, or the point beside the surface's edge: its offset within the tangent
    plane there). A plank standing off the surface does not hang over it. A numpy array."""
    import Part
    from FreeCAD import Vector

    wires = Part.Compound(face.Wires)
    surf = face.Surface
    out = []
    for q in points:
        q = Vector(*[float(x) for x in q])
        u, v = surf.parameter(q)
        foot = surf.value(u, v)
        n = surf.normal(u, v)
        d = q - foot
        beside = (d - n * d.dot(n)).Length
        edge = wires.distToShape(Part.Vertex(foot))[0]
        if beside > 1e-3 * d.Length + 1e-6:
            out.append(-beside)
        else:
            out.append(edge if face.isInside(foot, 1e-6, True) else -edge)
    return np.array(out)


def panels_on_face(
    face,
    width,
    method=PANELS_DEFAULTS.method,
    pattern_method="parallel transport",
    panel_width=PANELS_DEFAULTS.panel_width,
    min_ruling_angle=PANELS_DEFAULTS.min_ruling_angle,
    tolerance=PANELS_DEFAULTS.tolerance,
    mesh=None,
    max_edge_length=0.0,
    deflection=0.0,
    trim=PANELS_DEFAULTS.trim,
    pattern=None,
    pattern_spec=None,
    border_rows=PANELS_DEFAULTS.border_rows,
    max_standoff=PANELS_DEFAULTS.max_standoff,
    progress=None,
    spec=None,
    **pattern_kwargs,
):
    """Panels along a geodesic pattern of spacing ``width`` on a face.

    method "binormal": along each curve the rectifying developable, ``panel_width`` wide
    (default: ``width``), unrolling to a rectangle; rulings within ``min_ruling_angle`` degrees of
    the tangent are capped. "tangent developable" (thesis Algorithm 5): the pattern is traced at
    width / 2, the even curves carry the panels, trimmed at the odd ones; near-tangent rulings are
    dropped and the strip split there. The other keywords go to api.pattern_on_face (uv,
    source_angle, angle, source_edge, tolerance of the piecewise method via ``piece_tolerance``...).
    ``tolerance`` is the fitting tolerance of the B-spline faces (model units). ``trim``: cut the
    rulings where they leave the face over its border (the plank ends follow the border; their
    faces are cut to match). ``pattern``: a PatternResult at ``width`` on this base (its mesh) for
    the binormal panels to follow instead of computing one (the pattern keywords then unused).
    ``pattern_spec``: the PatternSpec of the pattern instead of the keywords (its width is
    replaced by ``width``, or width / 2 for the tangent-developable method). ``border_rows``
    (binormal method cut at the border, one curve per row, a single face): where the face reaches
    further than half a width past the pattern's outermost curves, rows of planks beyond them,
    along the geodesics a width out on the face's surface continued past its border
    (geopat.border_rows), cut at the border like the others. ``max_standoff`` (model units): the
    rulings standing off the surface by more are cut away, splitting the plank there (0: the
    bound is STANDOFF_FACTOR times the median of the planks' largest standoffs, at least the fitting
    tolerance: it cuts the ends that run near an asymptotic direction, where a strip of width W
    stands off about W^2/8 |K|/|kn|, unbounded as kn -> 0); ``result.standoff`` says what it cut.
    ``progress(fraction)`` (or None) is told after the pattern and after each plank's distance,
    face and development; returning False cancels (geopat.Cancelled). ``spec``: a PanelsSpec
    instead of the planks' keywords (method, panel_width, min_ruling_angle, tolerance, trim,
    border_rows, max_standoff).
    """
    face = as_surface(face)
    given = dict(
        method=method,
        panel_width=panel_width,
        min_ruling_angle=min_ruling_angle,
        tolerance=tolerance,
        trim=trim,
        border_rows=border_rows,
        max_standoff=max_standoff,
    )
    if spec is None:
        spec = PanelsSpec(**given)
    elif any(given[f.name] != getattr(PANELS_DEFAULTS, f.name) for f in fields(PanelsSpec)):
        raise ValueError("give the planks as spec or as keywords (method, panel_width, ...), not both")
    method, panel_width, min_ruling_angle = spec.method, spec.panel_width, spec.min_ruling_angle
    tolerance, trim, border_rows, max_standoff = spec.tolerance, spec.trim, spec.border_rows, spec.max_standoff
    if not width > 0:
        raise ValueError("the panel width must be positive (got %r)" % (width,))
    told = Told(progress, "panels")
    if mesh is None:
        mesh = face.tessellate(max_edge_length, deflection, progress=progress)
    if "piece_tolerance" in pattern_kwargs:
        pattern_kwargs["tolerance"] = pattern_kwargs.pop("piece_tolerance")
    half = method == "tangent developable"
    if pattern is not None and not half:
        pat = pattern
    else:
        if pattern_spec is None:
            pattern_spec = PatternSpec(width=width, method=pattern_method, **pattern_kwargs)
        elif pattern_kwargs:
            raise ValueError("give the pattern as pattern_spec or as keywords, not both")
        pat = pattern_on_face(
            face, spec=pattern_spec.at_width(width / 2.0 if half else width), mesh=mesh, progress=told.within(0.0, 0.3)
        )
    if half:
        if any(len(row) != 1 for row in pat.rows):
            raise ValueError(
                "tangent-developable panels need one curve per row: use the parallel transport, "
                "evolution or level-set method for the pattern"
            )
        out = geopat.tangent_developable_panels(
            mesh, list(pat.curves), float(width), math.radians(min_ruling_angle), trim=bool(trim)
        )
    else:
        out = geopat.binormal_panels(
            mesh, list(pat.curves), float(panel_width or width), math.radians(min_ruling_angle), trim=bool(trim)
        )
    found = [p for p in out.panels if len(p) >= 2]
    told(0.35)
    deviation = [
        told.each(geopat.panel_surface_distance(mesh, p), k, len(found), 0.35, 0.5) for k, p in enumerate(found)
    ]
    found, deviation, standoff = _within_standoff(mesh, found, deviation, max_standoff, tolerance)
    if not found and standoff.rulings:
        raise ValueError(
            "no panels: every plank stands off the surface more than the largest standoff of %.6g mm (up to %.6g "
            "mm): raise MaxStandoff (max_standoff), or narrow the planks" % (standoff.bound, standoff.largest)
        )
    border = None
    if border_rows and trim and not half and found:
        fit = max(d.max for d in deviation)
        before, after, border = _border_row_panels(face, mesh, pat, float(panel_width or width), min_ruling_angle, fit)
        deviation = [geopat.panel_surface_distance(mesh, p) for p in before] + deviation
        deviation += [geopat.panel_surface_distance(mesh, p) for p in after]
        found = before + found + after
    found = tuple(found)
    if not found:
        raise ValueError("no panels: the pattern has no curves long enough; check the width and the source")
    told(0.55)
    faces = tuple(told.each(ruled_face(p, tolerance), k, len(found), 0.55, 0.9) for k, p in enumerate(found))
    flats = tuple(told.each(geopat.unroll_panel(p), k, len(found), 0.9, 1.0) for k, p in enumerate(found))
    gaps, pairs = [], []
    # neighbours: consecutive panels on different curves that face each other, whatever their gap
    # or overlap (a filter on its size hid the overlaps of panels wider than three pattern widths,
    # reported as none); the pieces of one curve split at a near-tangent ruling are no neighbours
    for k, (a, b) in enumerate(zip(found, found[1:])):
        if a.curve != b.curve:
            g = geopat.panel_gap(a, b)
            if g.alongside > 0:
                gaps.append(g)
                pairs.append((k, k + 1))
    return PanelsResult(
        panels=found,
        faces=faces,
        flats=flats,
        gaps=tuple(gaps),
        pairs=tuple(pairs),
        deviation=tuple(deviation),
        pattern=pat,
        splits=tuple(tuple(float(x) for x in p) for p in out.splits),
        border=border,
        base_area=float(mesh.total_area()),
        standoff=standoff,
    )


# the automatic standoff bound: this many times the planks' median largest standoff. On the example
# roof the planks' largest standoffs reach 1.3x (level set) to 3.1x (parallel transport, demo mesh)
# their median; the ends running near an asymptotic direction reach 7-22x (level set, 152-470 mm)
STANDOFF_FACTOR = 5.0


def _within_standoff(mesh, found, deviation, max_standoff, tolerance):
    """The planks cut to the runs of rulings standing off the surface by at most the bound (see
    panels_on_face's ``max_standoff``), their deviations, and StandoffCuts."""
    if not found:
        return found, deviation, StandoffCuts()
    bound = float(max_standoff) or max(STANDOFF_FACTOR * float(np.median([d.max for d in deviation])), tolerance)
    kept, kept_dev, rulings, planks, largest = [], [], 0, 0, 0.0
    for p, d in zip(found, deviation):
        if d.max <= bound:
            kept.append(p)
            kept_dev.append(d)
            continue
        off = np.asarray(d.per_ruling)
        pieces, dropped = _fitting_pieces(mesh, p, bound, off=off, folds=False)
        rulings += len(p) - sum(len(q) for q in pieces)
        planks += 1
        largest = max(largest, dropped)
        for q in pieces:
            q.curve = p.curve
            kept.append(q)
            kept_dev.append(geopat.panel_surface_distance(mesh, q))
    return kept, kept_dev, StandoffCuts(bound, rulings, planks, largest)


def _fitting_pieces(mesh, panel, tol, off=None, folds=True):
    """The runs of a panel's rulings that stand off the surface by at most ``tol``
    (panel_surface_distance, ruling by ruling, unless given as ``off``) and, with ``folds``, bound
    no quad its edge of regression runs through (a fold), as panels of their own (at least two
    rulings each; a whole panel that fits is returned as it is), and the largest offset of the
    rulings left out (0 when none is)."""
    if off is None:
        off = np.asarray(geopat.panel_surface_distance(mesh, panel).per_ruling)
    ok = off <= tol
    if folds:
        for q in panel.regression:
            ok[q : q + 2] = False
    if ok.all():
        return [panel], 0.0
    pieces, i, n = [], 0, len(ok)
    full = panel.trimmed
    while i < n:
        if not ok[i]:
            i += 1
            continue
        j = i
        while j < n and ok[j]:
            j += 1
        if j - i >= 2:
            k = slice(i, j)
            pieces.append(
                geopat.Panel(
                    np.asarray(panel.centre)[k],
                    np.asarray(panel.left)[k],
                    np.asarray(panel.right)[k],
                    np.asarray(panel.s)[k],
                    np.asarray(panel.full_left)[k] if full else None,
                    np.asarray(panel.full_right)[k] if full else None,
                )
            )
        i = j
    return pieces, float(off[~ok].max())


def _strip_area(panel):
    """A panel's area: its quads between consecutive rulings, two triangles each."""
    L, R = np.asarray(panel.left, dtype=float), np.asarray(panel.right, dtype=float)
    a = np.cross(L[:-1] - R[:-1], L[1:] - R[:-1])
    b = np.cross(L[1:] - R[:-1], R[1:] - R[:-1])
    return 0.5 * float(np.linalg.norm(a, axis=1).sum() + np.linalg.norm(b, axis=1).sum())


BORDER_MIN_RULING_ANGLE = 10.0  # degrees: the smallest ruling angle of border rows (at most the user's)
BORDER_MIN_AREA = 0.1  # of the panel width squared: smaller border pieces are left out


def _border_row_panels(face, mesh, pat, width, min_ruling_angle, fit):
    """Planks beyond the pattern's outermost rows, cut at the border: (before the first, after the
    last, BorderRows). Their curves are traced on the face's surface continued 1.5 widths past it,
    their rulings built there, then each plank is cut against the face's own mesh and kept where it
    stands off the surface no more than ``fit`` (the rows inside: their largest offset)."""
    from .surfaces import FaceSurface

    curves = list(pat.curves)
    if not isinstance(face, FaceSurface) or len(curves) < 2 or any(len(row) != 1 for row in pat.rows):
        return [], [], BorderRows()
    wide = face.continued(1.5 * width)
    wide_mesh = wide.tessellate(max_edge_length=1.5 * mesh.mean_edge_length())

    def moved(c):  # a curve of the face's mesh onto the wider one, point by point
        hits = [wide_mesh.closest_point(p) for p in mesh.exact_positions(c.faces, c.barycentric)]
        return (np.array([h[0] for h in hits], dtype=np.int32), np.array([h[1] for h in hits]))

    ends = curves if len(curves) <= 4 else curves[:2] + curves[-2:]
    before, after = geopat.border_rows(wide_mesh, [moved(c) for c in ends], width)
    out, left_out, worst, slivers = [], 0, 0.0, 0
    tol = fit + 1e-9 * face.diagonal
    # each border plank is kept by its measured standoff, so its rulings may come closer to the
    # tangent than the pattern's: near a corner where the curve runs close to an asymptotic
    # direction, a split at the user's angle left the plank's end to the planar continuation
    # (263 mm off the example roof at 20 degrees, 32 mm at 10)
    angle = min(min_ruling_angle, BORDER_MIN_RULING_ANGLE)
    for rows, first in ((list(before), -len(before)), (list(after), len(curves))):
        planks = []
        if rows:
            made = geopat.binormal_panels(wide_mesh, rows, width, math.radians(angle), trim=False)
            for p in made.panels:
                for q in geopat.trim_to_boundary(mesh, p):
                    if len(q) < 2:
                        continue
                    # the stretches of it that stand off the surface no more than the rows inside
                    pieces, dropped = _fitting_pieces(mesh, q, tol)
                    if dropped > 0:
                        left_out, worst = left_out + 1, max(worst, dropped)
                    for piece in pieces:
                        # a sliver along the border is no plank (its long rulings beyond the
                        # cut made its face fold at W = 2 m on the roof: 0.07 m2, 84 mm wide)
                        if _strip_area(piece) < BORDER_MIN_AREA * width * width:
                            slivers += 1
                            continue
                        piece.curve = first + p.curve
                        planks.append(piece)
        out.append(planks)
    return out[0], out[1], BorderRows(len(out[0]) + len(out[1]), left_out, worst, slivers)


LABEL_FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"  # Debian's fonts-dejavu-core


def label_wires(text, at, height):
    """The outline of ``text`` (engraving or marking geometry) with its lower left corner at
    ``at``, ``height`` tall; an empty list where the font is missing."""
    import os

    import Part

    if not os.path.exists(LABEL_FONT):
        return []
    chars = Part.makeWireString(
        text, os.path.dirname(LABEL_FONT) + "/", os.path.basename(LABEL_FONT), float(height), 0.0
    )
    wires = [w.copy() for char in chars for w in char]
    for w in wires:
        w.translate(at)
    return wires


def flat_layout(flats, ids, spacing, texts=True):
    """The developments side by side in the XY plane, each along +X, stacked in +Y with
    ``spacing`` between them. Returns (outlines, centrelines, rulings, label_points, texts): Part
    wires (polylines) and edges, where each panel's label goes (the middle of its centreline),
    and, with ``texts``, each panel's ID as outline wires near its start (0.4 of its width tall)."""
    import Part
    from FreeCAD import Vector

    outlines, centres, rulings, labels, text_wires = [], [], [], [], []
    y = 0.0
    for f, pid in zip(flats, ids):
        left, right, centre = f.left, f.right, f.centre
        lo = min(left[:, 1].min(), right[:, 1].min())
        hi = max(left[:, 1].max(), right[:, 1].max())
        dy = y - lo

        def v(p):
            return Vector(float(p[0]), float(p[1]) + dy, 0.0)

        outline = flat_outline(f, OUTLINE_TOLERANCE)
        ring = [v(p) for p in outline]
        outlines.append(Part.makePolygon(ring + [ring[0]]))
        tol = 1e-9 * (1.0 + float(np.abs(outline).max()))
        runs = []  # the centreline's parts on the plank, as polylines (no sliver segments)
        for a, b in clip_to_outline(shop_centreline(f), outline):
            if np.linalg.norm(b - a) <= tol:
                continue
            if runs and np.linalg.norm(runs[-1][-1] - a) <= tol:
                runs[-1].append(b)
            else:
                runs.append([a, b])
        centres.append(Part.Compound([Part.makePolygon([v(p) for p in run]) for run in runs]))
        rulings += [Part.LineSegment(v(left[k]), v(right[k])).toShape() for k in drawn_rulings(f)]
        mid = centre[len(centre) // 2]
        labels.append(v(mid))
        h = 0.4 * f.min_width
        start = v(centre[0])
        if texts:
            text_wires += label_wires(pid, start + Vector(0.02 * f.length + 0.3 * h, -0.5 * h, 0.0), h)
        y += hi - lo + spacing
    return outlines, centres, rulings, labels, text_wires
