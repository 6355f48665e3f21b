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


def log_error(obj, exc):
    App.Console.PrintError("%s: %s\n" % (obj.Label, exc))
