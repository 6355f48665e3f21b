"""Python API of the Geodesic Patterns workbench (headless: no GUI needed).

Typical use in the FreeCAD console or a script::

    from freecad.geodesic_patterns import api
    obj = api.make_geodesic(doc.getObject("Roof"), "Face1", uv=(0.5, 0.5), angle=30, length=20000)
    doc.recompute()
    obj.Shape            # a B-spline edge lying on the exact surface
    obj.TracedLength, obj.StopReason

Lower level, without document objects::

    mesh = api.mesh_from_face(face, max_edge_length=500)
    result = api.trace_on_face(face, (0.5, 0.5), angle=30, length=20000, mesh=mesh)
    result.edge, result.points, result.stop
"""

import math

import numpy

import geopat

from .compute.surfaces import FaceSurface, MeshSurface, ShellSurface, Surface, as_surface, edge_on_face

__all__ = [
    "as_surface",
    "Surface",
    "FaceSurface",
    "ShellSurface",
    "MeshSurface",
    "GeodesicResult",
    "mesh_from_face",
    "mesh_from_mesh_object",
    "direction_at",
    "trace_on_face",
    "edge_on_face",
    "make_geodesic",
    "shortest_on_face",
    "make_shortest_geodesic",
    "make_example_roof",
    "PATTERN_METHODS",
    "LEVEL_SET_STARTS",
    "WebResult",
    "web_on_face",
    "make_web",
    "level_set_start_field",
    "source_curve",
    "make_panels",
    "make_flat_panels",
    "make_admissibility",
    "make_admissible",
    "make_nesting",
    "export_dxf",
    "export_schedule",
    "pattern_on_face",
    "make_pattern",
    "longest_direction",
    "snap_to_geodesic",
]


def mesh_from_face(face, max_edge_length=0.0, deflection=0.0):
    """Tessellates a base in the core and returns a ``geopat.SurfaceMesh``: a Part face, a shell
    (a shape, or a list of faces of one shape, joined along their shared edges) or a FreeCAD mesh
    (used as it is).

    The mesh of a face or shell keeps (u, v) per triangle corner and the exact surface (one chart
    per face), so every surface point maps back onto it. ``max_edge_length`` (mm, 0: the
    diagonal / 50) and ``deflection`` (mm, 0: no chord limit) control the size of the triangles.
    """
    return as_surface(face).tessellate(max_edge_length, deflection)


def mesh_from_mesh_object(mesh):
    """A ``geopat.SurfaceMesh`` from a FreeCAD Mesh (a ``Mesh.Mesh`` or a Mesh::Feature)."""
    return MeshSurface(getattr(mesh, "Mesh", mesh)).tessellate()


def direction_at(face, uv, angle):
    """The unit tangent at parameters ``uv`` at ``angle`` degrees from the base's reference
    direction (a face's u direction), counter-clockwise about its outward normal."""
    return as_surface(face).direction_at(uv, angle)


class GeodesicResult:
    """A traced geodesic: the core's trace, its points on the exact surface and its edge."""

    def __init__(self, trace, uv, points, edge):
        self.trace = trace
        self.uv = uv              # N x 2 surface parameters of the polyline points
        self.points = points      # N x 3 points on the exact surface
        self.edge = edge          # Part.Edge: B-spline lying on the face's surface
        self.length = trace.length
        self.stop = trace.stop
        self.crossings = trace.crossings

    def __repr__(self):
        return "<GeodesicResult length %.6g, %d points, stop %s>" % (self.length, len(self.points), self.stop)


