"""Geodesic patterns and webs on a base (a face, a shell or a mesh): every method of the core,
their curves as shapes on the base. Headless: Part, Mesh and geopat only."""

import math
from dataclasses import dataclass, replace

import numpy

import geopat

from .geodesics import longest_direction, snap_to_geodesic, source_curve
from .surfaces import as_surface

PATTERN_METHODS = ("parallel transport", "evolution", "piecewise evolution", "level set", "segmented level set")


LEVEL_SET_STARTS = ("distance", "direction", "random")
# The evolution methods' most rows to each side of the source: the default of pattern_on_face and
# of the GeodesicPattern object's MaxCurves (one source for both).
MAX_ROWS = 200


# The segmented level set's vector field starts, above geopat.COARSE_START_ABOVE triangles, from
# its solution on the face tessellated at this many times the mesh's mean edge length (about a
# sixteenth of the triangles; a mesh base: decimated to geopat.COARSE_FACTOR times fewer vertices).
COARSE_EDGE_FACTOR = 4.0


def coarse_start_mesh(face, mesh, progress=None):
    """The coarser mesh of the base that the segmented level set's vector field starts on (its
    solution there, interpolated, is the fine solve's start), or None where ``mesh`` has no more
    than geopat.COARSE_START_ABOVE triangles. A face or shell: tessellated at COARSE_EDGE_FACTOR
    times the mean edge length (0.044 s at 13k triangles on the roof); a mesh base, which has no
    surface to tessellate: ``mesh`` decimated (4.0-4.2 s from 100k vertices), which a caller keeps
    for the next recompute on the same mesh."""
    if mesh.n_faces <= geopat.COARSE_START_ABOVE:
        return None
    if face.kind == "mesh":
        return mesh.decimated(max(3, mesh.n_vertices // geopat.COARSE_FACTOR), progress=progress)
    return face.tessellate(COARSE_EDGE_FACTOR * mesh.mean_edge_length(), 0.0, progress=progress)


# The methods whose curves come in rows (of pieces, or of a level's polylines); the others give
# one curve per row.
ROW_METHODS = ("piecewise evolution", "level set", "segmented level set")


def _stat(values, reduce):
    values = list(values)
    return reduce(values) if values else float("nan")


@dataclass(frozen=True)
class PatternResult:
    """A geodesic pattern on a base, whatever the method: its curves in rows (a row is one curve,
    or the pieces of a piecewise row, or the polylines of one level), the spacing between
    neighbouring rows, the shapes on the base, and the core's own result (``core``: a
    geopat.Pattern, EvolutionPattern, PiecewisePattern, LevelSetResult or SegmentedLevelSet)."""

    spec: object  # the PatternSpec asked for
    method: str
    rows: tuple  # per row: a tuple of geopat.MeshCurve on ``mesh``
    spacing: tuple  # geopat.SpacingProfile from each row to the next
    coverage: float  # strip area / surface area
    stop_reason: str  # why the method stopped, in words (with a note on closed surfaces)
    edges: tuple  # one shape on the base per curve or piece long enough (a B-spline edge on a face)
    uv: tuple  # per edge: its points' parameters on the base
    edge_rows: tuple  # per edge: the row it belongs to
    mesh: object  # the geopat.SurfaceMesh the curves refer to
    source_angle: float  # degrees from the base's reference direction (None for a snapped source)
    core: object

    @property
    def curves(self):
        """Every curve or piece, row after row (geopat.MeshCurve)."""
        return tuple(c for row in self.rows for c in row)

    @property
    def curve_count(self):
        """Rows for the methods with rows of pieces or polylines, else the curves drawn."""
        return len(self.rows) if self.method in ROW_METHODS else len(self.edges)

    def _measured(self):
        return [sp for sp in self.spacing if sp.hits > 0]

    @property
    def min_spacing(self):
        return _stat((sp.min for sp in self._measured()), min)

    @property
    def max_spacing(self):
        return _stat((sp.max for sp in self._measured()), max)

    @property
    def mean_spacing(self):
        return _stat((sp.mean for sp in self._measured()), lambda v: sum(v) / len(v))

    @property
    def mean_cv(self):
        return _stat((sp.cv for sp in self._measured()), lambda v: sum(v) / len(v))

    @property
    def final_energy(self):
        """The level-set energy at the end (the level-set method only; None otherwise)."""
        return self.core.final.total if isinstance(self.core, geopat.LevelSetResult) else None

    def __repr__(self):
        return "<PatternResult %s: %d curves, spacing %.4g..%.4g, coverage %.2f>" % (
            self.method,
            len(self.edges),
            self.min_spacing,
            self.max_spacing,
            self.coverage,
        )


def _positive_width(value, what):
    """A spec's width as a float, or ValueError naming it and what it got."""
    try:
        width = float(value)
    except (TypeError, ValueError):
        width = float("nan")
    if not (math.isfinite(width) and width > 0):
        raise ValueError("the %s width must be positive, in mm (got %r)" % (what, value))
    return width


@dataclass(frozen=True)
class PatternSpec:
    """Everything that defines a geodesic pattern on a base, with its defaults: the one source of
    them for pattern_on_face, the GeodesicPattern object's properties and the panels that remake
    a pattern at another width (lengths in mm, angles in degrees).

    method: "parallel transport" (geodesics leaving the source geodesic every ``width`` of its
    length at ``angle`` to it), "evolution" (each next geodesic fitted to the points at distance
    ``width`` from the previous one, at most ``max_curves`` to each side) or "piecewise
    evolution" (rows of geodesic pieces, each within ``tolerance`` * width of those points;
    ``min_piece_length``, 0: three widths; breakpoints moved up to ``alignment`` * width to line
    up with the previous row's). The source geodesic runs through the base's parameters ``uv``
    (None: the middle of the base) at ``source_angle`` from the reference direction (None: along
    the longest extent); or, given ``source_edge`` (a Part.Edge drawn on the base), it is the
    geodesic nearest to it.

    "level set": the level sets of a scalar optimised (``solver`` "gauss-newton"; "lbfgs" or
    "bobyqa" for comparison; at most ``max_iterations``) for F = F_k + lambda_ F_Delta + nu F_w,
    started from the signed heat-method distance to the source geodesic (``level_set_start``
    "distance"), from planes across the source direction ("direction") or at random ("random").
    "segmented level set": a geodesic vector field from the source direction, the base cut into
    patches where one family no longer fits (spacing drift over one width above ``tolerance``),
    a level-set pattern on each.
    """

    width: float
    method: str = "parallel transport"
    uv: tuple = None
    source_angle: float = None
    angle: float = 90.0
    max_curves: int = MAX_ROWS
    tolerance: float = 0.05
    min_piece_length: float = 0.0
    alignment: float = 1.0
    source_edge: object = None
    level_set_start: str = "distance"
    lambda_: float = 0.01
    nu: float = 1.0
    max_iterations: int = 100
    solver: str = "gauss-newton"

    def __post_init__(self):
        if self.method not in PATTERN_METHODS:
            raise ValueError("unknown pattern method %r: use one of %s" % (self.method, ", ".join(PATTERN_METHODS)))
        object.__setattr__(self, "width", _positive_width(self.width, "pattern"))
        if self.level_set_start not in LEVEL_SET_STARTS:
            raise ValueError(
                "unknown level-set start %r: use one of %s" % (self.level_set_start, ", ".join(LEVEL_SET_STARTS))
            )

    def at_width(self, width):
        """The same pattern at another spacing."""
        return replace(self, width=width)


def pattern_on_face(
    face,
    width=None,
    mesh=None,
    max_edge_length=0.0,
    deflection=0.0,
    progress=None,
    heat=None,
    spec=None,
    coarse=None,
    **parameters,
):
    """A geodesic pattern on a base (a face, a shell or a mesh; see as_surface) at spacing
    ``width`` (mm): ``parameters`` are the fields of PatternSpec (method, uv, source_angle, angle,
    max_curves, tolerance, min_piece_length, alignment, source_edge, level_set_start, lambda_,
    nu, max_iterations, solver), or give a whole ``spec``. ``mesh``: a tessellation of the base
    to use (else made from max_edge_length and deflection); ``heat``: a HeatDistanceSolver on it
    to reuse; ``coarse``: the segmented level set's coarse_start_mesh to reuse;
    ``progress(fraction)`` returning False cancels (geopat.Cancelled).
    Returns a PatternResult with one shape on the base per curve or piece (a B-spline edge on a face).
    """
    if spec is None:
        spec = PatternSpec(width=width, **parameters)
    elif width is not None or parameters:
        raise ValueError("give the pattern as spec or as width and parameters, not both")
    return _pattern(as_surface(face), spec, mesh, max_edge_length, deflection, progress, heat, coarse)


MOST_CURVES = 100000  # the level set's bound on its levels, and the evolution's on its curves


def _resolvable(mesh, width):
    """Refuses a width at which the base would need more than MOST_CURVES curves (its diagonal over
    the width), before any method runs: a width of 1e-12 mm gave one curve by the evolution and 401
    rows after 7.5 s by the piecewise evolution, with no word."""
    v = numpy.asarray(mesh.vertices)
    diagonal = float(numpy.linalg.norm(v.max(axis=0) - v.min(axis=0)))
    if diagonal / width > MOST_CURVES:
        raise ValueError(
            "the pattern width %g mm is too small for this base: across its %.0f mm it would need about "
            "%.3g curves (at most %d): give a width of at least %.3g mm"
            % (width, diagonal, diagonal / width, MOST_CURVES, diagonal / MOST_CURVES)
        )


def _pattern(face, spec, mesh, max_edge_length, deflection, progress, heat, coarse):
    method, width = spec.method, float(spec.width)
    if mesh is None:
        mesh = face.tessellate(max_edge_length, deflection, progress=progress)
    _resolvable(mesh, width)
    start, direction, source_angle = _source(face, mesh, spec.uv, spec.source_angle, spec.source_edge)
    if method == "parallel transport":
        core = geopat.parallel_transport_pattern(mesh, start, direction, width, math.radians(spec.angle))
        rows, spacing, coverage, stop = [(c,) for c in core.curves], core.spacing, core.coverage, ""
    elif method == "evolution":
        core = geopat.evolution_pattern(mesh, start, direction, width, max_curves=int(spec.max_curves))
        pat = core.pattern
        rows, spacing, coverage, stop = [(c,) for c in pat.curves], pat.spacing, pat.coverage, core.stop_reason
    elif method == "piecewise evolution":
        core = geopat.piecewise_evolution_pattern(
            mesh,
            start,
            direction,
            width,
            tolerance=float(spec.tolerance),
            min_piece_length=float(spec.min_piece_length),
            alignment=float(spec.alignment),
            max_rows=int(spec.max_curves),
        )
        rows, spacing, coverage, stop = core.rows, core.spacing, core.coverage, core.stop_reason
    elif method == "level set":
        phi0 = level_set_start_field(mesh, start, direction, width, spec.level_set_start, heat, progress)
        core = geopat.level_set_pattern(
            mesh,
            phi0,
            width,
            lambda_=float(spec.lambda_),
            nu=float(spec.nu),
            solver=spec.solver,
            max_iterations=int(spec.max_iterations),
            progress=progress,
        )
        rows, spacing, coverage, stop = core.levels[0], core.spacing[0], core.coverage[0], _words(core.stop)
    else:
        if coarse is None:
            coarse = coarse_start_mesh(face, mesh, progress)
        core = geopat.segmented_level_set(
            mesh,
            direction,
            width,
            tolerance=float(spec.tolerance),
            lambda_=float(spec.lambda_),
            nu=float(spec.nu),
            max_iterations=int(spec.max_iterations),
            progress=progress,
            coarse=coarse,
            coarse_start_above=geopat.COARSE_START_ABOVE,
        )
        patches = core.patches
        areas = mesh.face_areas()
        patterned = [patch for patch in patches if patch.pattern.coverage]  # (a patch narrower than W has none)
        rows = [row for patch in patterned for row in patch.levels]
        spacing = [sp for patch in patterned for sp in patch.pattern.spacing[0]]
        coverage = sum(patch.pattern.coverage[0] * areas[patch.faces].sum() for patch in patterned) / areas.sum()
        stop = "%d patch%s" % (len(patches), "" if len(patches) == 1 else "es")
        if len(patterned) < len(patches):
            stop += " (%d narrower than the width: no curves)" % (len(patches) - len(patterned))
    if not mesh.boundary_loops():
        # Every method assumes a family of disjoint geodesics, which a closed surface does not
        # have: say so where the user reads the pattern's outcome.
        stop = "; ".join(r for r in (stop, "closed surface: the curves meet or wind round it") if r)
    rows = tuple(tuple(row) for row in rows)
    edges, uvs, edge_rows = _edges_on_face(face, mesh, rows)
    return PatternResult(
        spec=spec,
        method=method,
        rows=rows,
        spacing=tuple(spacing),
        coverage=float(coverage),
        stop_reason=stop,
        edges=tuple(edges),
        uv=tuple(uvs),
        edge_rows=tuple(edge_rows),
        mesh=mesh,
        source_angle=source_angle,
        core=core,
    )


def _words(stop):
    """A geopat.PatternStop in words: "iteration limit"."""
    return stop.name.replace("_", " ")


def default_uv(face):
    """A point of the base to start from: on a face the middle of its parameter range when that
    lies on the (trimmed) face, else the point of the face nearest to it in parameters (a ring,
    a face with a hole in the middle); on a shell the same on its first face; on a mesh its
    centre."""
    return as_surface(face).default_uv()


def _source(surface, mesh, uv, source_angle, source_edge=None, turn=0.0):
    """Start point, direction and angle (degrees from the reference direction) of a pattern's
    source geodesic: through ``uv`` (default: the middle of the base) at ``source_angle`` +
    ``turn`` (None: the longest extent), or the geodesic nearest to ``source_edge``."""
    if source_edge is not None:
        snapped = snap_to_geodesic(surface, source_edge, mesh)
        return snapped.start, snapped.direction, source_angle
    if uv is None:
        uv = surface.default_uv()
    uv = surface.check_uv(uv, "source")
    start = surface.start(mesh, uv, "source")
    if source_angle is None:
        source_angle = longest_direction(surface, uv, mesh)
    return start, surface.direction_at(uv, source_angle + turn), source_angle


def source_geodesic(surface, mesh, spec):
    """The points (N x 3, on the exact surface) of the source geodesic a PatternSpec starts from,
    traced both ways to the border: what a task panel previews while the source is placed."""
    start, direction, _angle = _source(surface, mesh, spec.uv, spec.source_angle, spec.source_edge)
    faces, bary = source_curve(mesh, start, direction)
    return numpy.asarray(mesh.exact_positions(faces, bary))


def _edges_on_face(surface, mesh, rows):
    """Shapes on the base, their uv and the row of each, of rows of curves (geopat.MeshCurve);
    curves too short for a shape are left out."""
    edges, uvs, edge_rows = [], [], []
    for r, row in enumerate(rows):
        for c in row:
            if len(c) < 2:
                continue
            faces, bary = c.faces, c.barycentric
            try:
                edges.append(surface.curve(mesh, faces, bary))
                uvs.append(surface.uv_of(mesh, faces, bary))
                edge_rows.append(r)
            except ValueError:  # a curve too short to make an edge
                continue
    return edges, uvs, edge_rows


@dataclass(frozen=True)
class WebResult:
    """A geodesic web on a base: the edges of each family, the nodes (curve crossings) as points on
    the exact surface, the crossing angles (degrees) and the core's geopat.WebResult."""

    family_edges: tuple  # per family: a tuple of shapes on the base
    nodes: tuple  # FreeCAD vectors
    mean_angle: float
    min_angle: float
    max_angle: float
    angle_std: float
    mesh: object
    core: object

    @property
    def final_energy(self):
        return self.core.fields.final.total

    def __repr__(self):
        return "<WebResult %s curves, %d nodes, crossing %.2f +- %.2f deg>" % (
            "+".join(str(len(e)) for e in self.family_edges),
            len(self.nodes),
            self.mean_angle,
            self.angle_std,
        )


@dataclass(frozen=True)
class WebSpec:
    """Everything that defines a geodesic web on a base, with its defaults: the one source of them
    for web_on_face, the GeodesicWeb object's properties and api.make_web (lengths in mm, angles in
    degrees). ``families`` (2 or 3) level-set families at spacing ``width`` optimised together so
    that they cross at ``angle`` (None: 90 for two families, 60 for three). Family i starts from
    the signed distance to the geodesic through ``uv`` (None: the base's middle) at
    ``source_angle`` + i * angle from u (None: along the longest extent). F = F_k + lambda_ F_Delta
    + nu F_w + angle_weight F_angle, at most ``max_iterations`` Gauss-Newton iterations."""

    width: float
    families: int = 2
    angle: float = None
    uv: tuple = None
    source_angle: float = None
    angle_weight: float = 1.0
    lambda_: float = 0.01
    nu: float = 1.0
    max_iterations: int = 100

    def __post_init__(self):
        if self.families not in (2, 3):
            raise ValueError("a geodesic web has 2 or 3 families (got %r)" % (self.families,))
        object.__setattr__(self, "width", _positive_width(self.width, "web"))

    @property
    def crossing_angle(self):
        """The angle the families cross at: ``angle``, or 90 for two families and 60 for three."""
        return float(self.angle) if self.angle else (90.0 if self.families == 2 else 60.0)


def web_on_face(
    face,
    width=None,
    mesh=None,
    max_edge_length=0.0,
    deflection=0.0,
    progress=None,
    heat=None,
    spec=None,
    **parameters,
):
    """A geodesic web on a base (a face, a shell or a mesh) at spacing ``width`` (mm):
    ``parameters`` are the fields of WebSpec (families, angle, uv, source_angle, angle_weight,
    lambda_, nu, max_iterations), or give a whole ``spec``. ``mesh``, ``heat``, ``progress`` as
    for pattern_on_face. The nodes are the crossings of curves of different families: the joints
    of a gridshell. Returns a WebResult."""
    if spec is None:
        spec = WebSpec(width=width, **parameters)
    elif width is not None or parameters:
        raise ValueError("give the web as spec or as width and parameters, not both")
    face = as_surface(face)
    width, angle, source_angle = spec.width, spec.crossing_angle, spec.source_angle
    if mesh is None:
        mesh = face.tessellate(max_edge_length, deflection, progress=progress)
    heat = heat or geopat.HeatDistanceSolver(mesh, progress=progress)
    phis = []
    for i in range(spec.families):
        start, direction, source_angle = _source(face, mesh, spec.uv, source_angle, turn=i * angle)
        phis.append(level_set_start_field(mesh, start, direction, float(width), "distance", heat))
    core = geopat.geodesic_web(
        mesh,
        phis,
        float(width),
        angle=math.radians(angle),
        angle_weight=float(spec.angle_weight),
        lambda_=float(spec.lambda_),
        nu=float(spec.nu),
        max_iterations=int(spec.max_iterations),
        progress=progress,
    )
    family_edges = tuple(tuple(_edges_on_face(face, mesh, levels)[0]) for levels in core.fields.levels)
    nf, nb = core.node_points
    from FreeCAD import Vector

    nodes = tuple(Vector(*p) for p in mesh.exact_positions(nf, nb)) if len(nf) else ()
    return WebResult(
        family_edges=family_edges,
        nodes=nodes,
        mean_angle=math.degrees(core.mean_angle),
        min_angle=math.degrees(core.min_angle),
        max_angle=math.degrees(core.max_angle),
        angle_std=math.degrees(core.angle_std),
        mesh=mesh,
        core=core,
    )


def level_set_start_field(mesh, start, direction, width, kind="distance", heat=None, progress=None):
    """The level-set method's initial field: "distance" (signed heat-method distance to the source
    geodesic, / width), "direction" (planes across the direction) or "random" (the thesis' start).
    ``progress`` can cancel the heat method's factorisation when ``heat`` is not given."""
    if kind == "distance":
        faces, bary = source_curve(mesh, start, direction)
        return geopat.distance_field(heat or geopat.HeatDistanceSolver(mesh, progress=progress), faces, bary, width)
    if kind == "direction":
        return geopat.direction_field(mesh, start, direction, width)
    if kind == "random":
        return geopat.random_field(mesh, width)
    raise ValueError("unknown level-set start %r: use one of %s" % (kind, ", ".join(LEVEL_SET_STARTS)))
