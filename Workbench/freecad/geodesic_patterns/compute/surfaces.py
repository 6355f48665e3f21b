"""What a computation runs on: one CAD face, a shell of faces sewn along shared edges, or a mesh.

Each kind gives the same services, so that every tracing, pattern and panel function takes any
of them (``as_surface`` makes one from a Part face, a shape, a list of faces or a FreeCAD mesh):

* ``tessellate(max_edge_length, deflection)``: the ``geopat.SurfaceMesh`` the core works on;
* start parameters ``(u, v)`` with ``check_uv``, ``point_at``, ``direction_at`` (an angle from
  the base's reference direction about its normal), ``default_uv`` and ``uv_of_point``;
* ``uv_of(mesh, faces, bary)`` and ``curve(mesh, faces, bary)``: a curve found on the mesh as
  parameters and as a Part shape that lies on the base.

What (u, v) means:

* a face: its surface parameters;
* a shell: the surface parameters of one of its faces, (u, v, k) on face k of the selection
  (k = 0, the first, when left out); curves run on across every face;
* a mesh: coordinates (mm) in the mesh's principal plane, from its area centroid along its
  longest extent (u) and across it (v); the point is where the line along the third axis
  through (u, v) meets the mesh (the hit farthest along that axis, which points to the side the
  mesh's normals face on average). Its reference direction is the u axis.
"""

import hashlib
import math

import numpy

import geopat


def as_surface(base):
    """The surface object for a Part.Face, a shape (its faces; one face gives a FaceSurface), a
    list of Part faces of one shape, a Mesh.Mesh or a Mesh feature; a surface object is returned
    as it is."""
    if isinstance(base, Surface):
        return base
    import Part

    if isinstance(base, Part.Face):
        return FaceSurface(base)
    mesh = getattr(base, "Mesh", None)
    if mesh is not None and hasattr(mesh, "Topology"):
        return MeshSurface(mesh)
    if hasattr(base, "Topology") and hasattr(base, "CountFacets"):
        return MeshSurface(base)
    if isinstance(base, (list, tuple)):
        faces = list(base)
        if not faces or not all(isinstance(f, Part.Face) for f in faces):
            raise ValueError("expected Part faces, got %r: pick faces of one shape" % (base,))
        return FaceSurface(faces[0]) if len(faces) == 1 else ShellSurface(faces)
    faces = getattr(base, "Faces", None)
    if faces is None:
        raise ValueError("cannot compute on %r: give a Part face, a shape with faces or a mesh" % (base,))
    if len(faces) == 0:
        raise ValueError("the shape has no faces: give a face, a shell or a mesh")
    if len(faces) == 1:
        return FaceSurface(faces[0])
    return ShellSurface(list(faces), shape=base)


class Surface:
    """The interface every kind of base implements (see the module's description)."""

    kind = "surface"

    def tessellate(self, max_edge_length=0.0, deflection=0.0, progress=None):
        """The geopat.SurfaceMesh; ``progress`` (fraction -> bool, asked with -1) can cancel it."""
        raise NotImplementedError

    def key(self):
        """A digest of the geometry: equal keys, equal tessellations (for caches)."""
        raise NotImplementedError

    @property
    def diagonal(self):
        raise NotImplementedError

    def check_uv(self, uv, what):
        raise NotImplementedError

    def point_at(self, uv):
        raise NotImplementedError

    def direction_at(self, uv, angle):
        raise NotImplementedError

    def default_uv(self):
        raise NotImplementedError

    def angle_towards(self, uv, point):
        """The direction at ``uv`` towards ``point`` (a 3D point, such as a click on the base), as
        the angle direction_at takes: degrees from the reference direction about the normal, of
        the point's offset projected onto the tangent plane there."""
        d = numpy.asarray(point, dtype=float) - numpy.asarray(self.point_at(uv), dtype=float)
        e0 = numpy.asarray(self.direction_at(uv, 0.0), dtype=float)
        e90 = numpy.asarray(self.direction_at(uv, 90.0), dtype=float)
        x, y = float(d @ e0), float(d @ e90)
        if not math.hypot(x, y) > 1e-9 * max(1.0, self.diagonal):
            raise ValueError("the point to aim at is the start point itself: click further away from it")
        return math.degrees(math.atan2(y, x))

    def uv_of_point(self, point):
        raise NotImplementedError

    def uv_of(self, mesh, faces, bary):
        raise NotImplementedError

    def curve(self, mesh, faces, bary, max_samples=400):
        raise NotImplementedError

    def project_points(self, points, mesh):
        """Points (N x 3) moved onto the base (for curves drawn near it)."""
        P = numpy.asarray(points, dtype=float).reshape(-1, 3)
        hits = [mesh.closest_point(p) for p in P]
        faces = numpy.array([f for f, _ in hits], dtype=numpy.int32)
        bary = numpy.array([b for _, b in hits], dtype=float).reshape(-1, 3)
        return mesh.exact_positions(faces, bary)

    def start(self, mesh, uv, what="start"):
        """The surface point (face, barycentric) of the mesh at parameters ``uv``."""
        p = self.point_at(self.check_uv(uv, what))
        return mesh.point_with_exact_position(tuple(float(x) for x in p))