def trace_on_face(face, uv, angle, length, mesh=None, max_edge_length=0.0, deflection=0.0, both_ways=False):
    """Traces the straightest geodesic on a base (a face, a shell or a mesh; see as_surface) from
    parameters ``uv`` at ``angle`` degrees from the reference direction (a face's u), for
    ``length`` mm (it stops earlier at the boundary). With ``both_ways`` it is also traced
    backwards for ``length`` and the two halves are joined.

    Returns a GeodesicResult whose edge lies on the base: a B-spline edge on a face, a wire of
    one edge per face on a shell, a polyline on a mesh. Pass ``mesh`` (from mesh_from_face) to
    reuse a tessellation across calls.
    """
    import numpy as np

    surface = as_surface(face)
    if not length > 0:
        raise ValueError("length must be positive (got %r)" % (length,))
    if mesh is None:
        mesh = surface.tessellate(max_edge_length, deflection)
    uv = surface.check_uv(uv, "start")
    direction = surface.direction_at(uv, angle)
    start = surface.start(mesh, uv)
    trace = geopat.trace_geodesic(mesh, start, direction, length=float(length))
    faces, bary = trace.faces, trace.barycentric
    if both_ways:
        back = geopat.trace_geodesic(mesh, start, -direction, length=float(length))
        faces = np.concatenate([back.faces[::-1], faces[1:]])
        bary = np.vstack([back.barycentric[::-1], bary[1:]])
        trace = _JoinedTrace(back, trace)
    return GeodesicResult(trace, surface.uv_of(mesh, faces, bary), mesh.exact_positions(faces, bary),
                          surface.curve(mesh, faces, bary))


class _JoinedTrace:
    """Two traces from one start, backwards and forwards, seen as one."""

    def __init__(self, back, forward):
        self.length = back.length + forward.length
        self.crossings = back.crossings + forward.crossings
        self.stop = back.stop if back.stop == forward.stop else "%s/%s" % (back.stop, forward.stop)
        self.back, self.forward = back, forward


class ShortestResult:
    """A shortest geodesic between two points of a face: the core's path and its edge."""

    def __init__(self, path, uv, points, edge):
        self.path = path          # dict from geopat.ShortestPathSolver.solve
        self.uv = uv              # N x 2 surface parameters of the polyline points
        self.points = points      # N x 3 points on the exact surface
        self.edge = edge          # Part.Edge: B-spline lying on the face's surface
        self.length = path["length"]
        self.iterations = path["iterations"]

    def __repr__(self):
        return "<ShortestResult length %.6g, %d points>" % (self.length, len(self.points))


def shortest_on_face(face, uv_a, uv_b, mesh=None, solver=None, max_edge_length=0.0, deflection=0.0):
    """The locally shortest geodesic on a base (a face, a shell or a mesh) between the points at
    parameters ``uv_a`` and ``uv_b``, with its shape on the base. Pass ``mesh`` (from
    mesh_from_face) and ``solver`` (a geopat.ShortestPathSolver on it) to reuse them."""
    surface = as_surface(face)
    ua = surface.check_uv(uv_a, "start")
    ub = surface.check_uv(uv_b, "end")
    if mesh is None:
        mesh = surface.tessellate(max_edge_length, deflection)
    if solver is None:
        solver = geopat.ShortestPathSolver(mesh)
    path = solver.solve(surface.start(mesh, ua), surface.start(mesh, ub, "end"))
    faces, bary = path["faces"], path["barycentric"]
    return ShortestResult(path, surface.uv_of(mesh, faces, bary), mesh.exact_positions(faces, bary),
                          surface.curve(mesh, faces, bary))


def make_shortest_geodesic(base, sub_name="Face1", uv_a=None, uv_b=None, point_a=None, point_b=None, doc=None,
                           name="ShortestGeodesic"):
    """Creates a parametric ShortestGeodesic object on face ``sub_name`` of ``base`` between two
    points, each given as parameters (uv_a, uv_b) or as 3D points on the base (point_a,
    point_b, projected onto it). The base: ``sub_name`` a face of ``base`` ("Face1"), a list of faces of its shape (a shell,
    joined along shared edges; (u, v) on the first), or None for the whole shape; a Mesh object
    as ``base`` (sub_name ignored) is used as it is. Returns the object; call doc.recompute() to compute it."""
    from .features.shortest import create_shortest_geodesic

    return create_shortest_geodesic(base, sub_name, uv_a=uv_a, uv_b=uv_b, point_a=point_a, point_b=point_b,
                                    doc=doc, name=name)


