"""Geodesic patterns and webs on a base (a face, a shell or a mesh): every method of the core,
their curves as shapes on the base. Headless: Part, Mesh and geopat only."""

import math

import geopat

from .geodesics import longest_direction, snap_to_geodesic, source_curve
from .surfaces import as_surface

PATTERN_METHODS = ("parallel transport", "evolution", "piecewise evolution", "level set", "segmented level set")


LEVEL_SET_STARTS = ("distance", "direction", "random")
# The evolution methods' most rows to each side of the source: the default of pattern_on_face and
# of the GeodesicPattern object's MaxCurves (one source for both).
MAX_ROWS = 200


class PatternResult:
    """A geodesic pattern on a face: its curves as edges on the exact surface and its spacing."""

    def __init__(self, raw, edges, uvs):
        self.raw = raw  # dict from geopat.parallel_transport_pattern / evolution_pattern
        self.edges = edges  # Part.Edge per curve, ordered across the surface
        self.uv = uvs  # (N x 2) parameters per curve
        self.spacing = raw["spacing"]
        self.coverage = raw["coverage"]
        self.stop_reason = raw.get("stop_reason", "")
        hits = [sp for sp in self.spacing if sp["hits"] > 0]
        self.min_spacing = min((sp["min"] for sp in hits), default=float("nan"))
        self.max_spacing = max((sp["max"] for sp in hits), default=float("nan"))
        self.mean_spacing = (sum(sp["mean"] for sp in hits) / len(hits)) if hits else float("nan")
        self.mean_cv = (sum(sp["cv"] for sp in hits) / len(hits)) if hits else float("nan")

    def __repr__(self):
        return "<PatternResult %d curves, spacing %.4g..%.4g, coverage %.2f>" % (
            len(self.edges),
            self.min_spacing,
            self.max_spacing,
            self.coverage,
        )


def pattern_on_face(
    face,
    width,
    method="parallel transport",
    uv=None,
    source_angle=None,
    angle=90.0,
    mesh=None,
    max_edge_length=0.0,
    deflection=0.0,
    max_curves=MAX_ROWS,
    tolerance=0.05,
    min_piece_length=0.0,
    alignment=1.0,
    source_edge=None,
    level_set_start="distance",
    lambda_=0.01,
    nu=1.0,
    max_iterations=100,
    solver="gauss-newton",
    progress=None,
    heat=None,
):
    """A geodesic pattern on a face at spacing ``width`` (mm).

    method: "parallel transport" (geodesics leaving the source geodesic every ``width`` of its
    length at ``angle`` degrees to it), "evolution" (each next geodesic fitted to the points at
    distance ``width`` from the previous one) or "piecewise evolution" (rows of geodesic pieces,
    each within ``tolerance`` * width of those points; ``min_piece_length`` in mm, 0: 3 widths;
    breakpoints moved up to ``alignment`` * width to line up with the previous row's). The
    source geodesic runs through the face parameters ``uv`` (default: the middle of the face) at
    ``source_angle`` degrees from the u direction (default: along the face's longest extent);
    or, given ``source_edge`` (a Part.Edge drawn on the face), it is the geodesic nearest to it.

    "level set": the level sets of a scalar optimised (Gauss-Newton; ``solver`` "lbfgs" or
    "bobyqa" for comparison) for F = F_k + lambda_ F_Delta + nu F_w, started from the signed
    heat-method distance to the source geodesic (``level_set_start`` "distance"), from planes
    across the source direction ("direction") or at random ("random"). "segmented level set": a
    geodesic vector field from the source direction, the face cut into patches where one family
    no longer fits (spacing drift over one width above ``tolerance``), a level-set pattern on
    each. ``progress(fraction)`` returning False cancels (geopat.Cancelled).
    The base is a face, a shell or a mesh (see as_surface). Returns a PatternResult with one
    shape on the base per curve or piece (a B-spline edge on a face).
    """
    face = as_surface(face)
    if method not in PATTERN_METHODS:
        raise ValueError("unknown pattern method %r: use one of %s" % (method, ", ".join(PATTERN_METHODS)))
    if not width > 0:
        raise ValueError("the pattern width must be positive (got %r)" % (width,))
    if mesh is None:
        mesh = face.tessellate(max_edge_length, deflection)
    start, direction, source_angle = _source(face, mesh, uv, source_angle, source_edge)
    if method == "parallel transport":
        raw = geopat.parallel_transport_pattern(mesh, start, direction, float(width), math.radians(angle))
    elif method == "evolution":
        raw = geopat.evolution_pattern(mesh, start, direction, float(width), max_curves=int(max_curves))
    elif method == "piecewise evolution":
        raw = geopat.piecewise_evolution_pattern(
            mesh,
            start,
            direction,
            float(width),
            tolerance=float(tolerance),
            min_piece_length=float(min_piece_length),
            alignment=float(alignment),
            max_rows=int(max_curves),
        )
    elif method == "level set":
        phi0 = level_set_start_field(mesh, start, direction, float(width), level_set_start, heat)
        raw = geopat.level_set_pattern(
            mesh,
            phi0,
            float(width),
            lambda_=float(lambda_),
            nu=float(nu),
            solver=solver,
            max_iterations=int(max_iterations),
            progress=progress,
        )
        raw["rows"] = raw["levels"]
    else:
        raw = geopat.segmented_level_set(
            mesh,
            direction,
            float(width),
            tolerance=float(tolerance),
            lambda_=float(lambda_),
            nu=float(nu),
            max_iterations=int(max_iterations),
            progress=progress,
        )
        areas = mesh.face_areas()
        raw["rows"] = [row for patch in raw["patches"] for row in patch["levels"]]
        raw["spacing"] = [sp for patch in raw["patches"] for sp in patch["spacing"]]
        raw["coverage"] = sum(patch["coverage"] * areas[patch["faces"]].sum() for patch in raw["patches"]) / areas.sum()
        raw["stop_reason"] = "%d patch%s" % (raw["patch_count"], "" if raw["patch_count"] == 1 else "es")
    if "rows" in raw:
        raw["curves"] = [piece for row in raw["rows"] for piece in row]
    raw["source_angle"] = source_angle
    if not mesh.boundary_loops():
        # Every method assumes a family of disjoint geodesics, which a closed surface does not
        # have: say so where the user reads the pattern's outcome.
        raw["stop_reason"] = "; ".join(
            r for r in (raw.get("stop_reason", ""), "closed surface: the curves meet or wind round it") if r
        )
    edges, uvs = _edges_on_face(face, mesh, raw["curves"])
    result = PatternResult(raw, edges, uvs)
    result.mesh = mesh  # the tessellation its curves (faces, barycentric) refer to
    return result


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
        return snapped["start"], snapped["direction"], source_angle
    if uv is None:
        uv = surface.default_uv()
    uv = surface.check_uv(uv, "source")
    start = surface.start(mesh, uv, "source")
    if source_angle is None:
        source_angle = longest_direction(surface, uv, mesh)
    return start, surface.direction_at(uv, source_angle + turn), source_angle


