"""What the workbench's task panels share: a form from a .ui file, live recompute, and one
transaction that OK commits and Cancel aborts."""

import os

import FreeCADGui as Gui

from .. import UI


class EditPanel:
    UI_FILE = None

    def __init__(self, obj, created):
        self.obj = obj
        self.doc = obj.Document
        self.created = created
        self.form = Gui.PySideUic.loadUi(os.path.join(UI, self.UI_FILE))
        if not created:
            self.doc.openTransaction("Edit %s" % obj.Label)
        if hasattr(obj, "Face"):
            self.form.faceName.setText(base_label(obj.Face))
        else:  # an object built on another one (a pattern's panels, panels' developments)
            src = getattr(obj, "Pattern", None) or getattr(obj, "Source", None)
            self.form.faceName.setText(src.Label if src is not None else "-")

    def connect(self, widgets):
        for w in widgets:
            # a typed number takes effect on Enter or when the field is left, not at every
            # keystroke ("1200" would recompute at 1, 12 and 120 mm first); arrows still step live
            if hasattr(w, "setKeyboardTracking"):
                w.setKeyboardTracking(False)
            w.valueChanged.connect(self.update)

    def update(self, *_):
        self.write(self.obj)
        self.doc.recompute()
        self.show_result()

    def write(self, obj):
        raise NotImplementedError

    def result_text(self, obj):
        raise NotImplementedError

    def show_result(self):
        o = self.obj
        if "Invalid" in o.State or "Error" in o.State:
            self.form.result.setText("Not computed: see the report view for the reason.")
        else:
            self.form.result.setText(self.result_text(o))

    def accept(self):
        self.doc.recompute()
        self.doc.commitTransaction()
        return self._close()

    def reject(self):
        self.doc.abortTransaction()
        self.doc.recompute()
        return self._close()

    def _close(self):
        self.cleanup()
        Gui.Control.closeDialog()
        if not self.created:
            Gui.ActiveDocument.resetEdit()
        return True

    def cleanup(self):
        pass

    def getStandardButtons(self):
        from PySide import QtGui

        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)


def base_label(link):
    """The base of a Face link as the user reads it: Roof.Face1, Roof.Face1+Face2, Scan (a mesh)."""
    base, subs = link
    if base is None:
        return "-"
    return "%s.%s" % (base.Label, "+".join(subs)) if subs else base.Label