def _tangent_direction(reference, normal, angle):
    """The unit tangent at ``angle`` degrees from ``reference`` (projected onto the tangent plane)
    counter-clockwise about ``normal``."""
    n = numpy.asarray(normal, dtype=float)
    n = n / numpy.linalg.norm(n)
    t = numpy.asarray(reference, dtype=float)
    t = t - n * numpy.dot(t, n)
    norm = numpy.linalg.norm(t)
    if not norm > 1e-12:
        raise ValueError("the reference direction is normal to the surface here: pick another start point")
    t /= norm
    a = math.radians(angle)
    return math.cos(a) * t + math.sin(a) * numpy.cross(n, t)


class _OnAFace(Surface):
    """Start parameters (u, v) on a face of ``self.faces``: (u, v) on the first, (u, v, k) on face
    k of a shell; the reference direction is that face's u direction."""

    faces = ()

    def _face_and_uv(self, uv, what="start"):
        k = int(uv[2]) if len(uv) > 2 else 0
        if not 0 <= k < len(self.faces):
            raise ValueError(
                "%s face %d does not exist: the selection has %d face(s), numbered from 0" % (what, k, len(self.faces))
            )
        return self.faces[k], k

    def check_uv(self, uv, what):
        face, k = self._face_and_uv(uv, what)
        u, v = check_face_uv(face, uv, what if len(self.faces) == 1 else "%s (on face %d of the selection)" % (what, k))
        return (u, v) if len(self.faces) == 1 else (u, v, k)

    def point_at(self, uv):
        face, _k = self._face_and_uv(uv)
        p = face.valueAt(float(uv[0]), float(uv[1]))
        return numpy.array([p.x, p.y, p.z])

    def direction_at(self, uv, angle):
        face, _k = self._face_and_uv(uv)
        return face_direction(face, uv, angle)

    def default_uv(self):
        uv = face_default_uv(self.faces[0])
        return uv if len(self.faces) == 1 else (uv[0], uv[1], 0)

    def uv_of_point(self, point):
        """The parameters of the base's point nearest to ``point`` (with its face's index on a shell)."""
        import FreeCAD
        import Part

        x = FreeCAD.Vector(*[float(c) for c in point])
        k = 0
        if len(self.faces) > 1:
            vertex = Part.Vertex(x)
            k = min(range(len(self.faces)), key=lambda i: self.faces[i].distToShape(vertex)[0])
        u, v = self.faces[k].Surface.parameter(x)
        return (u, v) if len(self.faces) == 1 else (u, v, k)

    def uv_of(self, mesh, faces, bary):
        """(u, v) of each point in the chart of its own face (a shell has one per face)."""
        return mesh.parameters(faces, bary)