def _edges_on_face(surface, mesh, curves):
    """Shapes on the base (and their uv) of curves given as (faces, barycentric)."""
    edges, uvs = [], []
    for faces, bary in curves:
        if len(faces) < 2:
            continue
        try:
            edges.append(surface.curve(mesh, faces, bary))
            uvs.append(surface.uv_of(mesh, faces, bary))
        except ValueError:  # a curve too short to make an edge
            continue
    return edges, uvs


class WebResult:
    """A geodesic web on a face: the edges of each family, the nodes (curve crossings) as points
    on the exact surface, and the crossing angles (degrees)."""

    def __init__(self, raw, family_edges, nodes):
        self.raw = raw
        self.family_edges = family_edges
        self.nodes = nodes
        self.mean_angle = math.degrees(raw["mean_angle"])
        self.min_angle = math.degrees(raw["min_angle"])
        self.max_angle = math.degrees(raw["max_angle"])
        self.angle_std = math.degrees(raw["angle_std"])

    def __repr__(self):
        return "<WebResult %s curves, %d nodes, crossing %.2f +- %.2f deg>" % (
            "+".join(str(len(e)) for e in self.family_edges),
            len(self.nodes),
            self.mean_angle,
            self.angle_std,
        )


def web_on_face(
    face,
    width,
    families=2,
    angle=None,
    uv=None,
    source_angle=None,
    mesh=None,
    angle_weight=1.0,
    lambda_=0.01,
    nu=1.0,
    max_iterations=100,
    max_edge_length=0.0,
    deflection=0.0,
    progress=None,
    heat=None,
):
    """A geodesic web on a face: ``families`` (2 or 3) level-set families at spacing ``width`` (mm)
    optimised together so that they cross at ``angle`` degrees (default 90 for two families, 60
    for three). Family i starts from the signed distance to the geodesic through ``uv`` at
    ``source_angle`` + i * angle degrees from u (None: along the longest extent). The nodes are
    the crossings of curves of different families: the joints of a gridshell. Returns a WebResult."""
    face = as_surface(face)
    if families not in (2, 3):
        raise ValueError("a geodesic web has 2 or 3 families (got %r)" % (families,))
    if not width > 0:
        raise ValueError("the web width must be positive (got %r)" % (width,))
    if angle is None:
        angle = 90.0 if families == 2 else 60.0
    if mesh is None:
        mesh = face.tessellate(max_edge_length, deflection)
    heat = heat or geopat.HeatDistanceSolver(mesh)
    phis = []
    for i in range(families):
        start, direction, source_angle = _source(face, mesh, uv, source_angle, turn=i * float(angle))
        phis.append(level_set_start_field(mesh, start, direction, float(width), "distance", heat))
    raw = geopat.geodesic_web(
        mesh,
        phis,
        float(width),
        angle=math.radians(angle),
        angle_weight=float(angle_weight),
        lambda_=float(lambda_),
        nu=float(nu),
        max_iterations=int(max_iterations),
        progress=progress,
    )
    family_edges = [
        _edges_on_face(face, mesh, [p for level in fam["levels"] for p in level])[0] for fam in raw["families"]
    ]
    nf, nb = raw["nodes"]["points"]
    from FreeCAD import Vector

    nodes = [Vector(*p) for p in mesh.exact_positions(nf, nb)] if len(nf) else []
    return WebResult(raw, family_edges, nodes)


def level_set_start_field(mesh, start, direction, width, kind="distance", heat=None):
    """The level-set method's initial field: "distance" (signed heat-method distance to the source
    geodesic, / width), "direction" (planes across the direction) or "random" (the thesis' start)."""
    if kind == "distance":
        faces, bary = source_curve(mesh, start, direction)
        return geopat.distance_field(heat or geopat.HeatDistanceSolver(mesh), faces, bary, width)
    if kind == "direction":
        return geopat.direction_field(mesh, start, direction, width)
    if kind == "random":
        return geopat.random_field(mesh, width)
    raise ValueError("unknown level-set start %r: use one of %s" % (kind, ", ".join(LEVEL_SET_STARTS)))
