"""What every proxy of the workbench shares: JSON-safe persistence and property set-up."""

import math

import FreeCAD as App

from .. import restore_view_provider
from ..compute.surfaces import MeshSurface, ShellSurface, as_surface


class PersistentProxy:
    """Proxy state is a small JSON-safe dict; document objects are never kept in it.

    FreeCAD 0.20 calls __getstate__/__setstate__, 0.21 and later dumps/loads: all four exist.
    """

    TYPE = "GeodesicPatterns::Base"
    VERSION = 1

    def __getstate__(self):
        return {"type": self.TYPE, "version": self.VERSION}

    def __setstate__(self, state):
        return None

    def dumps(self):
        return self.__getstate__()

    def loads(self, state):
        return self.__setstate__(state)


def add_property(obj, kind, name, group, doc, default=None, read_only=False):
    """Adds a property if the object lacks it (so old documents gain new properties). A link
    to a base (App::PropertyLinkSubGlobal: a face may lie inside a PartDesign Body, the feature
    outside it) saved by an earlier version as a scoped App::PropertyLinkSub is made global,
    keeping what it links."""
    if name in obj.PropertiesList and kind == "App::PropertyLinkSubGlobal" and obj.getTypeIdOfProperty(name) != kind:
        value = getattr(obj, name)
        obj.removeProperty(name)
        obj.addProperty(kind, name, group, doc)
        setattr(obj, name, value)
    if name not in obj.PropertiesList:
        obj.addProperty(kind, name, group, doc)
        if default is not None:
            setattr(obj, name, default)
    if read_only:
        obj.setEditorMode(name, 1)