PATTERN_METHODS = ("parallel transport", "evolution", "piecewise evolution", "level set", "segmented level set")
LEVEL_SET_STARTS = ("distance", "direction", "random")


class PatternResult:
    """A geodesic pattern on a face: its curves as edges on the exact surface and its spacing."""

    def __init__(self, raw, edges, uvs):
        self.raw = raw              # dict from geopat.parallel_transport_pattern / evolution_pattern
        self.edges = edges          # Part.Edge per curve, ordered across the surface
        self.uv = uvs               # (N x 2) parameters per curve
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
            len(self.edges), self.min_spacing, self.max_spacing, self.coverage)


def snap_to_geodesic(face, edge, mesh=None, samples=60):
    """The geodesic of a base nearest to an edge or curve drawn on it (a Part.Edge, projected
    onto the base): a dict with start, direction, curve and rms (mm) from geopat.fit_geodesic."""
    surface = as_surface(face)
    if mesh is None:
        mesh = surface.tessellate()
    pts = numpy.array([(p.x, p.y, p.z) for p in edge.discretize(Number=int(samples))])
    return geopat.fit_geodesic(mesh, surface.project_points(pts, mesh))


def pattern_on_face(face, width, method="parallel transport", uv=None, source_angle=None, angle=90.0, mesh=None,
                    max_edge_length=0.0, deflection=0.0, max_curves=1000, tolerance=0.05, min_piece_length=0.0,
                    alignment=1.0, source_edge=None, level_set_start="distance", lambda_=0.01, nu=1.0,
                    max_iterations=100, solver="gauss-newton", progress=None, heat=None):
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
        raw = geopat.piecewise_evolution_pattern(mesh, start, direction, float(width), tolerance=float(tolerance),
                                                 min_piece_length=float(min_piece_length),
                                                 alignment=float(alignment), max_rows=int(max_curves))
    elif method == "level set":
        phi0 = level_set_start_field(mesh, start, direction, float(width), level_set_start, heat)
        raw = geopat.level_set_pattern(mesh, phi0, float(width), lambda_=float(lambda_), nu=float(nu),
                                       solver=solver, max_iterations=int(max_iterations), progress=progress)
        raw["rows"] = raw["levels"]
    else:
        raw = geopat.segmented_level_set(mesh, direction, float(width), tolerance=float(tolerance),
                                         lambda_=float(lambda_), nu=float(nu), max_iterations=int(max_iterations),
                                         progress=progress)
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
            r for r in (raw.get("stop_reason", ""), "closed surface: the curves meet or wind round it") if r)
    edges, uvs = _edges_on_face(face, mesh, raw["curves"])
    return PatternResult(raw, edges, uvs)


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
            "+".join(str(len(e)) for e in self.family_edges), len(self.nodes), self.mean_angle, self.angle_std)


def web_on_face(face, width, families=2, angle=None, uv=None, source_angle=None, mesh=None, angle_weight=1.0,
                lambda_=0.01, nu=1.0, max_iterations=100, max_edge_length=0.0, deflection=0.0, progress=None,
                heat=None):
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
    raw = geopat.geodesic_web(mesh, phis, float(width), angle=math.radians(angle), angle_weight=float(angle_weight),
                              lambda_=float(lambda_), nu=float(nu), max_iterations=int(max_iterations),
                              progress=progress)
    family_edges = [_edges_on_face(face, mesh, [p for level in fam["levels"] for p in level])[0]
                    for fam in raw["families"]]
    nf, nb = raw["nodes"]["points"]
    from FreeCAD import Vector

    nodes = [Vector(*p) for p in mesh.exact_positions(nf, nb)] if len(nf) else []
    return WebResult(raw, family_edges, nodes)


def make_web(base, sub_name="Face1", width=1000.0, families=2, angle=None, uv=None, source_angle=0.0, point=None,
             doc=None, name="GeodesicWeb"):
    """Creates a parametric GeodesicWeb object on face ``sub_name`` of ``base``; see web_on_face.
    The first source passes through ``uv`` or the 3D ``point`` on the base. The base: ``sub_name`` a face of ``base`` ("Face1"), a list of faces of its shape (a shell,
    joined along shared edges; (u, v) on the first), or None for the whole shape; a Mesh object
    as ``base`` (sub_name ignored) is used as it is.
    Returns the object; call doc.recompute()."""
    from .features.web import create_web

    return create_web(base, sub_name, width=width, families=families, angle=angle, uv=uv,
                      source_angle=source_angle, point=point, doc=doc, name=name)


