"""The workbench's preferences page (Edit > Preferences > Geodesic Patterns): the defaults the
commands give the objects they make. Scripts and the API are not affected: a make_* call gets
the same object whatever the user's preferences.

Stored under User parameter:BaseApp/Preferences/Mod/GeodesicPatterns:
- MaxEdgeLength, Deflection (mm, 0: automatic / no limit): the tessellation of new objects;
- Material, Thickness (mm, 0: the material's): a new Admissibility's;
- BoardsFile, Board: a new Nesting's stock catalogue and board (auto: the best yield);
- SheetSize, DrawingScale (0: automatic): new shop drawings' sheet and scale;
- ReportUnit: the unit of the lengths in the task panels' result lines (mm, m, or the user's
  unit schema).
"""

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtGui

from . import QT_TRANSLATE_NOOP, translate

PARAMS = "User parameter:BaseApp/Preferences/Mod/GeodesicPatterns"
CONTEXT = "GeodesicPatterns"
GROUP = "Geodesic Patterns"

# (parameter, kind, label, default): kind "length" (mm), "material", "board", "sheet", "file"
SETTINGS = (
    ("MaxEdgeLength", "length", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh edge length (0: automatic)"), 0.0),
    ("Deflection", "length", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh deflection (0: no limit)"), 0.0),
    ("Material", "material", QT_TRANSLATE_NOOP("GeodesicPatterns", "Plank material"), "Timber"),
    ("Thickness", "length", QT_TRANSLATE_NOOP("GeodesicPatterns", "Plank thickness (0: the material's)"), 0.0),
    ("BoardsFile", "file", QT_TRANSLATE_NOOP("GeodesicPatterns", "Board catalogue (JSON; empty: the bundled)"), ""),
    ("Board", "board", QT_TRANSLATE_NOOP("GeodesicPatterns", "Stock board"), "auto"),
    ("SheetSize", "sheet", QT_TRANSLATE_NOOP("GeodesicPatterns", "Drawing sheet"), "A3"),
    ("DrawingScale", "int", QT_TRANSLATE_NOOP("GeodesicPatterns", "Drawing scale 1: (0: the smallest that fits)"), 0),
    ("ReportUnit", "unit", QT_TRANSLATE_NOOP("GeodesicPatterns", "Lengths in the panels' results"), "mm"),
)
REPORT_UNITS = ("mm", "m", "unit schema")


def params():
    return App.ParamGet(PARAMS)


def value(name):
    """A preference's value (its default when the user set none)."""
    kind, default = next((k, d) for n, k, _l, d in SETTINGS if n == name)
    p = params()
    if kind == "length":
        return p.GetFloat(name, default)
    if kind == "int":
        return p.GetInt(name, default)
    return p.GetString(name, default)


def choices(kind):
    """The values a combo box of ``kind`` offers."""
    if kind == "material":
        from ..compute.fabrication import load_materials

        return sorted(load_materials())
    if kind == "board":
        from ..compute import nesting

        return nesting.board_choices(value("BoardsFile") or None)
    if kind == "sheet":
        from ..compute import sheets

        return list(sheets.SHEETS)
    if kind == "unit":
        return list(REPORT_UNITS)
    return []


def length(mm, digits=1):
    """A length for a result line, in the ReportUnit preference's unit (``digits`` decimals in mm,
    three more in m)."""
    unit = value("ReportUnit")
    if unit == "m":
        return "%.*f m" % (digits + 3, mm / 1000.0)
    if unit == "unit schema":
        return App.Units.Quantity(float(mm), App.Units.Length).UserString
    return "%.*f mm" % (digits, mm)


def defaults_for(obj):
    """[(property, Python literal)] a command gives the new object ``obj``: the preferences that
    differ from what it has (its own defaults are the API's)."""
    from .task_panels.base import python_literal

    out = []
    for name, kind, _label, _default in SETTINGS:
        if name not in obj.PropertiesList:
            continue
        v = value(name)
        if kind == "length":
            if abs(getattr(obj, name).Value - v) > 1e-12:
                out.append((name, python_literal(obj.getTypeIdOfProperty(name), v)))
        elif kind == "int":
            if getattr(obj, name) != v:
                out.append((name, repr(int(v))))
        elif kind in ("material", "board", "sheet"):
            if obj.getTypeIdOfProperty(name) != "App::PropertyEnumeration":
                continue  # (the drawings' Material is the title block's text)
            if v in obj.getEnumerationsOfProperty(name) and getattr(obj, name) != v:
                out.append((name, repr(v)))
        elif v and getattr(obj, name) != v:
            out.append((name, repr(v)))
    return out


class PreferencesPage:
    """The page FreeCAD shows in its preferences dialog: loadSettings fills it, saveSettings
    stores it."""

    def __init__(self, parent=None):
        self.form = QtGui.QWidget(parent)
        self.form.setWindowTitle(translate(CONTEXT, GROUP))
        lay = QtGui.QFormLayout(self.form)
        loader = Gui.UiLoader()
        from .task_panels.base import freecad_widget

        self.widgets = {}
        for name, kind, label, _default in SETTINGS:
            if kind == "length":
                w = freecad_widget(loader, "Gui::QuantitySpinBox")
                w.setProperty("unit", "mm")
                w.setProperty("minimum", 0.0)
                w.setProperty("maximum", 1e9)
            elif kind == "file":
                w = QtGui.QLineEdit()
            elif kind == "int":
                w = QtGui.QSpinBox()
                w.setRange(0, 100000)
            else:
                w = QtGui.QComboBox()
                w.addItems(choices(kind))
            w.setObjectName(name)
            lay.addRow(translate(CONTEXT, label), w)
            self.widgets[name] = (kind, w)

    def loadSettings(self):
        for name, (kind, w) in self.widgets.items():
            v = value(name)
            if kind == "length":
                w.setProperty("rawValue", float(v))
            elif kind == "file":
                w.setText(v)
            elif kind == "int":
                w.setValue(int(v))
            else:
                i = w.findText(v)
                w.setCurrentIndex(max(i, 0))

    def saveSettings(self):
        p = params()
        for name, (kind, w) in self.widgets.items():
            if kind == "length":
                p.SetFloat(name, float(w.property("rawValue")))
            elif kind == "file":
                p.SetString(name, w.text())
            elif kind == "int":
                p.SetInt(name, int(w.value()))
            else:
                p.SetString(name, w.currentText())


def register():
    Gui.addPreferencePage(PreferencesPage, GROUP)
