"""Task panel of the ShortestGeodesic object: start and end on the face, typed or picked."""

import FreeCAD as App
import FreeCADGui as Gui

from .panel_base import EditPanel


class ShortestTaskPanel(EditPanel):
    """Edits a ShortestGeodesic. With a Pick button down, the next click on the face places that
    end of the geodesic."""

    UI_FILE = "shortest.ui"

    def __init__(self, obj, created, pick_end=False):
        super().__init__(obj, created)
        f = self.form
        for w, v in ((f.startU, obj.StartU), (f.startV, obj.StartV), (f.endU, obj.EndU), (f.endV, obj.EndV),
                     (f.maxEdgeLength, obj.MaxEdgeLength.Value)):
            w.setValue(v)
        self.connect((f.startU, f.startV, f.endU, f.endV, f.maxEdgeLength))
        f.pickStart.toggled.connect(lambda on: self._pick("start", on))
        f.pickEnd.toggled.connect(lambda on: self._pick("end", on))
        self.picking = None
        Gui.Selection.addObserver(self)
        if pick_end:
            f.pickEnd.setChecked(True)
        self.show_result()

    def _pick(self, which, on):
        other = self.form.pickEnd if which == "start" else self.form.pickStart
        if on:
            other.setChecked(False)
            self.picking = which
            Gui.Selection.clearSelection()
        elif self.picking == which:
            self.picking = None

    # selection observer: a click on the face while picking
    def addSelection(self, doc, obj_name, sub, pnt):
        if self.picking is None:
            return
        base, subs = self.obj.Face
        if obj_name != base.Name or not subs or sub != subs[0]:
            App.Console.PrintWarning("Shortest geodesic: click on %s.%s\n" % (base.Label, subs[0] if subs else "?"))
            return
        face = base.Shape.getElement(sub)
        u, v = face.Surface.parameter(App.Vector(*pnt))
        f = self.form
        if self.picking == "start":
            f.startU.setValue(u)
            f.startV.setValue(v)
            f.pickStart.setChecked(False)
        else:
            f.endU.setValue(u)
            f.endV.setValue(v)
            f.pickEnd.setChecked(False)
        self.update()

    def write(self, obj):
        f = self.form
        obj.StartU, obj.StartV = f.startU.value(), f.startV.value()
        obj.EndU, obj.EndV = f.endU.value(), f.endV.value()
        obj.MaxEdgeLength = f.maxEdgeLength.value()

    def result_text(self, o):
        return "Shortest geodesic %.3f mm on %d triangles (%d rerouting rounds)." % (
            o.GeodesicLength.Value, o.MeshTriangles, o.Iterations)

    def cleanup(self):
        Gui.Selection.removeObserver(self)
