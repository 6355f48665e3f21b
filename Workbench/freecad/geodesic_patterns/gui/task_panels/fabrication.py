"""Task panels of the fabrication objects: Admissibility (material, thickness), Nesting (board,
kerf, stock length, joint stagger), Shop drawings (project, material, sheet size), Gridshell
laths (lath width), and the Export panel (folder, the files it will write)."""

import os

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtGui

from .. import QT_TRANSLATE_NOOP, ok_cancel, translate
from .base import OPEN, EditPanel, Row, let_go_of_retired, retire
from ..preferences import length


class AdmissibilityTaskPanel(EditPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Admissibility")
    ICON = "Admissibility"
    BASE_LABEL = QT_TRANSLATE_NOOP("GeodesicPatterns", "Panels")
    ROWS = (
        Row("Material", QT_TRANSLATE_NOOP("GeodesicPatterns", "Material")),
        Row("Thickness", QT_TRANSLATE_NOOP("GeodesicPatterns", "Thickness (0: the material's)"), step=1.0),
    )

    def result_text(self, o):
        verdict = (
            translate("GeodesicPatterns", "every panel passes")
            if o.Admissible
            else translate("GeodesicPatterns", "panels fail")
        )
        text = "%s at %s: largest utilisation %.3f; widest width that passes %s." % (
            verdict,
            length(o.UsedThickness.Value),
            o.MaxUtilisation,
            length(o.AdmissibleWidth.Value, 0),
        )
        if o.Failing:
            text += " " + translate("GeodesicPatterns", "Failing:") + " " + ", ".join(list(o.Failing)[:8])
        return text


class NestingTaskPanel(EditPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Nest on boards")
    ICON = "Nesting"
    BASE_LABEL = QT_TRANSLATE_NOOP("GeodesicPatterns", "Flat planks")
    SWITCH = "Board"  # BoardLength and BoardWidth are the custom board's
    ROWS = (
        Row("Board", QT_TRANSLATE_NOOP("GeodesicPatterns", "Board")),
        Row("BoardLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Board length"), methods=("custom",), step=100.0),
        Row("BoardWidth", QT_TRANSLATE_NOOP("GeodesicPatterns", "Board width"), methods=("custom",), step=100.0),
        Row("Kerf", QT_TRANSLATE_NOOP("GeodesicPatterns", "Kerf"), step=1.0),
        Row("StockLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Stock length (0: the board's)"), step=100.0),
        Row("JointStagger", QT_TRANSLATE_NOOP("GeodesicPatterns", "Joint stagger"), step=100.0),
        Row("NestOnOutlines", QT_TRANSLATE_NOOP("GeodesicPatterns", "Nest on outlines")),
    )

    def result_text(self, o):
        return "%d pieces on %d boards of %s: yield %.1f %% (at best %.1f %% on %d)." % (
            o.Pieces,
            o.Boards,
            o.BoardUsed,
            100 * o.Yield,
            100 * o.MaxYield,
            o.BoardsLowerBound,
        )


