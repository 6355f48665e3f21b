"""Task panel of the Geodesic object: edits its parameters with a live preview."""

from .panel_base import EditPanel


class GeodesicTaskPanel(EditPanel):
    """Edits a Geodesic object. Every change recomputes it (the preview); OK keeps the
    changes as one undo step, Cancel restores the object as it was (or removes a new one)."""

    UI_FILE = "geodesic.ui"

    def __init__(self, obj, created):
        super().__init__(obj, created)
        f = self.form
        f.angle.setValue(obj.Angle.Value)
        f.length.setValue(obj.Length.Value)
        f.startU.setValue(obj.StartU)
        f.startV.setValue(obj.StartV)
        f.maxEdgeLength.setValue(obj.MaxEdgeLength.Value)
        self.connect((f.angle, f.length, f.startU, f.startV, f.maxEdgeLength))
        self.show_result()

    def write(self, obj):
        f = self.form
        obj.Angle = f.angle.value()
        obj.Length = f.length.value()
        obj.StartU = f.startU.value()
        obj.StartV = f.startV.value()
        obj.MaxEdgeLength = f.maxEdgeLength.value()

    def result_text(self, o):
        return "Traced %.3f mm, %d crossings of %d triangles; stopped at the %s." % (
            o.TracedLength.Value,
            o.Crossings,
            o.MeshTriangles,
            o.StopReason.replace("_", " "),
        )
