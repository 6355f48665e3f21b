"""View providers of the workbench's objects: icon, colours, and the task panel on double-click.

They colour themselves from the objects' result properties in updateData (the document objects
know no GUI). Documents saved before the package had a gui floor name these classes under
features.<module>; those modules hand them over from here (see features/__init__.py)."""

import FreeCADGui as Gui

from .. import icon
from ..features.base import PersistentProxy
from ..features.curvature import diverging_colour
from . import legend, translate
from .task_panels.fabrication import AdmissibilityTaskPanel, LathsTaskPanel, NestingTaskPanel, ShopDrawingsTaskPanel
from .task_panels.geodesic import CurvatureTaskPanel, GeodesicTaskPanel
from .task_panels.planks import PanelsTaskPanel, UnrollTaskPanel
from .task_panels.pattern import PatternTaskPanel
from .task_panels.shortest import ShortestTaskPanel
from .task_panels.web import WebTaskPanel

# the web's families and its nodes
FAMILY_COLOURS = ((0.10, 0.35, 0.85), (0.85, 0.30, 0.10), (0.10, 0.60, 0.25))
NODE_COLOUR = (0.95, 0.85, 0.10)


def deviation_colour(t):
    """Blue (0) to red (1): t is clipped to [0, 1]."""
    t = min(max(t, 0.0), 1.0)
    return (t, 0.2 * (1 - t), 1.0 - t)


def per_edge(obj, prop, name):
    """The per-edge result property ``name`` when ``prop`` (the property that changed) is it or the
    shape, and it has one value per edge of the shape; else None."""
    values = list(getattr(obj, name, []))
    if prop in (name, "Shape") and values and len(values) == len(obj.Shape.Edges):
        return values
    return None


class _PanelOnEdit:
    """Double-click (or Edit) opens the object's task panel, PANEL, unless another one is open."""

    PANEL = None

    def task_panel(self, obj):
        return self.PANEL(obj, created=False)

    def setEdit(self, vobj, mode=0):
        if mode != 0 or self.PANEL is None:
            return None
        if Gui.Control.activeDialog():  # another panel is open: it is closed first
            return False
        Gui.Control.showDialog(self.task_panel(vobj.Object))
        return True

    def unsetEdit(self, vobj, mode=0):
        Gui.Control.closeDialog()
        return True

    def doubleClicked(self, vobj):
        Gui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True


class _LegendOnShow:
    """A view provider with a colour bar (``legend``): shown and hidden with its object."""

    def onChanged(self, vobj, prop):
        if prop == "Visibility" and hasattr(self, "legend"):
            legend.schedule(vobj.Object.Document)


class ViewProviderEdgeFeature(_LegendOnShow, _PanelOnEdit, PersistentProxy):
    """View provider of the workbench's edge features: colour, icon, and its task panel on edit."""

    TYPE = "GeodesicPatterns::ViewProviderEdgeFeature"
    ICON = "Geodesic"
    LINE_COLOR, LINE_WIDTH = (0.85, 0.25, 0.1), 3.0
    PANEL = GeodesicTaskPanel

    def __init__(self, vobj):
        vobj.Proxy = self
        vobj.LineColor = self.LINE_COLOR
        vobj.LineWidth = self.LINE_WIDTH

    def attach(self, vobj):
        self.Object = vobj.Object

    def getIcon(self):
        return icon(self.ICON)

    def updateData(self, obj, prop):
        """Colours from result properties, when the object has recomputed them; its legend."""
        vobj = getattr(obj, "ViewObject", None)
        if vobj is not None:
            self.colour(obj, vobj, prop)
            if hasattr(self, "legend") and prop in ("Shape", self.EDGE_PROPERTY, "PanelDeviation"):
                legend.schedule(obj.Document)

    EDGE_PROPERTY = None  # a result property with one value per edge, coloured by edge_colour

    def colour(self, obj, vobj, prop):
        values = per_edge(obj, prop, self.EDGE_PROPERTY) if self.EDGE_PROPERTY else None
        if values is not None:
            vobj.LineColorArray = [self.edge_colour(v) for v in values]

    def edge_colour(self, value):
        raise NotImplementedError


class ViewProviderGeodesic(ViewProviderEdgeFeature):
    TYPE = "GeodesicPatterns::ViewProviderGeodesic"


