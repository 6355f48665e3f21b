"""Task panel of the Geodesic object: edits its parameters with a live preview."""

import os

import FreeCAD as App
import FreeCADGui as Gui

from .. import UI


class GeodesicTaskPanel:
    """Edits a Geodesic object. Every change recomputes it (the preview); OK keeps the
    changes as one undo step, Cancel restores the object as it was (or removes a new one)."""

    def __init__(self, obj, created):
        self.obj = obj
        self.doc = obj.Document
        self.created = created
        self.form = Gui.PySideUic.loadUi(os.path.join(UI, "geodesic.ui"))
        if not created:
            self.doc.openTransaction("Edit geodesic")
        f = self.form
        base, subs = obj.Face
        f.faceName.setText("%s.%s" % (base.Label, subs[0] if subs else "?"))
        f.angle.setValue(obj.Angle.Value)
        f.length.setValue(obj.Length.Value)
        f.startU.setValue(obj.StartU)
        f.startV.setValue(obj.StartV)
        f.maxEdgeLength.setValue(obj.MaxEdgeLength.Value)
        for w in (f.angle, f.length, f.startU, f.startV, f.maxEdgeLength):
            w.valueChanged.connect(self.update)
        self.show_result()

    def update(self, *_):
        f = self.form
        self.obj.Angle = f.angle.value()
        self.obj.Length = f.length.value()
        self.obj.StartU = f.startU.value()
        self.obj.StartV = f.startV.value()
        self.obj.MaxEdgeLength = f.maxEdgeLength.value()
        self.doc.recompute()
        self.show_result()

    def show_result(self):
        o = self.obj
        if "Invalid" in o.State or "Error" in o.State:
            self.form.result.setText("Not computed: see the report view for the reason.")
        else:
            self.form.result.setText("Traced %.3f mm, %d crossings of %d triangles; stopped at the %s."
                                     % (o.TracedLength.Value, o.Crossings, o.MeshTriangles,
                                        o.StopReason.replace("_", " ")))

    def accept(self):
        self.doc.recompute()
        self.doc.commitTransaction()
        return self._close()

    def reject(self):
        self.doc.abortTransaction()
        self.doc.recompute()
        return self._close()

    def _close(self):
        Gui.Control.closeDialog()
        if not self.created:
            Gui.ActiveDocument.resetEdit()
        return True

    def getStandardButtons(self):
        from PySide import QtGui

        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)