class ShopDrawingsTaskPanel(EditPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Shop drawings")
    ICON = "ShopDrawings"
    BASE_LABEL = QT_TRANSLATE_NOOP("GeodesicPatterns", "Flat planks")
    ROWS = (
        Row("Project", QT_TRANSLATE_NOOP("GeodesicPatterns", "Project")),
        Row("Material", QT_TRANSLATE_NOOP("GeodesicPatterns", "Material (without an Admissibility)")),
        Row("SheetSize", QT_TRANSLATE_NOOP("GeodesicPatterns", "Sheet size")),
        Row(
            "DrawingScale",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Scale 1: (0: the smallest that fits)"),
            maximum=100000,
        ),
    )

    def result_text(self, o):
        return "%d planks on %d sheets at 1:%d, %d dimensions." % (
            o.Planks,
            len(o.Pages),
            o.Scale,
            len(o.Dimensions),
        )


class LathsTaskPanel(EditPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Gridshell laths")
    ICON = "GeodesicWeb"
    BASE_LABEL = QT_TRANSLATE_NOOP("GeodesicPatterns", "Web")
    ROWS = (Row("LathWidth", QT_TRANSLATE_NOOP("GeodesicPatterns", "Lath width"), minimum=1e-3, step=10.0),)

    def result_text(self, o):
        return "%d laths, %d nodes, %s in all, the longest %s; largest bow %s." % (
            o.Laths,
            o.Nodes,
            length(o.TotalLength.Value, 0),
            length(o.LongestLath.Value, 0),
            length(o.MaxBow.Value, 2),
        )


class ExportTaskPanel:
    """Export for the workshop: the folder and the files that will be written, then OK writes
    them (asking before it replaces any). Writing files changes nothing in the document: no
    transaction, no undo step."""

    def __init__(self, obj, export, files):
        """``export(folder, ask)`` writes the files; ``files(folder)``: those it will write."""
        let_go_of_retired()
        self.obj, self.export, self.files = obj, export, files
        self.form = QtGui.QWidget()
        self.form.setObjectName("ExportTaskPanel")
        self.form.setWindowTitle(translate("GeodesicPatterns", "Export for the workshop"))
        from ... import icon

        self.form.setWindowIcon(QtGui.QIcon(icon("Export")))
        lay = QtGui.QFormLayout(self.form)
        lay.setRowWrapPolicy(QtGui.QFormLayout.WrapLongRows)
        lay.addRow(translate("GeodesicPatterns", "Object"), QtGui.QLabel(obj.Label))
        self.folder = QtGui.QLineEdit(default_export_folder(obj))
        self.folder.setObjectName("folder")
        browse = QtGui.QPushButton(translate("GeodesicPatterns", "Browse..."))
        browse.setObjectName("browse")
        browse.clicked.connect(self.browse)
        row = QtGui.QWidget()
        h = QtGui.QHBoxLayout(row)
        h.setContentsMargins(0, 0, 0, 0)
        h.addWidget(self.folder)
        h.addWidget(browse)
        lay.addRow(translate("GeodesicPatterns", "Folder"), row)
        self.listing = QtGui.QLabel()
        self.listing.setObjectName("files")
        self.listing.setWordWrap(True)
        lay.addRow(self.listing)
        self.folder.textChanged.connect(self.show_files)
        self.show_files()
        self.written = None
        OPEN.append(self)

    def browse(self):
        folder = QtGui.QFileDialog.getExistingDirectory(
            Gui.getMainWindow(), translate("GeodesicPatterns", "Folder for the workshop's files"), self.folder.text()
        )
        if folder:
            self.folder.setText(folder)

    def show_files(self, *_):
        folder = self.folder.text()
        names = [os.path.relpath(f, folder) for f in self.files(folder)] if folder else []
        there = [n for n in names if os.path.exists(os.path.join(folder, n))]
        text = translate("GeodesicPatterns", "Writes:") + " " + ", ".join(names)
        if there:
            text += (
                " ("
                + translate("GeodesicPatterns", "%d exist already: you will be asked before they are replaced")
                % len(there)
                + ")"
            )
        self.listing.setText(text)

    def accept(self):
        folder = self.folder.text().strip()
        if not folder:
            App.Console.PrintError(
                translate("GeodesicPatterns", "Export for the workshop: choose a folder first") + "\n"
            )
            return False
        self.written = self.export(folder, QtGui.QMessageBox)
        if self.written is None:
            return False  # nothing written (refused, or an error the report view shows): the panel stays
        return self.reject()

    def reject(self):
        if OPEN and OPEN[-1] is self:
            OPEN.pop()
        retire(self)
        Gui.Control.closeDialog()
        return True

    def getStandardButtons(self):
        return ok_cancel()


def default_export_folder(obj):
    """A folder beside the saved document (its name + _workshop), else in the home folder."""
    doc = obj.Document
    if doc.FileName:
        base = os.path.splitext(doc.FileName)[0]
        return base + "_workshop"
    return os.path.join(os.path.expanduser("~"), doc.Name + "_workshop")