class FaceSurface(_OnAFace):
    """One Part face: exact surface, (u, v) its own parameters, curves as B-spline edges on it."""

    kind = "face"

    def __init__(self, face):
        self.face = face
        self.faces = [face]

    def tessellate(self, max_edge_length=0.0, deflection=0.0, progress=None):
        _check_sizes(max_edge_length, deflection)
        return geopat.SurfaceMesh.from_brep(
            self.face.exportBrepToString(),
            max_edge_length=float(max_edge_length),
            deflection=float(deflection),
            progress=progress,
        )

    def key(self):
        return hashlib.sha1(self.face.exportBrepToString().encode()).hexdigest()

    @property
    def diagonal(self):
        return self.face.BoundBox.DiagonalLength

    def continued(self, margin):
        """The face's surface continued ``margin`` (model units, about) past its border on every side
        it does not close in, as an untrimmed FaceSurface: a B-spline or Bezier surface along its
        tangents (geopat.continued_face_brep), an analytic one by its own parameters past the
        rectangle of the face's (within the surface's bounds: a sphere's poles). The base of rows
        of planks beyond the border, cut back at it."""
        if not margin > 0 or not math.isfinite(margin):
            raise ValueError("the margin to continue the surface by must be positive (got %r)" % (margin,))
        # a B-spline or Bezier surface: OpenCASCADE continues it along its tangents (its own end
        # polynomials, evaluated past the knots, may bend away fast)
        brep = geopat.continued_face_brep(self.face.exportBrepToString(), float(margin), 1)
        if brep:
            import Part

            shape = Part.Shape()
            shape.importBrepFromString(brep)
            return FaceSurface(shape.Faces[0])
        surf = self.face.Surface
        u0, u1, v0, v1 = self.face.ParameterRange
        um, vm = 0.5 * (u0 + u1), 0.5 * (v0 + v1)

        def step(u, v, along_u):
            """The parameter step that moves about ``margin`` along u (or v) at (u, v)."""
            h = 1e-6 * ((u1 - u0) if along_u else (v1 - v0))
            a, b = surf.value(u, v), (surf.value(u + h, v) if along_u else surf.value(u, v + h))
            speed = (b - a).Length / h
            return margin / max(speed, 1e-300)

        # a direction the face closes in stays as it is; an analytic surface stays within its own
        # bounds (a sphere's poles); a B-spline's or Bezier's goes past its knots
        free = surf.TypeId in ("Part::GeomBSplineSurface", "Part::GeomBezierSurface")
        s0, s1, t0, t1 = surf.bounds()
        uc = surf.isUPeriodic() and u1 - u0 >= surf.UPeriod() - 1e-9
        vc = surf.isVPeriodic() and v1 - v0 >= surf.VPeriod() - 1e-9
        a0 = u0 if uc else u0 - step(u0, vm, True)
        a1 = u1 if uc else u1 + step(u1, vm, True)
        b0 = v0 if vc else v0 - step(um, v0, False)
        b1 = v1 if vc else v1 + step(um, v1, False)
        if not free:
            a0, a1, b0, b1 = max(a0, s0), min(a1, s1), max(b0, t0), min(b1, t1)
        if surf.isUPeriodic() and not uc:
            a0, a1 = max(a0, u1 - surf.UPeriod()), min(a1, u0 + surf.UPeriod())
        if surf.isVPeriodic() and not vc:
            b0, b1 = max(b0, v1 - surf.VPeriod()), min(b1, v0 + surf.VPeriod())
        return FaceSurface(surf.toShape(a0, a1, b0, b1))

    def curve(self, mesh, faces, bary, max_samples=400):
        return edge_on_face(self.face, mesh.parameters(faces, bary), max_samples)

    def project_points(self, points, mesh):
        out = []
        for p in numpy.asarray(points, dtype=float).reshape(-1, 3):
            import FreeCAD

            q = self.face.valueAt(*self.face.Surface.parameter(FreeCAD.Vector(*p)))
            out.append((q.x, q.y, q.z))
        return numpy.array(out)


