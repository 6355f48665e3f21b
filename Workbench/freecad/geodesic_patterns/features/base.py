"""What every proxy of the workbench shares: JSON-safe persistence and property set-up."""

import math

from .. import restore_view_provider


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