class ViewProviderShortestGeodesic(ViewProviderEdgeFeature):
    TYPE = "GeodesicPatterns::ViewProviderShortestGeodesic"
    ICON = "ShortestGeodesic"
    LINE_COLOR = (0.1, 0.35, 0.8)
    PANEL = ShortestTaskPanel


class ViewProviderGeodesicPattern(ViewProviderEdgeFeature):
    """Edges from blue (spacing as wanted) to red (10 % off or more), from EdgeDeviation."""

    TYPE = "GeodesicPatterns::ViewProviderGeodesicPattern"
    ICON = "GeodesicPattern"
    LINE_WIDTH = 2.0
    PANEL = PatternTaskPanel

    EDGE_PROPERTY = "EdgeDeviation"
    FULL_RED = 0.1  # the deviation shown in full red

    def edge_colour(self, deviation):
        return deviation_colour(deviation / self.FULL_RED)

    def legend(self, obj):
        if not list(getattr(obj, "EdgeDeviation", [])):
            return None
        title = translate("GeodesicPatterns", "Pattern: spacing off the width")
        return legend.Scale(title, 0.0, 100.0 * self.FULL_RED, "%", deviation_colour, open_high=True)


class ViewProviderGeodesicWeb(ViewProviderEdgeFeature):
    """Each family's edges in its own colour (from EdgeFamily); the nodes as large points."""

    TYPE = "GeodesicPatterns::ViewProviderGeodesicWeb"
    ICON = "GeodesicWeb"
    LINE_WIDTH = 2.0
    PANEL = WebTaskPanel

    EDGE_PROPERTY = "EdgeFamily"

    def __init__(self, vobj):
        super().__init__(vobj)
        vobj.PointColor = NODE_COLOUR
        vobj.PointSize = 6.0

    def edge_colour(self, family):
        return FAMILY_COLOURS[family % len(FAMILY_COLOURS)]


class ViewProviderPanels(ViewProviderEdgeFeature):
    """Panels from blue (on the surface) to red (the largest offset), from PanelDeviation."""

    TYPE = "GeodesicPatterns::ViewProviderPanels"
    ICON = "Panels"
    LINE_COLOR, LINE_WIDTH = (0.2, 0.2, 0.2), 1.0
    PANEL = PanelsTaskPanel

    def colour(self, obj, vobj, prop):
        distances = list(getattr(obj, "PanelDeviation", []))
        if prop in ("PanelDeviation", "Shape") and len(distances) == len(obj.Shape.Faces):
            top = max(distances, default=0.0) or 1.0
            vobj.DiffuseColor = [deviation_colour(d / top) + (0.0,) for d in distances]

    def legend(self, obj):
        distances = list(getattr(obj, "PanelDeviation", []))
        if not distances:
            return None
        title = translate("GeodesicPatterns", "Planks: offset from the surface")
        return legend.Scale(title, 0.0, max(distances), "mm", deviation_colour)


class ViewProviderFlatPanels(ViewProviderEdgeFeature):
    TYPE = "GeodesicPatterns::ViewProviderFlatPanels"
    ICON = "FlatPanels"
    LINE_COLOR, LINE_WIDTH = (0.1, 0.1, 0.1), 1.0
    PANEL = UnrollTaskPanel


class ViewProviderNesting(ViewProviderEdgeFeature):
    TYPE = "GeodesicPatterns::ViewProviderNesting"
    ICON = "Nesting"
    LINE_COLOR, LINE_WIDTH = (0.1, 0.1, 0.1), 1.0
    PANEL = NestingTaskPanel


class ViewProviderGridshellLaths(ViewProviderEdgeFeature):
    TYPE = "GeodesicPatterns::ViewProviderGridshellLaths"
    ICON = "GeodesicWeb"
    LINE_COLOR, LINE_WIDTH = (0.45, 0.25, 0.05), 1.0
    PANEL = LathsTaskPanel


class _EditableProxy(_PanelOnEdit, PersistentProxy):
    """A view provider of an object without a shape of its own: its icon, and its task panel on
    double-click (PANEL)."""

    ICON = PANEL = None

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object

    def getIcon(self):
        return icon(self.ICON)

    def updateData(self, obj, prop):
        return None