class ShellSurface(_OnAFace):
    """Several faces of one shape, sewn along shared edges: one mesh with a chart per face; (u, v)
    are parameters of the first face; curves come back as a wire of B-spline edges, one per face
    they cross, meeting on the shared edges."""

    kind = "shell"

    def __init__(self, faces, shape=None):
        import Part

        if len(faces) < 2:
            raise ValueError("a shell needs at least two faces")
        if shape is None:
            # faces taken from one shape share their edges; a compound keeps that sharing
            shape = Part.Compound(faces)
        self.shape = shape
        all_faces = shape.Faces
        self.indices = []
        for f in faces:
            k = next((i for i, g in enumerate(all_faces) if g.isSame(f)), None)
            if k is None:
                raise ValueError("a face of the selection is not a face of the shape")
            self.indices.append(k)
        self.faces = [all_faces[k] for k in self.indices]
        self.face = self.faces[0]
        self._diagonal = Part.Compound(self.faces).BoundBox.DiagonalLength
        # how far off its own surface a point of a face may be: twice its edges' tolerance
        self._on_face_tolerance = [
            max(1e-7 * self._diagonal, 2 * max((e.Tolerance for e in f.Edges), default=0.0)) for f in self.faces
        ]

    def tessellate(self, max_edge_length=0.0, deflection=0.0, progress=None):
        _check_sizes(max_edge_length, deflection)
        return geopat.SurfaceMesh.from_brep(
            self.shape.exportBrepToString(),
            max_edge_length=float(max_edge_length),
            deflection=float(deflection),
            faces=list(self.indices),
            progress=progress,
        )

    def key(self):
        text = self.shape.exportBrepToString() + repr(self.indices)
        return hashlib.sha1(text.encode()).hexdigest()

    @property
    def diagonal(self):
        return self._diagonal

    def charts_of(self, mesh, faces):
        """The face of the selection (0-based) each point lies on."""
        return mesh.chart_of(faces)

    def curve(self, mesh, faces, bary, max_samples=400):
        """A wire of one B-spline edge per face crossed, consecutive edges meeting on the edge the
        two faces share (an edge when it stays on one face)."""
        import Part

        faces = numpy.asarray(faces, dtype=numpy.int32)
        bary = numpy.asarray(bary, dtype=float).reshape(-1, 3)
        uv = mesh.parameters(faces, bary)
        X = mesh.exact_positions(faces, bary)
        charts = mesh.chart_of(faces)
        runs = []  # (chart, list of uv rows)
        for i in range(len(faces)):
            if runs and runs[-1][0] == charts[i]:
                runs[-1][1].append(uv[i])
                continue
            if runs:
                # the crossing onto the next face: the point on the shared edge, in both charts
                a, b = runs[-1][0], charts[i]
                if self._on_face(b, X[i - 1]):
                    runs.append((b, [self._uv_on(b, X[i - 1], uv[i]), uv[i]]))
                    continue
                if self._on_face(a, X[i]):
                    runs[-1][1].append(self._uv_on(a, X[i], runs[-1][1][-1]))
                    runs.append((b, [uv[i]]))
                    continue
                mid = 0.5 * (X[i - 1] + X[i])
                runs[-1][1].append(self._uv_on(a, mid, runs[-1][1][-1]))
                runs.append((b, [self._uv_on(b, mid, uv[i]), uv[i]]))
                continue
            runs.append((charts[i], [uv[i]]))
        edges = []
        for chart, rows in runs:
            if len(rows) < 2:
                continue
            try:
                piece = edge_on_face(self.faces[chart], numpy.array(rows), max_samples)
            except ValueError:  # a corner cut on a face: too short to make an edge
                continue
            edges += piece.Edges
        if not edges:
            raise ValueError("the curve is too short to make an edge: give a longer length")
        if len(edges) == 1:
            return edges[0]
        try:
            return Part.Wire(edges)
        except Part.OCCError:
            return Part.Compound(edges)  # edges that do not quite meet (faces sewn with a gap)

    def _on_face(self, chart, x):
        """Does the 3D point x lie on the surface of face ``chart`` (within its edges' tolerance)?"""
        import FreeCAD

        surface = self.faces[chart].Surface
        q = FreeCAD.Vector(*[float(c) for c in x])
        return (surface.value(*surface.parameter(q)) - q).Length <= self._on_face_tolerance[chart]

    def _uv_on(self, chart, x, near):
        """The parameters of x on face ``chart``, the period chosen nearest to ``near``."""
        import FreeCAD

        s = self.faces[chart].Surface
        u, v = s.parameter(FreeCAD.Vector(*[float(c) for c in x]))
        if s.isUPeriodic():
            u += round((near[0] - u) / s.UPeriod()) * s.UPeriod()
        if s.isVPeriodic():
            v += round((near[1] - v) / s.VPeriod()) * s.VPeriod()
        return numpy.array([u, v])


