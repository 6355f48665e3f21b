"""What every proxy of the workbench shares: JSON-safe persistence and property set-up."""

import FreeCAD as App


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
    """Adds a property if the object lacks it (so old documents gain new properties)."""
    if name not in obj.PropertiesList:
        obj.addProperty(kind, name, group, doc)
        if default is not None:
            setattr(obj, name, default)
    if read_only:
        obj.setEditorMode(name, 1)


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


def linked_face(link):
    """The Part face named by an App::PropertyLinkSub value (object, [sub-element])."""
    if not link:
        raise ValueError("no face is linked: set the Face property to a face of a Part object")
    obj, subs = link
    if obj is None:
        raise ValueError("the linked object is missing: relink the Face property")
    if not subs:
        raise ValueError("the link names no sub-element: link a face such as Face1 of %s" % obj.Label)
    sub = subs[0]
    if not sub.startswith("Face"):
        raise ValueError("'%s' is not a face: link a face such as Face1 of %s" % (sub, obj.Label))
    shape = obj.Shape
    try:
        return shape.getElement(sub)
    except Exception:
        raise ValueError("%s has no %s any more: relink the Face property" % (obj.Label, sub))


class Feature(PersistentProxy):
    """A proxy whose subclasses define setup(obj), which adds their properties (rerun on
    restore, so that old documents gain new properties)."""

    def __init__(self, obj):
        obj.Proxy = self
        self.setup(obj)

    def onDocumentRestored(self, obj):
        self.setup(obj)

    @staticmethod
    def setup(obj):
        raise NotImplementedError


class MeshedFaceFeature(Feature):
    """A feature computed on the tessellation of a linked face; the tessellation is cached in
    memory (never in the document) and rebuilt when the face or the mesh settings change."""

    def face_mesh(self, face, obj):
        import hashlib

        from .. import api

        brep = face.exportBrepToString()
        key = (hashlib.sha1(brep.encode()).hexdigest(), float(obj.MaxEdgeLength.Value), float(obj.Deflection.Value))
        cache = getattr(self, "_mesh_cache", None)
        if cache is None or cache[0] != key:
            cache = (key, api.mesh_from_face(face, key[1], key[2]))
            self._mesh_cache = cache
            self._solvers = {}
        return cache[1]

    def solver(self, kind, mesh):
        """A solver of the core built once per tessellation (for example geopat.ShortestPathSolver)."""
        solvers = getattr(self, "_solvers", None)
        if solvers is None:
            solvers = self._solvers = {}
        if kind not in solvers:
            solvers[kind] = kind(mesh)
        return solvers[kind]


def new_face_feature(feature_class, base, sub_name, uv, doc, name):
    """A new Part::FeaturePython with `feature_class` on face `sub_name` of `base`, and the
    source parameters (uv, default: the middle of the face)."""
    if base is None or not hasattr(base, "Shape"):
        raise ValueError("base must be a Part or PartDesign object with a shape")
    face = linked_face((base, [sub_name]))
    if uv is None:
        u0, u1, v0, v1 = face.ParameterRange
        uv = (0.5 * (u0 + u1), 0.5 * (v0 + v1))
    obj = (doc or base.Document).addObject("Part::FeaturePython", name)
    feature_class(obj)
    obj.Face = (base, [sub_name])
    return obj, (float(uv[0]), float(uv[1]))


class CoreProgress:
    """FreeCAD's progress bar for a long computation of the core, as its progress callback
    (fraction -> bool). Esc in the GUI makes it return False: the core stops with
    geopat.Cancelled, the recompute fails and the document keeps its previous shapes. Without
    the GUI it reports nothing and never cancels."""

    STEPS = 100

    def __init__(self, title):
        self.title = title
        self.bar = None
        self.done = 0

    def __enter__(self):
        if App.GuiUp:
            self.bar = App.Base.ProgressIndicator()
            self.bar.start(self.title, self.STEPS)
        return self

    def __call__(self, fraction):
        if self.bar is None:
            return True
        try:
            while self.done < min(self.STEPS, int(fraction * self.STEPS)):
                self.bar.next(True)  # raises when the user pressed Esc
                self.done += 1
        except Exception:
            return False
        return True

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()
        return False


def add_mesh_properties(obj):
    add_property(obj, "App::PropertyLength", "MaxEdgeLength", "Mesh",
                 "Longest triangle edge of the tessellation (0: the face's diagonal / 50)", 0.0)
    add_property(obj, "App::PropertyLength", "Deflection", "Mesh",
                 "Largest chord error of the tessellation (0: no limit)", 0.0)
    add_property(obj, "App::PropertyInteger", "MeshTriangles", "Result", "Triangles of the tessellation",
                 read_only=True)
