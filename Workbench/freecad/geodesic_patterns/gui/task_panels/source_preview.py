"""A preview of a pattern's or web's source geodesic in the 3D view while its task panel is open:
a thick yellow line along the geodesic through the source point in the source direction, traced
both ways to the border, moved at every edit (Pick, Aim, a typed value). It is a node of the
view's scene graph only: never a document object, gone when the panel closes."""

import FreeCADGui as Gui

from ...compute import patterns
from ...features.links import base_key, linked_surface, uv_property
from ...features.tessellations import TESSELLATIONS
from .base import EditPanel

COLOUR, WIDTH = (1.0, 0.85, 0.0), 5.0


def view_3d(doc):
    """The document's 3D view (its active view may be a drawing page), or None."""
    gdoc = Gui.getDocument(doc.Name)
    if gdoc is None:
        return None
    views = gdoc.mdiViewsOfType("Gui::View3DInventor") if hasattr(gdoc, "mdiViewsOfType") else []
    if views:
        return views[0]
    view = gdoc.ActiveView
    return view if hasattr(view, "getSceneGraph") else None


class SourcePreview:
    def __init__(self, obj):
        self.obj, self.node, self.points = obj, None, None
        self.traced = None  # what the points were traced for: an edit of the width keeps them

    def source(self):
        """What the source geodesic depends on: the base, the mesh settings, the point, the direction."""
        o = self.obj
        auto = getattr(o, "AutoSource", False)
        return (
            base_key(o.Face),
            o.MaxEdgeLength.Value,
            o.Deflection.Value,
            tuple(uv_property(o, "Source")),
            None if auto else o.SourceAngle.Value,
        )

    def update(self):
        """Traces the source geodesic the object's properties say and shows it (nothing when the
        source is off the base: the panel's result line says why); again only when the source
        changed."""
        key = self.source()
        if key == self.traced and self.node is not None:
            return
        self.traced = key
        o = self.obj
        _base, edge_length, deflection, uv, angle = key
        try:
            surface = linked_surface(o.Face)
            mesh = TESSELLATIONS.mesh(surface, edge_length, deflection)
            spec = patterns.PatternSpec(width=o.Width.Value, uv=uv, source_angle=angle)
            self.points = patterns.source_geodesic(surface, mesh, spec)
        except (ValueError, RuntimeError):
            self.points = None
        self.draw()

    def draw(self):
        from pivy import coin

        self.remove()
        view = view_3d(self.obj.Document)
        if self.points is None or len(self.points) < 2 or view is None:
            return
        sep = coin.SoSeparator()
        style = coin.SoDrawStyle()
        style.lineWidth = WIDTH
        colour = coin.SoBaseColor()
        colour.rgb = COLOUR
        coords = coin.SoCoordinate3()
        coords.point.setValues(0, len(self.points), [tuple(map(float, p)) for p in self.points])
        line = coin.SoLineSet()
        line.numVertices.setValue(len(self.points))
        for n in (style, colour, coords, line):
            sep.addChild(n)
        view.getSceneGraph().addChild(sep)
        self.node, self.view = sep, view

    def remove(self):
        if self.node is not None:
            try:
                self.view.getSceneGraph().removeChild(self.node)
            except Exception:  # the view was closed with its document
                pass
            self.node = None

    def shown(self):
        """Whether the preview is in the view's scene graph now."""
        if self.node is None:
            return False
        return self.view.getSceneGraph().findChild(self.node) >= 0


class SourcePreviewPanel(EditPanel):
    """A task panel that draws its object's source geodesic in the 3D view while it is open (the
    base panel updates it after each edit and removes it on close)."""

    def __init__(self, obj, created):
        super().__init__(obj, created)
        self.preview = SourcePreview(obj)
        self.preview.update()
