"""Task panel of the ShortestGeodesic object: start and end on the face, typed or picked."""

import FreeCAD as App
import FreeCADGui as Gui

from ..features.base import linked_surface
from .panel_base import EditPanel, base_label


class ShortestTaskPanel(EditPanel):
    """Edits a ShortestGeodesic. With a Pick button down, the next click on the face places that
    end of the geodesic."""

    UI_FILE = "shortest.ui"

    def __init__(self, obj, created, pick_end=False):
        super().__init__(obj, created)
        f = self.form
        for w, v in (
            (f.startU, obj.StartU),
            (f.startV, obj.StartV),
            (f.endU, obj.EndU),
            (f.endV, obj.EndV),
            (f.maxEdgeLength, obj.MaxEdgeLength.Value),
        ):
            w.setValue(v)
        self.connect((f.startU, f.startV, f.endU, f.endV, f.maxEdgeLength))
        f.pickStart.toggled.connect(lambda on: self._pick("start", on))
        f.pickEnd.toggled.connect(lambda on: self._pick("end", on))
        self.picking = None
        self.faces = {"start": obj.StartFace, "end": obj.EndFace}  # the face of a shell each end lies on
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

    # selection observer: a click on the base while picking
    def addSelection(self, doc, obj_name, sub, pnt):
        if self.picking is None:
            return
        base, subs = self.obj.Face
        if obj_name != base.Name or (subs and sub not in subs):
            App.Console.PrintWarning("Shortest geodesic: click on %s\n" % base_label(self.obj.Face))
            return
        uv = linked_surface(self.obj.Face).uv_of_point(pnt)
        f = self.form
        self.faces[self.picking] = int(uv[2]) if len(uv) > 2 else 0
        if self.picking == "start":
            f.startU.setValue(uv[0])
            f.startV.setValue(uv[1])
            f.pickStart.setChecked(False)
        else:
            f.endU.setValue(uv[0])
            f.endV.setValue(uv[1])
            f.pickEnd.setChecked(False)
        self.update()

    def write(self, obj):
        f = self.form
        obj.StartU, obj.StartV, obj.StartFace = f.startU.value(), f.startV.value(), self.faces["start"]
        obj.EndU, obj.EndV, obj.EndFace = f.endU.value(), f.endV.value(), self.faces["end"]
        obj.MaxEdgeLength = f.maxEdgeLength.value()

    def result_text(self, o):
        return "Shortest geodesic %.3f mm on %d triangles (%d rerouting rounds)." % (
            o.GeodesicLength.Value,
            o.MeshTriangles,
            o.Iterations,
        )

    def cleanup(self):
        Gui.Selection.removeObserver(self)