def length_argument(value, name, zero_means=None):
    """A length given to a create_* function (mm), checked before it goes into a FreeCAD length
    property, which would clamp a negative value to 0 (a width of -100 then failing as 'got 0.0',
    a kerf of -5 silently becoming 0): finite and positive, or >= 0 when ``zero_means`` says what
    0 stands for."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError("%s must be a length in mm (got %r)" % (name, value))
    if not math.isfinite(v) or v < 0 or (v == 0 and zero_means is None):
        wanted = "positive" if zero_means is None else ">= 0 (0: %s)" % zero_means
        raise ValueError("%s must be %s, in mm (got %r)" % (name, wanted, value))
    return v


def add_enum(obj, name, group, doc, values):
    """Adds an enumeration property, or brings an old document's list of choices up to date
    (keeping its choice when it is still offered)."""
    values = list(values)
    if name not in obj.PropertiesList:
        obj.addProperty("App::PropertyEnumeration", name, group, doc)
    if list(obj.getEnumerationsOfProperty(name)) != values:
        current = getattr(obj, name) if getattr(obj, name) in values else values[0]
        setattr(obj, name, values)
        setattr(obj, name, current)


def sub_names(sub_name):
    """The sub-element list of a link from a make_* argument: "Face2", ["Face1", "Face2"], or
    None / [] (the whole shape, or a mesh)."""
    if sub_name is None:
        return []
    if isinstance(sub_name, str):
        return [sub_name] if sub_name else []
    return [str(s) for s in sub_name]


def face_name(sub, shape=None):
    """The plain name ("Face3") of a sub-element name as a selection or a link may hand it: plain
    ("Face3"), behind a subobject path ("Body.Pad.Face3"), or, from FreeCAD 1.0 on, a mapped
    (topological) name with or without its plain one (";#7:1;:G0;XTR;:H11a:8,F.Face3"); a mapped
    name alone is looked up in ``shape``. None when it names no face."""
    import re

    last = sub.rsplit(".", 1)[-1] if "." in sub else sub
    if re.fullmatch(r"Face[0-9]+", last):
        return last
    if sub.startswith(";") and shape is not None and hasattr(shape, "getElementName"):
        try:
            plain = shape.getElementName(sub.rsplit(".", 1)[0] if "." in sub else sub)
        except Exception:
            return None
        if isinstance(plain, str) and re.fullmatch(r"Face[0-9]+", plain):
            return plain
    return None


def linked_surface(link):
    """The surface (compute.surfaces) named by a Face link, an App::PropertyLinkSub value
    (object, [sub-elements]): one face, several faces of the object's shape (a shell, joined
    along their shared edges; the first one holds the start parameters), no sub-element for the
    whole shape, or a Mesh object (its triangles as they are)."""
    if not link:
        raise ValueError("no face is linked: set the Face property to a face of a Part object or to a mesh")
    obj, subs = link
    if obj is None:
        raise ValueError("the linked object is missing: relink the Face property")
    subs = [s for s in subs if s]
    if not hasattr(obj, "Shape"):
        mesh = getattr(obj, "Mesh", None)
        if mesh is not None and hasattr(mesh, "Topology"):
            return MeshSurface(mesh, validate=False)  # its core mesh made by its tessellation, off the main thread
        raise ValueError("%s has neither a shape nor a mesh: link a Part, PartDesign or Mesh object" % obj.Label)
    shape = obj.Shape
    if not subs:
        return as_surface(shape)
    faces = []
    for sub in subs:
        name = face_name(sub, shape)
        if name is None:
            raise ValueError("'%s' is not a face: link faces such as Face1 of %s" % (sub, obj.Label))
        try:
            faces.append(shape.getElement(name))
        except Exception:
            raise ValueError("%s has no %s any more: relink the Face property" % (obj.Label, sub))
    if len(faces) == 1:
        return as_surface(faces[0])
    return ShellSurface(faces, shape=shape)


class Feature(PersistentProxy):
    """A proxy whose subclasses define setup(obj), which adds their properties (rerun on
    restore, so that old documents gain new properties)."""

    def __init__(self, obj):
        obj.Proxy = self
        self.setup(obj)

    # The attribute under which a proxy whose results live in memory only (curves, panels,
    # boards) keeps them; None for the others. Until it has computed them (in a document just
    # opened), mustExecute says so, and the next recompute makes them again in the order of
    # FreeCAD's dependency graph (nothing is computed behind it from a getter). Touching the
    # object in onDocumentRestored would not last: FreeCAD 0.20 purges what restoring touched.
    RESULTS_IN_MEMORY = None

    def onDocumentRestored(self, obj):
        self.setup(obj)
        restore_view_provider(obj)  # a document made without the GUI, opened in it

    def mustExecute(self, obj):
        return bool(self.RESULTS_IN_MEMORY) and getattr(self, self.RESULTS_IN_MEMORY, None) is None

    def in_memory(self, obj, attr):
        """The result kept in memory under ``attr``; a message when the object has not computed it
        since the document was opened, or when its last recompute failed (what is kept would then
        be of an earlier design: a workshop must not get it). (A touched object is not refused:
        FreeCAD 0.20 leaves an object recomputed on its own, obj.recompute(), touched.)"""
        value = getattr(self, attr, None)
        if value is None:
            raise ValueError(
                "%s has not been computed since the document was opened: recompute the document "
                "(its results are made on recompute, not saved)" % obj.Label
            )
        state = obj.State
        if "Invalid" in state or "Error" in state:
            raise ValueError(
                "%s failed at its last recompute (see the report view): what it holds is of an earlier one; fix it "
                "and recompute" % obj.Label
            )
        return value

    @staticmethod
    def setup(obj):
        raise NotImplementedError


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


def base_surface(base, sub_name):
    """(surface, link value) for a make_* call's base object and sub-element name(s)."""
    if base is None or not (hasattr(base, "Shape") or hasattr(base, "Mesh")):
        raise ValueError("base must be a Part, PartDesign or Mesh object")
    subs = [] if not hasattr(base, "Shape") else sub_names(sub_name)
    link = (base, subs)
    return linked_surface(link), link


def start_uv(surface, uv, point, what="start"):
    """Start parameters from uv, or from a 3D point on the base; by default the base's own."""
    if point is not None and uv is not None:
        raise ValueError("give the %s as uv or as point, not both" % what)
    if point is not None:
        uv = surface.uv_of_point(point)
    if uv is None:
        uv = surface.default_uv()
    return float(uv[0]), float(uv[1])