def _triangles_of(mesh):
    """(V, F) of a FreeCAD mesh as its Topology gives them: through a PLY its own writer makes
    (ply.from_freecad), or from Topology (0.5-0.65 s at 400k triangles, a Python object per
    point) where that writer makes a PLY compute.ply does not read."""
    from . import ply

    try:
        return ply.from_freecad(mesh)
    except (ValueError, OSError):
        points, facets = mesh.Topology
        V = numpy.array([(p.x, p.y, p.z) for p in points], dtype=float).reshape(-1, 3)
        return V, numpy.array(facets, dtype=numpy.int64).reshape(-1, 3)


def _read_at_first_use(name, doc):
    """A MeshSurface attribute read from its FreeCAD mesh when first asked for."""

    def get(self):
        self._read_triangles()
        return getattr(self, name)

    return property(get, doc=doc)


class MeshSurface(Surface):
    """A FreeCAD mesh (an imported OBJ, STL, OFF): the core works on its triangles as they are;
    curves come back as polylines on the mesh; (u, v) are principal-plane coordinates (mm)."""

    kind = "mesh"

    def __init__(self, mesh, validate=True):
        """validate: read the triangles and build the core's mesh now, so that a bad mesh is refused
        at once; otherwise (a feature's base) at their first use, which is the feature's
        tessellation in the worker thread, where the window stays alive and Cancel reaches it (at
        256k triangles reading them takes 0.7 s, building the core's mesh 0.3 s more)."""
        self._source = mesh if validate else mesh.copy()  # (a copy: the document's may change); None once read
        self._key = None
        self._hits = {}  # (u, v) -> the hit: a call checks, places and orients one start point
        self._mesh = None
        if validate:
            self._mesh = geopat.SurfaceMesh(self.V, self.F)

    def _read_triangles(self):
        """V, F, the area-weighted centre and the principal axes, from the FreeCAD mesh."""
        if self._source is None:
            return
        V, F = _triangles_of(self._source)
        if len(F) == 0:
            raise ValueError("the mesh has no triangles")
        if F.max() >= len(V) or F.min() < 0:
            raise ValueError("the mesh names points it does not have")
        bad = numpy.flatnonzero(~numpy.isfinite(V).all(axis=1))
        if len(bad):  # (a NaN point made "the mesh has no area")
            raise ValueError(
                "the mesh has %d point(s) whose coordinates are not finite numbers (the first: point %d): "
                "repair the mesh (Mesh > Analyze > Evaluate and repair)" % (len(bad), bad[0])
            )
        a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
        cross = numpy.cross(b - a, c - a)
        area = 0.5 * numpy.linalg.norm(cross, axis=1)
        if not area.sum() > 0:
            raise ValueError("the mesh has no area")
        centres = (a + b + c) / 3.0
        w = area / area.sum()
        centre = (w[:, None] * centres).sum(axis=0)
        d = centres - centre
        cov = (w[:, None] * d).T @ d
        vals, vecs = numpy.linalg.eigh(cov)
        e1, e3 = vecs[:, 2], vecs[:, 0]
        normal = cross.sum(axis=0)
        if not vals[1] > 1e-9 * max(vals[2], 0.0) or vals[2] <= 0:
            # the triangles' centres span no plane (one triangle, or a row of them): the normal is
            # theirs, u along the largest spread or, with none, the first triangle's longest edge
            # (the eigenvectors of a covariance of rank < 2 point anywhere in its null space: the
            # default start of a one-triangle mesh was "beside the mesh")
            e3 = normal / numpy.linalg.norm(normal)
            edges = [b[0] - a[0], c[0] - b[0], a[0] - c[0]]
            along = e1 if vals[2] > 0 else max(edges, key=numpy.linalg.norm)
            along = along - numpy.dot(along, e3) * e3
            e1 = along / numpy.linalg.norm(along)
        if numpy.dot(normal, e3) < 0:
            e3 = -e3
        self._V, self._F, self._centre = V, F.astype(numpy.int32), centre
        self._axes = (e1, numpy.cross(e3, e1), e3)
        self._source = None

    V = _read_at_first_use("_V", "N x 3 points")
    F = _read_at_first_use("_F", "M x 3 triangles (int32)")
    centre = _read_at_first_use("_centre", "the area-weighted centre")
    axes = _read_at_first_use("_axes", "e1, e2 (the principal plane: u, v along them) and the normal e3")

    @property
    def mesh(self):
        """The core's mesh of the triangles (geopat.SurfaceMesh, which validates them)."""
        return self.tessellate()

    def tessellate(self, max_edge_length=0.0, deflection=0.0, progress=None):
        # a mesh is used as it is: its triangles are the surface
        _check_sizes(max_edge_length, deflection)
        if self._mesh is None:
            self._mesh = geopat.SurfaceMesh(self.V, self.F, progress=progress)
        return self._mesh

    def key(self):
        if self._key is None:
            self._key = hashlib.sha1(self.V.tobytes() + self.F.tobytes()).hexdigest()
        return self._key

    @property
    def diagonal(self):
        return float(numpy.linalg.norm(self.V.max(axis=0) - self.V.min(axis=0)))

    def check_uv(self, uv, what):
        u, v = float(uv[0]), float(uv[1])
        if not (math.isfinite(u) and math.isfinite(v)):
            raise ValueError("%s coordinates (%r, %r) must be finite" % (what, u, v))
        if self._hit(u, v) is None:
            raise ValueError(
                "%s coordinates (%g, %g) mm from the mesh's centre lie beside the mesh: pick a point "
                "on it (0, 0 is its centre)" % (what, u, v)
            )
        return u, v

    def _hit(self, u, v):
        """Where the line through (u, v) along the third axis meets the mesh (the farthest hit
        along it), or None; remembered for the last few (u, v)."""
        if (u, v) not in self._hits:
            if len(self._hits) > 16:
                self._hits.clear()
            self._hits[(u, v)] = self._cast(u, v)
        hit = self._hits[(u, v)]
        return None if hit is None else hit.copy()

    def _cast(self, u, v):
        """_hit without the memory: the line against every triangle at once."""
        e1, e2, e3 = self.axes
        o = self.centre + u * e1 + v * e2
        a, b, c = self.V[self.F[:, 0]], self.V[self.F[:, 1]], self.V[self.F[:, 2]]
        # Moeller-Trumbore, every triangle at once
        ab, ac = b - a, c - a
        p = numpy.cross(e3, ac)
        det = numpy.einsum("ij,ij->i", ab, p)
        ok = numpy.abs(det) > 1e-14 * numpy.einsum("ij,ij->i", ab, ab).clip(min=1e-300)
        inv = numpy.where(ok, 1.0 / numpy.where(ok, det, 1.0), 0.0)
        s = o - a
        bu = numpy.einsum("ij,ij->i", s, p) * inv
        q = numpy.cross(s, ab)
        bv = (q @ e3) * inv
        t = numpy.einsum("ij,ij->i", q, ac) * inv
        eps = 1e-9
        inside = ok & (bu >= -eps) & (bv >= -eps) & (bu + bv <= 1 + eps)
        if not inside.any():
            return None
        k = numpy.flatnonzero(inside)[numpy.argmax(t[inside])]
        return o + t[k] * e3

    def point_at(self, uv):
        x = self._hit(float(uv[0]), float(uv[1]))
        if x is None:
            raise ValueError("(%g, %g) lies beside the mesh" % (uv[0], uv[1]))
        return x

    def direction_at(self, uv, angle):
        f, _b = self.mesh.closest_point(tuple(float(c) for c in self.point_at(uv)))
        return _tangent_direction(self.axes[0], self.mesh.face_normals()[f], angle)

    def default_uv(self):
        return (0.0, 0.0) if self._hit(0.0, 0.0) is not None else self.uv_of_point(self.V[self.F[0]].mean(axis=0))

    def uv_of_point(self, point):
        d = numpy.asarray(point, dtype=float) - self.centre
        return float(numpy.dot(d, self.axes[0])), float(numpy.dot(d, self.axes[1]))

    def uv_of(self, mesh, faces, bary):
        X = mesh.exact_positions(faces, bary) - self.centre
        return numpy.column_stack([X @ self.axes[0], X @ self.axes[1]])

    def curve(self, mesh, faces, bary, max_samples=400):
        """The polyline of the curve's points: every segment lies in one triangle of the mesh."""
        import Part
        from FreeCAD import Vector

        X = mesh.exact_positions(faces, bary)
        keep = numpy.concatenate([[True], numpy.linalg.norm(numpy.diff(X, axis=0), axis=1) > 1e-9 * self.diagonal])
        X = X[keep]
        if len(X) < 2:
            raise ValueError("the curve is too short to make an edge: give a longer length")
        return Part.makePolygon([Vector(*map(float, p)) for p in X])


