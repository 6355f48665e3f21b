"""The tessellations of the bases in use, shared by every feature on the same base and mesh
settings, with the solvers built on each; the feature computed on one (MeshedFaceFeature); the
mesh properties and settings of an object (a task panel's coarse preview included)."""

import FreeCAD as App

from ..compute.surfaces import as_surface
from .base import Feature, add_property
from .links import base_key, base_label, linked_surface, set_uv_property, uv_property


class TessellationCache:
    """The tessellations of the bases in use, shared by every object on the same base with the
    same mesh settings (a pattern, its panels and a geodesic on one roof mesh it once), with the
    solvers built on each. In memory only, never in the document; the least recently used go
    first when more than ``size`` are kept."""

    def __init__(self, size=4):
        self.size = size
        self.entries = []  # [(key, mesh, solvers)], most recently used last

    def mesh(self, surface, max_edge_length, deflection, progress=None):
        """The tessellation (made with ``progress``, which can cancel it, when not cached)."""
        key = (surface.key(), float(max_edge_length), float(deflection))
        for i, entry in enumerate(self.entries):
            if entry[0] == key:
                self.entries.append(self.entries.pop(i))
                return entry[1]
        mesh = surface.tessellate(key[1], key[2], progress=progress)
        self.entries.append((key, mesh, {}))
        del self.entries[: -self.size]
        return mesh

    def solver(self, kind, mesh, progress=None):
        """A solver of the core built once per tessellation (for example geopat.ShortestPathSolver);
        ``progress``, for a kind that takes one (geopat.HeatDistanceSolver), can cancel its
        construction (its factorisations)."""
        return self.derived(kind, mesh, lambda: kind(mesh) if progress is None else kind(mesh, progress=progress))

    def derived(self, name, mesh, build):
        """What ``build()`` makes from a tessellation, made once per tessellation and kept under
        ``name`` with it (a solver, the coarse mesh of a coarse start)."""
        for _key, m, solvers in self.entries:
            if m is mesh:
                if name not in solvers:
                    solvers[name] = build()
                return solvers[name]
        return build()  # a mesh no longer cached: build it for this use


TESSELLATIONS = TessellationCache()


class MeshedFaceFeature(Feature):
    """A feature computed on the tessellation of a linked base, shared through TESSELLATIONS
    with every other object on it and rebuilt when the base or the mesh settings change.

    Its points on the base (the ``<prefix>U``, ``<prefix>V``, ``<prefix>Face`` parameters of
    UV_PREFIXES) follow a relink: when Face is linked to another base and a point is not on it,
    the point moves to the new base's middle and the report view says so."""

    UV_PREFIXES = ("Start", "Source", "End")

    def onDocumentRestored(self, obj):
        super().onDocumentRestored(obj)
        self._linked = base_key(getattr(obj, "Face", None))

    def onChanged(self, obj, prop):
        if prop != "Face" or "Restore" in obj.State:
            return
        key, before = base_key(obj.Face), getattr(self, "_linked", None)
        self._linked = key
        if before is None or key is None or key == before:
            return  # the first link (a new object), or no base
        try:
            surface = linked_surface(obj.Face)
        except Exception:
            return  # a base that is no surface: the recompute says what is wrong with it
        for prefix in self.UV_PREFIXES:
            if prefix + "U" not in obj.PropertiesList:
                continue
            uv = uv_property(obj, prefix)
            try:
                shell = len(getattr(surface, "faces", ())) > 1
                surface.check_uv(uv if shell else uv[:2], prefix.lower() + " point")
                continue
            except (ValueError, IndexError):
                pass
            new = surface.default_uv()
            set_uv_property(obj, prefix, new)
            App.Console.PrintWarning(
                "%s: the %s point (u, v) = (%.6g, %.6g) is not on the new base %s; it moves to its middle "
                "(%.6g, %.6g): set %sU and %sV, or Pick it in the task panel\n"
                % (obj.Label, prefix.lower(), uv[0], uv[1], base_label(obj.Face), new[0], new[1], prefix, prefix)
            )

    def face_mesh(self, surface, obj):
        """The tessellation of a base (a compute.surfaces object or a Part face) at obj's settings."""
        return self.mesh_at(surface, mesh_settings(obj))

    def mesh_at(self, surface, settings, progress=None):
        """The tessellation of a base at settings (mesh_settings of an object: no object needed, so
        that it can be called off the main thread); ``progress`` (a CoreProgress) can cancel it."""
        surface = as_surface(surface)
        max_edge, deflection, coarsening = settings
        if coarsening > 1:  # a task panel's quick preview: coarser by that factor
            if not max_edge:  # the core's own choice (min(diagonal / 50, sqrt(area / 200))), made explicit
                area = TESSELLATIONS.mesh(surface, 0.0, deflection, progress).total_area()
                max_edge = min(surface.diagonal / 50, (area / 200) ** 0.5)
            max_edge *= coarsening
            deflection *= coarsening**2
        return TESSELLATIONS.mesh(surface, max_edge, deflection, progress)

    def solver(self, kind, mesh, progress=None):
        return TESSELLATIONS.solver(kind, mesh, progress)

    def derived(self, name, mesh, build):
        return TESSELLATIONS.derived(name, mesh, build)


def mesh_settings(obj):
    """(MaxEdgeLength, Deflection in mm, coarsening) of an object: what its tessellation is made at.
    The coarsening is 1 but while a task panel previews an edit on a coarser mesh first (the
    proxy's transient ``preview_coarsening``, never saved): edges that many times longer."""
    return obj.MaxEdgeLength.Value, obj.Deflection.Value, preview_coarsening(obj)


def preview_coarsening(obj):
    """The coarsening a task panel's preview has set on obj's proxy (1: none)."""
    return float(getattr(getattr(obj, "Proxy", None), "preview_coarsening", 1.0))


def add_mesh_properties(obj):
    add_property(
        obj,
        "App::PropertyLength",
        "MaxEdgeLength",
        "Mesh",
        "Longest triangle edge of the tessellation (0: the face's diagonal / 50)",
        0.0,
    )
    add_property(
        obj, "App::PropertyLength", "Deflection", "Mesh", "Largest chord error of the tessellation (0: no limit)", 0.0
    )
    add_property(
        obj, "App::PropertyInteger", "MeshTriangles", "Result", "Triangles of the tessellation", read_only=True
    )