def make_panels(pattern, method="binormal", panel_width=0.0, min_ruling_angle=20.0, tolerance=0.1, doc=None,
                name="Panels"):
    """Creates a parametric Panels object along a GeodesicPattern object: "binormal" (rectifying
    developables, ``panel_width`` wide, 0: the pattern's width) or "tangent developable" (thesis
    Algorithm 5). One B-spline ruled face per panel within ``tolerance``; gaps, overlaps and
    offsets from the surface as results. Returns the object; call doc.recompute()."""
    from .features.panels import create_panels

    return create_panels(pattern, method=method, panel_width=panel_width, min_ruling_angle=min_ruling_angle,
                         tolerance=tolerance, doc=doc, name=name)


def make_flat_panels(panels_obj, spacing=0.0, doc=None, name="FlatPanels"):
    """Creates a parametric FlatPanels object: the exact developments of a Panels object side by
    side in the XY plane (outline, centreline and ruling marks, labels at LabelPositions)."""
    from .features.panels import create_flat_panels

    return create_flat_panels(panels_obj, spacing=spacing, doc=doc, name=name)


def make_admissibility(panels_obj, material="Timber", thickness=0.0, doc=None, name="Admissibility"):
    """Creates a parametric Admissibility object checking every panel of a Panels object against
    a material (Resources/materials/materials.json, a user file, or MaterialsFile): |K|max,
    rho_min, edge strain, d_max = 2 rho_min C, bending, shear, utilisation. The table (the
    thesis' Tab. 2 with the stresses) goes to a Spreadsheet object (its Table property)."""
    from .features.admissibility import create_admissibility

    return create_admissibility(panels_obj, material=material, thickness=thickness, doc=doc, name=name)


def make_admissible(admissibility_obj):
    """Recomputes the pattern and panels of an Admissibility object at the largest width that
    passes and returns that width (mm); ValueError when no width can pass."""
    from .features.admissibility import make_admissible as run

    return run(admissibility_obj)


def make_nesting(flat_panels, board_length=6000.0, board_width=2000.0, kerf=5.0, stock_length=0.0, doc=None,
                 name="Nesting"):
    """Creates a parametric Nesting object: the flat planks of a FlatPanels object cut into pieces
    no longer than ``stock_length`` (0: the board length less two kerfs) and placed onto boards
    (first-fit decreasing on shelves). Results: Boards, Pieces, Yield, PieceLabels."""
    from .features.nesting import create_nesting

    return create_nesting(flat_panels, board_length=board_length, board_width=board_width, kerf=kerf,
                          stock_length=stock_length, doc=doc, name=name)


def export_dxf(nesting, path, per_board=False):
    """Writes the nested boards of a Nesting object as DXF (layers CUT, MARK, TEXT; lines,
    polylines and text only); one file per board with ``per_board``. Returns the paths."""
    from . import export

    return export.write_dxf(path, nesting.Proxy.nested_boards(nesting), per_board=per_board)


def export_schedule(nesting, path, admissibility=None):
    """Writes the CSV schedule of a Nesting object's panels (ID, length, widths, area, material,
    utilisation, pieces, boards). Returns the path."""
    from . import export

    flat = nesting.Source
    pan = flat.Source
    res = pan.Proxy.panels_result(pan)
    material, util = "", None
    if admissibility is not None:
        material = admissibility.Material
        util = [r["utilisation"] for r in admissibility.Proxy.result.rows]
    pieces = [p for b in nesting.Proxy.nested_boards(nesting) for p in b.pieces]
    return export.write_schedule_csv(path, export.schedule_rows(res.ids, res.flats, pieces, material, util))