def _check_sizes(max_edge_length, deflection):
    if not (max_edge_length >= 0 and deflection >= 0):
        raise ValueError(
            "max_edge_length and deflection must be >= 0 (got %r, %r; 0 chooses automatically)"
            % (max_edge_length, deflection)
        )


def check_face_uv(face, uv, what):
    """(u, v) as floats, refused with a message when they lie off the (trimmed) face."""
    u, v = float(uv[0]), float(uv[1])
    u0, u1, v0, v1 = face.ParameterRange
    if not (u0 - 1e-9 <= u <= u1 + 1e-9 and v0 - 1e-9 <= v <= v1 + 1e-9):
        raise ValueError(
            "%s parameters (%g, %g) lie outside the face's range u in [%g, %g], v in [%g, %g]"
            % (what, u, v, u0, u1, v0, v1)
        )
    if not face.isPartOfDomain(u, v):
        raise ValueError("%s parameters (%g, %g) lie outside the trimmed face: pick a point on the face" % (what, u, v))
    return u, v


def face_direction(face, uv, angle):
    """The unit tangent at (u, v) at ``angle`` degrees from the face's u direction, counter-clockwise
    about the face's outward normal."""
    tu, _tv = face.tangentAt(uv[0], uv[1])
    n = face.normalAt(uv[0], uv[1])
    return _tangent_direction((tu.x, tu.y, tu.z), (n.x, n.y, n.z), angle)


