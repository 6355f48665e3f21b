"""Geodesics on a base (a face, a shell or a mesh; see surfaces): tessellation, straightest and
shortest geodesics, source curves, the longest direction, the geodesic nearest to a drawn curve.
Headless: Part, Mesh and geopat only."""

from dataclasses import dataclass

import numpy

import geopat

from .surfaces import MeshSurface, as_surface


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


@dataclass(frozen=True)
class GeodesicResult:
    """A traced geodesic: the core's trace (a geopat.Trace, or a JoinedTrace of two), its points
    on the exact surface and its shape on the base."""

    trace: object
    uv: object  # N x 2 surface parameters of the polyline points
    points: object  # N x 3 points on the exact surface
    edge: object  # Part.Edge: B-spline lying on the face's surface (a wire on a shell)

    @property
    def length(self):
        return self.trace.length

    @property
    def stop(self):
        return self.trace.stop

    @property
    def crossings(self):
        return self.trace.crossings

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
    import math

    import numpy as np

    surface = as_surface(face)
    if not length > 0:
        raise ValueError("length must be positive (got %r)" % (length,))
    if not math.isfinite(angle):
        raise ValueError("angle must be a finite number of degrees (got %r)" % (angle,))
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
        trace = JoinedTrace(back, trace)
    return GeodesicResult(
        trace, surface.uv_of(mesh, faces, bary), mesh.exact_positions(faces, bary), surface.curve(mesh, faces, bary)
    )


@dataclass(frozen=True)
class JoinedTrace:
    """Two traces from one start, backwards and forwards, seen as one."""

    back: object  # geopat.Trace
    forward: object

    @property
    def length(self):
        return self.back.length + self.forward.length

    @property
    def crossings(self):
        return self.back.crossings + self.forward.crossings

    @property
    def stop(self):
        b, f = self.back.stop, self.forward.stop
        return b if b == f else "%s/%s" % (b, f)


@dataclass(frozen=True)
class ShortestResult:
    """A shortest geodesic between two points of a base: the core's geopat.ShortestPath and its shape."""

    path: object  # geopat.ShortestPath
    uv: object  # N x 2 surface parameters of the polyline points
    points: object  # N x 3 points on the exact surface
    edge: object  # Part.Edge: B-spline lying on the face's surface

    @property
    def length(self):
        return self.path.length

    @property
    def iterations(self):
        return self.path.iterations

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
    faces, bary = path.faces, path.barycentric
    return ShortestResult(
        path, surface.uv_of(mesh, faces, bary), mesh.exact_positions(faces, bary), surface.curve(mesh, faces, bary)
    )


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
    back = geopat.trace_geodesic(
        mesh, start, -numpy.asarray(direction, dtype=float), length=float(max_length), stop_when_closed=True
    )
    faces = numpy.concatenate([back.faces[::-1], fwd.faces[1:]])
    bary = numpy.concatenate([back.barycentric[::-1], fwd.barycentric[1:]])
    return faces, bary


def _diagonal(mesh):
    V = mesh.vertices
    return float(numpy.linalg.norm(V.max(axis=0) - V.min(axis=0)))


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
        length = sum(
            geopat.trace_geodesic(mesh, start, s * d, length=limit, stop_when_closed=True).length for s in (1.0, -1.0)
        )
        if length > best:
            best, best_angle = length, a
    return best_angle


def snap_to_geodesic(face, edge, mesh=None, samples=60):
    """The geodesic of a base nearest to an edge or curve drawn on it (a Part.Edge, projected
    onto the base): a geopat.GeodesicFit (start, direction, curve, rms in mm)."""
    surface = as_surface(face)
    if mesh is None:
        mesh = surface.tessellate()
    pts = numpy.array([(p.x, p.y, p.z) for p in edge.discretize(Number=int(samples))])
    return geopat.fit_geodesic(mesh, surface.project_points(pts, mesh))