def source_curve(mesh, start, direction, max_length=None):
    """The geodesic through ``start`` along ``direction``, traced both ways to the boundary, as
    (faces, barycentric) arrays running along ``direction``. It stops where it closes on itself
    (traced once round, from the start) and after ``max_length`` each way (default: four times
    the mesh's bounding-box diagonal, which bounds it on closed surfaces)."""
    if max_length is None:
        max_length = 4.0 * _diagonal(mesh)
    fwd = geopat.trace_geodesic(mesh, start, direction, length=float(max_length), stop_when_closed=True)
    if fwd.stop == "closed":
        return fwd.faces, fwd.barycentric
    back = geopat.trace_geodesic(mesh, start, -numpy.asarray(direction, dtype=float), length=float(max_length),
                                 stop_when_closed=True)
    faces = numpy.concatenate([back.faces[::-1], fwd.faces[1:]])
    bary = numpy.concatenate([back.barycentric[::-1], fwd.barycentric[1:]])
    return faces, bary


def _diagonal(mesh):
    V = mesh.vertices
    return float(numpy.linalg.norm(V.max(axis=0) - V.min(axis=0)))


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


def longest_direction(face, uv, mesh, samples=18):
    """The direction (degrees from the base's reference direction) of the longest geodesic
    through the parameters ``uv``, both ways to the boundary: the base's longest extent there."""
    surface = as_surface(face)
    start = surface.start(mesh, uv)
    best, best_angle = -1.0, 0.0
    limit = 4.0 * _diagonal(mesh)
    for k in range(samples):
        a = 180.0 * k / samples
        d = surface.direction_at(uv, a)
        # bounded (and stopped where it closes) so that closed faces do not trace for ever
        length = sum(geopat.trace_geodesic(mesh, start, s * d, length=limit, stop_when_closed=True).length
                     for s in (1.0, -1.0))
        if length > best:
            best, best_angle = length, a
    return best_angle


def make_pattern(base, sub_name="Face1", width=1000.0, method="parallel transport", uv=None, source_angle=0.0,
                 angle=90.0, tolerance=0.05, point=None, doc=None, name="GeodesicPattern"):
    """Creates a parametric GeodesicPattern object on face ``sub_name`` of ``base``; see
    pattern_on_face for the parameters. The source passes through ``uv`` or the 3D ``point`` on
    the base. The base: ``sub_name`` a face of ``base`` ("Face1"), a list of faces of its shape (a shell,
    joined along shared edges; (u, v) on the first), or None for the whole shape; a Mesh object
    as ``base`` (sub_name ignored) is used as it is. Returns the object; call doc.recompute()."""
    from .features.pattern import create_pattern

    return create_pattern(base, sub_name, width=width, method=method, uv=uv, source_angle=source_angle,
                          angle=angle, tolerance=tolerance, point=point, doc=doc, name=name)


def make_geodesic(base, sub_name="Face1", uv=None, angle=0.0, length=None, point=None, both_ways=False, doc=None,
                  name="Geodesic"):
    """Creates a parametric Geodesic object on face ``sub_name`` of object ``base``.

    Give the start either as parameters ``uv`` or as a 3D ``point`` on the base (projected
    onto it); by default the middle of the face's parameter range. The base: ``sub_name`` a face of ``base`` ("Face1"), a list of faces of its shape (a shell,
    joined along shared edges; (u, v) on the first), or None for the whole shape; a Mesh object
    as ``base`` (sub_name ignored) is used as it is. ``angle`` is in
    degrees from the face's u direction, ``length`` in mm (default: the face's diagonal);
    ``both_ways`` traces backwards too. Returns the new object; call doc.recompute().
    """
    from .features.geodesic import create_geodesic

    return create_geodesic(base, sub_name, uv=uv, angle=angle, length=length, point=point, both_ways=both_ways,
                           doc=doc, name=name)


def make_example_roof(doc, name="Roof"):
    """Adds the bundled example surface (a doubly curved B-spline roof) as a Part::Feature."""
    from . import examples

    obj = doc.addObject("Part::Feature", name)
    obj.Shape = examples.roof_face()
    return obj