class ViewProviderAdmissibility(_EditableProxy):
    """The Admissibility object: its icon, its table's spreadsheet under it, its panel on edit."""

    TYPE = "GeodesicPatterns::ViewProviderAdmissibility"
    ICON, PANEL = "Admissibility", AdmissibilityTaskPanel

    def claimChildren(self):
        table = getattr(self.Object, "Table", None)
        return [table] if table is not None else []


class ViewProviderShopDrawings(_EditableProxy):
    """The shop drawings in the tree: its sheets, the schedule's spreadsheet and the planks' shapes
    under it; deleting it deletes what it made; double-click opens its panel (project, material,
    sheet size); a sheet opens from the tree."""

    TYPE = "GeodesicPatterns::ViewProviderShopDrawings"
    ICON, PANEL = "ShopDrawings", ShopDrawingsTaskPanel

    def claimChildren(self):
        obj = self.Object
        owned = list(obj.Pages) + [obj.ScheduleSheet] + list(obj.PlankShapes)
        return [o for o in owned if o is not None]

    def onDelete(self, vobj, subelements):
        obj = vobj.Object
        doc = obj.Document
        for o in obj.Proxy.owned(obj):
            if doc.getObject(o.Name) is not None:
                doc.removeObject(o.Name)
        return True


class ViewProviderCurvatureAnalysis(_LegendOnShow, _EditableProxy):
    """The triangles coloured by the Gaussian curvature K, from blue (-max |K|) through white (0)
    to red (+max |K|), with a colour bar in 1/m2."""

    TYPE = "GeodesicPatterns::ViewProviderCurvatureAnalysis"
    ICON, PANEL = "CurvatureAnalysis", CurvatureTaskPanel

    def updateData(self, obj, prop):
        # once the colours and the triangle count (set last by the recompute) agree; the lengths
        # are read from FaceCurvature, one float per facet like the colours: reading FaceColors
        # and Mesh here at each of the recompute's three properties made 400k-entry Python copies
        # on the main thread
        vobj = getattr(obj, "ViewObject", None)
        if vobj is None or prop not in ("FaceColors", "MeshTriangles"):
            return
        if len(getattr(obj, "FaceCurvature", [])) == getattr(obj, "MeshTriangles", -1) > 0:
            vobj.Coloring = True  # FreeCAD's mesh view takes the colour list of one per facet
        legend.schedule(obj.Document)

    def legend(self, obj):
        # from the recompute's extremes: reading FaceCurvature (400k floats) took 0.07 s of the
        # main thread
        if getattr(obj, "MeshTriangles", 0) <= 0 or not hasattr(obj, "MaxCurvature"):
            return None
        top = max(abs(obj.MinCurvature), abs(obj.MaxCurvature))
        return legend.Scale(translate("GeodesicPatterns", "Gaussian curvature"), -top, top, "1/m²", diverging_colour)


# The view provider of each kind of document object (by its proxy's class), for the objects that
# come without one: made by api.make_* under the GUI, or restored from a document made without it.
BY_FEATURE = {
    "GeodesicFeature": ViewProviderGeodesic,
    "ShortestGeodesicFeature": ViewProviderShortestGeodesic,
    "GeodesicPatternFeature": ViewProviderGeodesicPattern,
    "GeodesicWebFeature": ViewProviderGeodesicWeb,
    "PanelsFeature": ViewProviderPanels,
    "FlatPanelsFeature": ViewProviderFlatPanels,
    "NestingFeature": ViewProviderNesting,
    "ShopDrawingsFeature": ViewProviderShopDrawings,
    "AdmissibilityFeature": ViewProviderAdmissibility,
    "CurvatureAnalysisFeature": ViewProviderCurvatureAnalysis,
    "GridshellLathsFeature": ViewProviderGridshellLaths,
}


def give_view_provider(obj):
    """Gives a document object of the workbench its view provider when it has none (its proxy is
    kept when it has one: a document saved by the GUI), and colours it from its results."""
    vobj = getattr(obj, "ViewObject", None)
    provider = BY_FEATURE.get(type(getattr(obj, "Proxy", None)).__name__)
    if vobj is None or provider is None or vobj.Proxy:
        return
    provider(vobj)
    vobj.Proxy.attach(vobj)
    vobj.Proxy.updateData(obj, "Shape")