def add_uv_properties(obj, prefix, group, what):
    """StartU, StartV and StartFace (prefix "Start"): parameters of a point of the base."""
    add_property(
        obj,
        "App::PropertyFloat",
        prefix + "U",
        group,
        "Surface parameter u of the %s (on a mesh: mm along its longest extent from its centre)" % what,
    )
    add_property(
        obj,
        "App::PropertyFloat",
        prefix + "V",
        group,
        "Surface parameter v of the %s (on a mesh: mm across its longest extent)" % what,
    )
    add_property(
        obj,
        "App::PropertyInteger",
        prefix + "Face",
        group,
        "Shells of several faces: the face of the selection (0: the first) the %s lies on" % what,
        0,
    )


def base_key(link):
    """The base of a Face link as text ("Roof:Face1+Face2"), or None without one."""
    if not link or link[0] is None:
        return None
    return "%s:%s" % (link[0].Name, "+".join(link[1] or []))


def base_label(link):
    """The base of a Face link as the user reads it: Roof.Face1, Roof.Face1+Face2, Scan (a mesh)."""
    base, subs = link
    if base is None:
        return "-"
    return "%s.%s" % (base.Label, "+".join(subs)) if subs else base.Label


def uv_property(obj, prefix):
    """(u, v, face) of the parameters named by prefix ("Start", "Source", "End")."""
    return (getattr(obj, prefix + "U"), getattr(obj, prefix + "V"), getattr(obj, prefix + "Face", 0))


def set_uv_property(obj, prefix, uv):
    setattr(obj, prefix + "U", float(uv[0]))
    setattr(obj, prefix + "V", float(uv[1]))
    setattr(obj, prefix + "Face", int(uv[2]) if len(uv) > 2 else 0)


def new_face_feature(feature_class, base, sub_name, uv, doc, name, point=None):
    """A new Part::FeaturePython with `feature_class` on the base (face `sub_name` of `base`, a
    list of faces, the whole shape or a mesh), and the source parameters (uv, or a 3D point on
    the base; default: the base's middle)."""
    surface, link = base_surface(base, sub_name)
    uv = start_uv(surface, uv, point, "source")
    obj = (doc or base.Document).addObject("Part::FeaturePython", name)
    feature_class(obj)
    obj.Face = link
    return obj, uv


class CoreProgress:
    """The progress callback (fraction -> bool) of a long computation of the core, and ``run``,
    which runs the computation. Under the GUI, the gui floor's progress dialog
    (set_progress_factory): ``run`` computes in a worker thread while the window stays painted;
    the dialog shows after 0.3 s and its Cancel (or Esc) makes the callback return False: the core
    stops with geopat.Cancelled, the recompute fails and the document keeps its previous shapes.
    Without one, FreeCAD's sequencer (Esc cancels where it is processed). Without the GUI it
    reports nothing and never cancels. What ``run`` computes must not touch document objects:
    read their properties before, write the results after."""

    STEPS = 100

    def __init__(self, title):
        self.title = title
        self.bar = self.dialog = None
        self.done = 0

    def __enter__(self):
        from .. import progress_factory

        if App.GuiUp:
            factory = progress_factory()
            if factory is not None:
                self.dialog = factory(self.title)
            else:
                self.bar = App.Base.ProgressIndicator()
                self.bar.start(self.title, self.STEPS)
        return self

    def __call__(self, fraction):
        if self.dialog is not None:
            return bool(self.dialog.step(fraction))
        if self.bar is None:
            return True
        try:
            while self.done < min(self.STEPS, int(fraction * self.STEPS)):
                self.bar.next(True)  # raises when the user pressed Esc
                self.done += 1
        except Exception:
            return False
        return True

    def run(self, fn):
        """fn(): off the main thread under the GUI's dialog, here otherwise."""
        if self.dialog is not None and hasattr(self.dialog, "run"):
            return self.dialog.run(fn)
        return fn()

    def __exit__(self, *exc):
        if self.dialog is not None:
            self.dialog.close()
        if self.bar is not None:
            self.bar.stop()
        return False


def computed(title, fn):
    """fn(progress) under a CoreProgress titled ``title``: off the main thread under the GUI (the
    window stays painted, Cancel stops it), here otherwise. fn must not touch document objects."""
    with CoreProgress(title) as progress:
        return progress.run(lambda: fn(progress))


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