def face_default_uv(face):
    """A point of the face to start from: the middle of its parameter range when that lies on
    the (trimmed) face, else the point of the face nearest to it in parameters (a ring, a face
    with a hole in the middle)."""
    u0, u1, v0, v1 = face.ParameterRange
    centre = (0.5 * (u0 + u1), 0.5 * (v0 + v1))
    if face.isPartOfDomain(*centre):
        return centre
    best, best_d = None, float("inf")
    n = 24
    for i in range(n + 1):
        for j in range(n + 1):
            u, v = u0 + (u1 - u0) * (0.02 + 0.96 * i / n), v0 + (v1 - v0) * (0.02 + 0.96 * j / n)
            d = ((u - centre[0]) / (u1 - u0)) ** 2 + ((v - centre[1]) / (v1 - v0)) ** 2
            if d < best_d and face.isPartOfDomain(u, v):
                best, best_d = (u, v), d
    if best is None:
        raise ValueError("found no point inside the face to start from: give the start parameters (uv)")
    return best


def seam_pieces(surface, uv):
    """The parameter polyline ``uv`` (N x 2) made continuous across the seams of a closed
    surface. A periodic direction is unwrapped (u + k * period: one piece, since the surface
    repeats); a closed direction that is not periodic (the parameter cannot run past its end)
    splits the polyline where it crosses the seam, at the crossing point. Returns the pieces."""
    uv = numpy.array(uv, dtype=float)
    u0, u1, v0, v1 = surface.bounds()
    if surface.isUPeriodic():
        uv[1:, 0] -= numpy.cumsum(numpy.round(numpy.diff(uv[:, 0]) / surface.UPeriod())) * surface.UPeriod()
    if surface.isVPeriodic():
        uv[1:, 1] -= numpy.cumsum(numpy.round(numpy.diff(uv[:, 1]) / surface.VPeriod())) * surface.VPeriod()
    pieces = [uv]
    for axis, periodic, closed, lo, hi in (
        (0, surface.isUPeriodic(), surface.isUClosed(), u0, u1),
        (1, surface.isVPeriodic(), surface.isVClosed(), v0, v1),
    ):
        if periodic or not closed or not (math.isfinite(lo) and math.isfinite(hi)):
            continue
        span = hi - lo
        split = []
        for piece in pieces:
            start = 0
            for k in range(1, len(piece)):
                step = piece[k, axis] - piece[k - 1, axis]
                if abs(step) <= 0.5 * span:
                    continue
                # crossing the seam: from near one end of the range to near the other
                a, b = piece[k - 1].copy(), piece[k].copy()
                end_a, end_b = (hi, lo) if step < 0 else (lo, hi)
                b_near = b.copy()
                b_near[axis] += span if step < 0 else -span  # b seen from a's side of the seam
                t = (end_a - a[axis]) / (b_near[axis] - a[axis]) if b_near[axis] != a[axis] else 0.5
                cross = a + t * (b_near - a)
                first = numpy.vstack([piece[start:k], cross[None, :]])
                first[-1, axis] = end_a
                split.append(first)
                piece = piece.copy()
                head = cross.copy()
                head[axis] = end_b
                piece[k - 1] = head
                start = k - 1
            split.append(piece[start:])
        pieces = split
    return [p for p in pieces if len(p) >= 2]


def edge_on_face(face, uv, max_samples=400):
    """A B-spline edge through the parameter points ``uv`` (N x 2), lying on the face's surface.

    The curve is a cubic B-spline in the face's parameter space, so the edge lies on the exact
    surface. It interpolates the polyline resampled at equal 3D arc length (at most
    ``max_samples`` stations, never more than the points given), parametrised by arc length,
    which keeps it free of the wiggles that clustered crossings near mesh vertices would cause.
    Across the seam of a periodic surface (a cylinder, cone, sphere, torus, revolved B-spline)
    the parameters are unwrapped, so the edge goes on across it the short way; on a closed
    surface that is not periodic the curve is split at the seam and a Part.Wire of the pieces
    comes back.
    """
    import Part

    pieces = seam_pieces(face.Surface, uv)
    if not pieces:
        raise ValueError("the geodesic is too short to make an edge: give a longer length")
    edges = [_edge_through(face, piece, max_samples) for piece in pieces]
    return edges[0] if len(edges) == 1 else Part.Wire(edges)


def _edge_through(face, uv, max_samples):
    import Part
    from FreeCAD import Base

    uv = numpy.asarray(uv, dtype=float)
    xyz = numpy.array([tuple(face.Surface.value(float(u), float(v))) for u, v in uv])
    seg = numpy.linalg.norm(numpy.diff(xyz, axis=0), axis=1)
    keep = numpy.concatenate([[True], seg > 1e-9 * max(seg.max(initial=0.0), 1e-300)])
    uv, xyz = uv[keep], xyz[keep]
    if len(uv) < 2:
        raise ValueError("the geodesic is too short to make an edge: give a longer length")
    s = numpy.concatenate([[0.0], numpy.cumsum(numpy.linalg.norm(numpy.diff(xyz, axis=0), axis=1))])
    if not s[-1] > 1e-7 * face.BoundBox.DiagonalLength:
        raise ValueError("the curve is too short to make an edge (%.3g mm): give a longer length" % s[-1])
    n = int(min(len(uv), max(2, max_samples)))
    stations = numpy.linspace(0.0, s[-1], n)
    su = numpy.interp(stations, s, uv[:, 0])
    sv = numpy.interp(stations, s, uv[:, 1])
    pts = [Base.Vector2d(float(a), float(b)) for a, b in zip(su, sv)]
    curve = Part.Geom2d.BSplineCurve2d()
    if n == 2:
        curve.buildFromPoles(pts)
    else:
        try:
            curve.interpolate(Points=pts, Parameters=[float(t) for t in stations])
        except Part.OCCError as e:
            raise ValueError("OpenCASCADE cannot interpolate this curve (%s, %d points over %.3g mm)" % (e, n, s[-1]))
    return curve.toShape(face.Surface, curve.FirstParameter, curve.LastParameter)
