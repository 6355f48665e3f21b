"""Runs inside a real FreeCAD window (under Xvfb) and drives the task panels as a user would:
selects, runs a command, types lengths with units, switches the method, picks a point, presses OK
and Cancel, undoes and redoes, double-clicks every object, saves and reopens. Each step is named
and writes what it saw (or its traceback) to $GEOPAT_GUI_OUT/result.json under its name, with
screenshots of the panels for the guide. Launched by test_gui_panels.py."""

import json
import os
import time
import traceback

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

OUT = os.environ.get("GEOPAT_GUI_OUT", "/tmp/geopat-gui-panels")
SHOTS = os.path.join(OUT, "screenshots")
result = {}
state = {}


def mw():
    return Gui.getMainWindow()


def console_text():
    for w in mw().findChildren(QtGui.QPlainTextEdit) + mw().findChildren(QtGui.QTextEdit):
        if w.objectName() == "Python console":
            return w.toPlainText()
    return ""


def report_text():
    for w in mw().findChildren(QtGui.QTextEdit):
        if w.objectName() == "Report view":
            return w.toPlainText()
    return ""


def settle(seconds=0.0):
    end = time.time() + seconds
    while True:
        Gui.updateGui()
        QtGui.QApplication.processEvents()
        if time.time() >= end:
            break
        time.sleep(0.05)


def panel():
    """The open task panel (the workbench's EditPanel or ExportTaskPanel), or None."""
    from freecad.geodesic_patterns.gui.task_panels.base import OPEN

    return OPEN[-1] if OPEN and Gui.Control.activeDialog() else None


def panel_form():
    p = panel()
    return p.form if p is not None else None


def field(name):
    """A widget of the open panel, found in its form only (a findChildren of the main window would
    keep wrappers of every widget Qt deletes later)."""
    form = panel_form()
    found = form.findChildren(QtGui.QWidget, name) if form is not None else []
    if not found:
        raise LookupError("no field %r in the open panel %s" % (name, form.objectName() if form else None))
    return found[0]


def type_into(widget, text):
    """Selects the field's text and types ``text`` key by key, then leaves the field, as a user would."""
    edit = widget.lineEdit() if hasattr(widget, "lineEdit") else widget
    edit.setFocus()
    edit.selectAll()
    key(edit, QtCore.Qt.Key_Delete)
    for ch in text:
        for t in (QtCore.QEvent.KeyPress, QtCore.QEvent.KeyRelease):
            QtGui.QApplication.sendEvent(edit, QtGui.QKeyEvent(t, 0, QtCore.Qt.NoModifier, ch))
    settle()
    # then leaves the field (Enter would also press the panel's OK, as in FreeCAD's own panels)
    edit.clearFocus()
    settle()


def key(widget, code):
    from freecad.geodesic_patterns.gui import shiboken

    sb = shiboken()

    for t in (QtCore.QEvent.KeyPress, QtCore.QEvent.KeyRelease):
        if sb.isValid(widget):  # (Enter and Esc close the panel on the press)
            QtGui.QApplication.sendEvent(widget, QtGui.QKeyEvent(t, code, QtCore.Qt.NoModifier))


def ok():
    """Enter in the panel: FreeCAD's task view takes it for OK."""
    form = panel_form()
    if form is None:
        raise LookupError("no panel open to press OK in")
    key(form, QtCore.Qt.Key_Return)
    settle()


def cancel():
    """Esc in the panel: FreeCAD's task view takes it for Cancel."""
    form = panel_form()
    if form is None:
        raise LookupError("no panel open to press Cancel in")
    key(form, QtCore.Qt.Key_Escape)
    settle()


def select(*items):
    Gui.Selection.clearSelection()
    for it in items:
        if isinstance(it, tuple):
            Gui.Selection.addSelection(*it)
        else:
            Gui.Selection.addSelection(it)
    settle()


def task_docks():
    """The dock that holds the task panels: 0.20's "Combo View", or 1.0's "Tasks" (1.0 splits
    the combo view into "Model" and "Tasks" docks)."""
    docks = {d.objectName(): d for d in mw().findChildren(QtGui.QDockWidget)}
    return [docks[n] for n in ("Combo View", "Tasks") if n in docks][:1]


def metre_schema():
    """The index of a unit schema that shows lengths in metres: 1.0's "Meter decimal", or MKS on
    0.20, which shows metres from 1 m on (1.0's MKS switches to metres only from 10 m)."""
    for i, name in enumerate(App.Units.listSchemas()):
        if name.lower().replace(" ", "").startswith("meterdecimal"):  # 1.0: "Meter decimal (m/m²/m³)"; 1.1: "MeterDecimal"
            return i
    return 1


def shot(name, view=False, only=None):
    """The combo view with the open panel (and with ``view`` the 3D view, showing the objects
    ``only`` when given), for the guide."""
    os.makedirs(SHOTS, exist_ok=True)
    path = os.path.join(SHOTS, name + ".png")
    combo = task_docks()
    (combo[0] if combo else mw()).grab().save(path)
    if view:
        shown = {o.Name: o.ViewObject.Visibility for o in state["doc"].Objects if o.ViewObject is not None}
        if only is not None:
            for o in state["doc"].Objects:
                if o.ViewObject is not None:
                    o.ViewObject.Visibility = o in only
        Gui.SendMsgToActiveView("ViewFit")
        Gui.ActiveDocument.ActiveView.viewIsometric()
        Gui.SendMsgToActiveView("ViewFit")
        settle()
        Gui.ActiveDocument.ActiveView.saveImage(os.path.join(SHOTS, name + "_view.png"), 1000, 700, "White")
        for n, v in shown.items():
            state["doc"].getObject(n).ViewObject.Visibility = v
    return path


def console_since(mark):
    return console_text()[mark:]


def new_objects(doc, before):
    return [o for o in doc.Objects if o.Name not in before]


def step(name):
    def wrap(fn):
        STEPS.append((name, fn))
        return fn

    return wrap


STEPS = []


@step("open the pattern panel")
def _():
    doc = App.newDocument("Panels")
    doc.UndoMode = 1
    Gui.runCommand("GeodesicPatterns_ExampleRoof")
    roof = doc.getObject("Roof")
    face = roof.Shape.Face1
    state.update(doc=doc, roof=roof, face=face)
    p = face.valueAt(0.5, 0.5)
    select((doc.Name, roof.Name, "Face1", p.x, p.y, p.z))
    state["undo_before_pattern"] = doc.UndoCount
    before = [o.Name for o in doc.Objects]
    Gui.runCommand("GeodesicPatterns_Pattern")
    settle()
    new = new_objects(doc, before)
    state["pattern"] = new[0]
    form = panel_form()
    combo = task_docks()
    return {
        "dialog": bool(Gui.Control.activeDialog()),
        "form": form.objectName(),
        "width_widget": field("Width").metaObject().className(),
        "angle_widget": field("Angle").metaObject().className(),
        "source_angle_widget": field("SourceAngle").metaObject().className(),
        "form_min_width": form.minimumSizeHint().width(),
        "combo_view_width": combo[0].width() if combo else None,
    }


@step("type 1.5 m into the width")
def _():
    obj = state["pattern"]
    mark = len(console_text())
    type_into(field("Width"), "1.5 m")
    return {
        "width": obj.Width.Value,
        "echo": console_since(mark),
        "curves": obj.Curves,
        "state": list(obj.State),
        "shown": field("Width").text(),
        "screenshot": shot("pattern_panel", view=True),
    }


@step("show the rows of the chosen method")
def _():
    obj = state["pattern"]
    seen = {"parallel transport": {n: field(n).isVisible() for n in ("Angle", "Tolerance", "Lambda")}}
    mark = len(console_text())
    combo = field("Method")
    combo.setCurrentIndex(combo.findText("piecewise evolution"))
    settle()
    seen["piecewise evolution"] = {n: field(n).isVisible() for n in ("Angle", "Tolerance", "Lambda")}
    echo = console_since(mark)
    combo.setCurrentIndex(combo.findText("parallel transport"))
    settle()
    return {"visible": seen, "echo": echo, "method": obj.Method}


@step("commands greyed while the panel is open")
def _():
    from freecad.geodesic_patterns.gui.commands import COMMANDS

    doc, roof = state["doc"], state["roof"]
    p = state["face"].valueAt(0.3, 0.3)
    Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", p.x, p.y, p.z)
    settle(1.2)  # FreeCAD refreshes the toolbar's states on a timer
    names = ("GeodesicPatterns_ExampleRoof", "GeodesicPatterns_Pattern", "GeodesicPatterns_Geodesic")
    actions = {a.text(): a.isEnabled() for a in mw().findChildren(QtGui.QAction) if a.text() == "Geodesic pattern"}
    before = len(doc.Objects)
    Gui.runCommand("GeodesicPatterns_Pattern")  # refused: no orphan
    settle()
    return {
        "active": {n: bool(COMMANDS[n].IsActive()) for n in names},
        "toolbar_enabled": actions,
        "objects_added": len(doc.Objects) - before,
    }


@step("pick the source point on the face")
def _():
    obj, doc, roof, face = state["pattern"], state["doc"], state["roof"], state["face"]
    field("pickSource").click()
    settle()
    p = face.valueAt(0.25, 0.6)
    Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", p.x, p.y, p.z)
    settle()
    u, v = face.Surface.parameter(p)
    return {
        "picked": [obj.SourceU, obj.SourceV],
        "expected": [u, v],
        "button_up": not field("pickSource").isChecked(),
        "curves": obj.Curves,
        "state": list(obj.State),
    }


@step("aim the source direction at a click")
def _():
    obj, doc, roof, face = state["pattern"], state["doc"], state["roof"], state["face"]
    field("aimSourceAngle").click()
    settle()
    su, sv = obj.SourceU, obj.SourceV
    s, p = face.valueAt(su, sv), face.valueAt(su + 0.15, sv + 0.1)
    Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", p.x, p.y, p.z)
    settle()
    # the angle from the face's u direction about its normal, by OpenCASCADE's own frame
    tu = face.tangentAt(su, sv)[0].normalize()
    n = face.normalAt(su, sv)
    e90 = n.cross(tu)
    d = p - s
    import math

    expected = math.degrees(math.atan2(d.dot(e90), d.dot(tu)))
    # the preview of the source geodesic: through the source, along the aimed direction
    import numpy as np

    preview = panel().preview
    state["preview"] = preview
    pts = preview.points
    k = int(np.argmin(np.linalg.norm(pts - np.array([s.x, s.y, s.z]), axis=1)))
    step = pts[min(k + 1, len(pts) - 1)] - pts[k]
    a = math.radians(obj.SourceAngle.Value)
    want = tu * math.cos(a) + e90 * math.sin(a)
    return {
        "preview_shown": preview.shown(),
        "preview_points": len(pts),
        "preview_through_source": float(np.linalg.norm(pts[k] - np.array([s.x, s.y, s.z]))),
        "preview_direction_cos": float(np.dot(step, [want.x, want.y, want.z]) / np.linalg.norm(step)),
        "angle": obj.SourceAngle.Value,
        "expected": expected,
        "button_up": not field("aimSourceAngle").isChecked(),
        "state": list(obj.State),
    }


@step("OK is one undo step; undo and redo")
def _():
    obj, doc = state["pattern"], state["doc"]
    name = obj.Name
    ok()
    out = {
        "dialog_after_ok": bool(Gui.Control.activeDialog()),
        "undo_steps": doc.UndoCount - state["undo_before_pattern"],
        "preview_after_ok": state["preview"].shown(),
    }
    doc.undo()
    out["after_undo"] = doc.getObject(name) is not None
    doc.redo()
    again = doc.getObject(name)
    out["after_redo"] = again is not None
    out["redo_width"] = again.Width.Value if again is not None else None
    doc.recompute()
    state["pattern"] = again
    return out


@step("Cancel removes a new object")
def _():
    doc, roof = state["doc"], state["roof"]
    p = state["face"].valueAt(0.4, 0.4)
    select((doc.Name, roof.Name, "Face1", p.x, p.y, p.z))
    before, undo = [o.Name for o in doc.Objects], doc.UndoCount
    Gui.runCommand("GeodesicPatterns_Pattern")
    settle()
    type_into(field("Width"), "2500 mm")
    mark = len(console_text())
    cancel()
    return {
        "left": [o.Name for o in new_objects(doc, before)],
        "undo_steps": doc.UndoCount - undo,
        "echo": console_since(mark),
        "dialog": bool(Gui.Control.activeDialog()),
    }


@step("double-click edits; Cancel restores")
def _():
    obj, doc = state["pattern"], state["doc"]
    undo = doc.UndoCount
    obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
    settle()
    opened = panel_form().objectName()
    type_into(field("Width"), "2 m")
    edited = obj.Width.Value
    mark = len(console_text())
    cancel()
    return {
        "opened": opened,
        "edited": edited,
        "restored": obj.Width.Value,
        "echo": console_since(mark),
        "undo_steps": doc.UndoCount - undo,
        "state": list(obj.State),
    }


@step("the MKS unit schema")
def _():
    obj = state["pattern"]
    App.Units.setSchema(metre_schema())  # lengths in metres
    try:
        Gui.ActiveDocument.setEdit(obj.Name, 0)
        settle()
        shown = field("Width").text()
        type_into(field("Width"), "1800 mm")
        typed = obj.Width.Value
        cancel()
        # a width finer than the field shows (1234.5 mm as "1.23 m") is kept when another field changes
        obj.Width = 1234.5
        state["doc"].recompute()
        Gui.ActiveDocument.setEdit(obj.Name, 0)
        settle()
        fine_shown = field("Width").text()
        type_into(field("SourceAngle"), "5 °")
        fine_kept = obj.Width.Value
        cancel()
    finally:
        App.Units.setSchema(0)
    obj.Width = 1500.0
    state["doc"].recompute()
    return {
        "shown": shown,
        "typed": typed,
        "restored": obj.Width.Value,
        "fine_shown": fine_shown,
        "fine_kept": fine_kept,
    }


def run_and_accept(obj, command, fields=()):
    """Selects obj, runs the command, types into its panel's fields ({name: text}), presses OK; the
    new object, the panel's name and its visible fields."""
    doc = state["doc"]
    select(obj)
    before = [o.Name for o in doc.Objects]
    Gui.runCommand(command)
    settle()
    form = panel_form()
    name = form.objectName() if form is not None else None
    for f, text in fields:
        w = field(f)
        if isinstance(w, QtGui.QComboBox):
            w.setCurrentIndex(w.findText(text))
            settle()
        else:
            type_into(w, text)
    widgets = {w.objectName(): w.metaObject().className() for w in form.findChildren(QtGui.QWidget) if w.isVisible()}
    ok()
    new = [o for o in new_objects(doc, before) if o.TypeId.endswith("FeaturePython")]
    return new[0] if new else None, name, widgets


@step("panels and unroll panels")
def _():
    pan, name, widgets = run_and_accept(state["pattern"], "GeodesicPatterns_Panels", [("MinRulingAngle", "15 °")])
    state["panels"] = pan
    flat, flat_name, flat_widgets = run_and_accept(pan, "GeodesicPatterns_Unroll", [("Spacing", "0.5 m")])
    state["flat"] = flat
    return {
        "panel": name,
        "ruling_angle": pan.MinRulingAngle.Value,
        "ruling_widget": widgets.get("MinRulingAngle"),
        "panels": pan.Panels,
        "panels_state": list(pan.State),
        "unroll_panel": flat_name,
        "spacing": flat.Spacing.Value,
        "flat_state": list(flat.State),
    }


@step("the preview: the edited object only, a coarse mesh first")
def _():
    from freecad.geodesic_patterns.gui.task_panels import base as panel_base

    doc, pat, pan = state["doc"], state["pattern"], state["panels"]
    width = pat.Width.Value
    saved = panel_base.COARSE_AFTER
    panel_base.COARSE_AFTER = 0.0  # every preview counts as slow: the second edit goes coarse first
    out = {}
    try:
        Gui.ActiveDocument.setEdit(pat.Name, 0)
        settle()
        out["full_triangles"] = pat.MeshTriangles
        out["dependents_box"] = bool(panel_form().findChildren(QtGui.QCheckBox, "updateDependents"))
        mark = len(console_text())
        type_into(field("Width"), "1600 mm")  # the first edit: on the full mesh (its time is not known yet)
        out["first"] = {"triangles": pat.MeshTriangles, "panels_state": list(pan.State), "echo": console_since(mark)}
        type_into(field("Width"), "1700 mm")  # previewed on the coarse mesh, then refined after a pause
        out["coarse"] = {"triangles": pat.MeshTriangles, "text": field("result").text(), "width": pat.Width.Value}
        settle(panel_base.REFINE_AFTER + 0.7)
        out["refined"] = {"triangles": pat.MeshTriangles, "text": field("result").text()}
        type_into(field("Width"), "1800 mm")  # coarse again, and OK before the pause
        out["coarse_again"] = pat.MeshTriangles
        ok()
        out["after_ok"] = {
            "triangles": pat.MeshTriangles,
            "width": pat.Width.Value,
            "pattern_state": list(pat.State),
            "panels_state": list(pan.State),
            "coarsening": getattr(pat.Proxy, "preview_coarsening", 1.0),
        }
    finally:
        panel_base.COARSE_AFTER = saved
        if Gui.Control.activeDialog():
            Gui.Control.closeDialog()
        pat.Width = width
        doc.recompute()
    return out


@step("legends of the false colours")
def _():
    from freecad.geodesic_patterns.gui import legend

    doc, pat, pan = state["doc"], state["pattern"], state["panels"]
    state["flat"].ViewObject.Visibility = False
    pat.ViewObject.Visibility = pan.ViewObject.Visibility = True
    settle(0.2)

    def shown():
        bars = legend.refresh(doc)
        return {kind: bar.texts() + [bar.isVisible()] for kind, bar in bars.items()}

    both = shown()
    os.makedirs(SHOTS, exist_ok=True)
    for kind, bar in legend.refresh(doc).items():
        bar.grab().save(os.path.join(SHOTS, "legend_%s.png" % kind))
    pat.ViewObject.Visibility = False
    settle(0.2)  # (the view provider schedules the refresh itself)
    after_hiding = {
        kind: bar.texts() for kind, bar in legend.LEGENDS.get(legend.view_key(legend.view_widget(doc)), {}).items()
    }
    pat.ViewObject.Visibility = True
    settle(0.2)
    mdi = mw().findChild(QtGui.QMdiArea)
    titles = [w.windowTitle() for w in mdi.subWindowList()] if mdi else None
    return {"both": both, "after_hiding": after_hiding, "max_offset": max(pan.PanelDeviation), "views": titles}


@step("curvature analysis")
def _():
    from freecad.geodesic_patterns.gui import legend

    doc, roof = state["doc"], state["roof"]
    p = state["face"].valueAt(0.5, 0.5)
    select((doc.Name, roof.Name, "Face1", p.x, p.y, p.z))
    before = [o.Name for o in doc.Objects]
    Gui.runCommand("GeodesicPatterns_Curvature")
    settle()
    name = panel_form().objectName()
    ok()
    obj = [o for o in new_objects(doc, before) if hasattr(o, "FaceCurvature")][0]
    state["curvature"] = obj
    for o in doc.Objects:
        if o.ViewObject is not None:
            o.ViewObject.Visibility = o is obj
    settle(0.2)
    bars = legend.refresh(doc)
    out = {
        "panel": name,
        "triangles": obj.MeshTriangles,
        "coloured": len(obj.FaceColors) if obj.ViewObject.Coloring else 0,
        "range": [obj.MinCurvature, obj.MaxCurvature],
        "legend": bars["ViewProviderCurvatureAnalysis"].texts() if "ViewProviderCurvatureAnalysis" in bars else None,
        "icon": os.path.basename(obj.ViewObject.Proxy.getIcon()),
    }
    if "ViewProviderCurvatureAnalysis" in bars:
        bars["ViewProviderCurvatureAnalysis"].grab().save(os.path.join(SHOTS, "legend_curvature.png"))
    Gui.SendMsgToActiveView("ViewFit")
    Gui.ActiveDocument.ActiveView.viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    settle()
    Gui.ActiveDocument.ActiveView.saveImage(os.path.join(SHOTS, "curvature_view.png"), 1000, 700, "White")
    obj.ViewObject.Visibility = False
    for o in (roof, state["pattern"], state["panels"]):
        o.ViewObject.Visibility = True
    return out


@step("the preferences page")
def _():
    from freecad.geodesic_patterns.gui import preferences

    page = preferences.PreferencesPage()
    page.loadSettings()
    loaded = {n: (w.currentText() if hasattr(w, "currentText") else w.text()) for n, (k, w) in page.widgets.items()}
    kind, material = page.widgets["Material"]
    material.setCurrentIndex(material.findText("Structural steel"))
    kind, thickness = page.widgets["Thickness"]
    thickness.setProperty("rawValue", 3.0)
    kind, unit = page.widgets["ReportUnit"]
    unit.setCurrentIndex(unit.findText("m"))
    page.saveSettings()
    p = App.ParamGet(preferences.PARAMS)
    return {
        "loaded": loaded,
        "saved": [p.GetString("Material"), p.GetFloat("Thickness"), p.GetString("ReportUnit")],
    }


@step("admissibility panel")
def _():
    # the preferences (Structural steel, 3 mm) are the new object's; the panel then types 1.8 cm
    adm, name, widgets = run_and_accept(state["panels"], "GeodesicPatterns_Admissibility", [])
    state["admissibility"] = adm
    from_preferences = [adm.Material, adm.Thickness.Value]
    adm.ViewObject.Proxy.doubleClicked(adm.ViewObject)
    settle()
    combo = field("Material")
    combo.setCurrentIndex(combo.findText("Timber"))
    settle()
    type_into(field("Thickness"), "1.8 cm")
    result_line = field("result").text()
    ok()
    from freecad.geodesic_patterns.gui import preferences

    App.ParamGet(preferences.PARAMS).SetString("ReportUnit", "mm")
    return {
        "result_line": result_line,
        "panel": name,
        "widgets": widgets,
        "from_preferences": from_preferences,
        "thickness": adm.Thickness.Value,
        "used": adm.UsedThickness.Value,
        "material": adm.Material,
        "icon": os.path.basename(adm.ViewObject.Proxy.getIcon()) if adm.ViewObject.Proxy else None,
        "state": list(adm.State),
    }


@step("nesting panel")
def _():
    doc = state["doc"]
    select(state["flat"])
    before = [o.Name for o in doc.Objects]
    Gui.runCommand("GeodesicPatterns_Nest")
    settle()
    out = {"panel": panel_form().objectName(), "custom_rows_before": field("BoardLength").isVisible()}
    combo = field("Board")
    combo.setCurrentIndex(combo.findText("custom"))
    settle()
    out["custom_rows"] = field("BoardLength").isVisible()
    type_into(field("BoardLength"), "12 m")
    type_into(field("BoardWidth"), "2.5 m")
    type_into(field("Kerf"), "4 mm")
    out["screenshot"] = shot("nesting_panel")
    shot("panels_after_nesting", view=True, only=[state["panels"]])
    ok()
    nest = [o for o in new_objects(doc, before) if hasattr(o, "Yield")][0]
    state["nesting"] = nest
    out.update(board=[nest.BoardLength.Value, nest.BoardWidth.Value, nest.Kerf.Value], yield_=nest.Yield)
    out["state"] = list(nest.State)
    return out


@step("shop drawings panel")
def _():
    sd, name, widgets = run_and_accept(state["flat"], "GeodesicPatterns_ShopDrawings", [("Project", "Roof A")])
    sd = sd or state["doc"].getObject("ShopDrawings")
    state["drawings"] = sd
    return {"panel": name, "project": sd.Project, "pages": len(sd.Pages), "state": list(sd.State)}


@step("export panel")
def _():
    doc, nest = state["doc"], state["nesting"]
    select(nest)
    undo = doc.UndoCount
    Gui.runCommand("GeodesicPatterns_Export")
    settle()
    form = panel_form().objectName()
    folder = os.path.join(OUT, "workshop")
    field("folder").setText(folder)
    settle()
    listing = field("files").text()
    shot("export_panel")
    ok()
    return {
        "panel": form,
        "listing": listing,
        "written": sorted(os.listdir(folder)) if os.path.isdir(folder) else [],
        "undo_steps": doc.UndoCount - undo,
        "dialog": bool(Gui.Control.activeDialog()),
    }


@step("web and gridshell laths panels")
def _():
    doc, roof = state["doc"], state["roof"]
    p = state["face"].valueAt(0.5, 0.5)
    select((doc.Name, roof.Name, "Face1", p.x, p.y, p.z))
    before = [o.Name for o in doc.Objects]
    Gui.runCommand("GeodesicPatterns_Web")
    settle()
    web_panel = panel_form().objectName()
    type_into(field("Width"), "3 m")
    ok()
    web = [o for o in new_objects(doc, before) if hasattr(o, "Families")][0]
    state["web"] = web
    laths, name, widgets = run_and_accept(web, "GeodesicPatterns_GridshellLaths", [("LathWidth", "8 cm")])
    state["laths"] = laths
    return {
        "web_panel": web_panel,
        "web_width": web.Width.Value,
        "web_state": list(web.State),
        "laths_panel": name,
        "lath_width": laths.LathWidth.Value,
        "laths": laths.Laths,
        "laths_state": list(laths.State),
    }


@step("make admissible is one undo step")
def _():
    doc, adm, pat, nest = state["doc"], state["admissibility"], state["pattern"], state["nesting"]
    nest.BoardWidth = 7000.0  # (room for the wider planks, for the nesting downstream)
    pat.Width = 1.3 * adm.AdmissibleWidth.Value  # wider than passes: make admissible narrows it
    doc.recompute()
    too_wide = [pat.Width.Value, adm.Admissible]
    select(adm)
    undo, mark = doc.UndoCount, len(console_text())
    Gui.runCommand("GeodesicPatterns_MakeAdmissible")
    settle()
    out = {
        "undo_steps": doc.UndoCount - undo,
        "echo": console_since(mark),
        "too_wide": too_wide,
        "admissible": adm.Admissible,
        "width": pat.Width.Value,
        "admissible_width": adm.AdmissibleWidth.Value,
    }
    pat.Width, nest.BoardWidth = 1500.0, 2500.0  # the design the later steps expect
    doc.recompute()
    return out


@step("a point on a mesh is in mm")
def _():
    import Mesh

    doc = state["doc"]
    scan = doc.addObject("Mesh::Feature", "Scan")
    scan.Mesh = Mesh.Mesh(os.path.join(os.environ["GEOPAT_TEST_DATA"], "cutty.off"))
    doc.recompute()
    select(scan)
    before = [o.Name for o in doc.Objects]
    Gui.runCommand("GeodesicPatterns_Geodesic")
    settle()
    geo = [o for o in new_objects(doc, before) if hasattr(o, "StartU")][0]
    u, name = geo.StartU, geo.Name
    widget = field("StartU").metaObject().className()
    type_into(field("StartU"), "%r cm" % (u / 10.0 + 0.2))  # 2 mm further along, typed in cm
    typed, geo_state = geo.StartU, list(geo.State)
    cancel()
    scan.ViewObject.Visibility = False
    return {"widget": widget, "u": u, "typed": typed, "state": geo_state, "left": doc.getObject(name) is not None}


@step("double-click opens every object's own panel")
def _():
    opened = {}
    for key in ("pattern", "panels", "flat", "admissibility", "nesting", "drawings", "curvature", "web", "laths"):
        obj = state[key]
        obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
        settle()
        form = panel_form()
        opened[key] = form.objectName() if form is not None and Gui.Control.activeDialog() else None
        if Gui.Control.activeDialog():
            cancel()
    return {"opened": opened}


@step("a closed panel keeps its widgets until Qt has deleted its form")
def _():
    """OK lets go of the panel's widgets only once Qt has deleted them (base.retire): FreeCAD 1.1
    under Python 3.14 aborted at OK when it was the other way round."""
    from freecad.geodesic_patterns.gui import shiboken
    from freecad.geodesic_patterns.gui.task_panels.base import QUANTITY_UNITS as QUANTITY
    from freecad.geodesic_patterns.gui.task_panels.base import RETIRED

    sb = shiboken()
    obj = state["pattern"]
    Gui.ActiveDocument.setEdit(obj.Name, 0)
    settle()
    first = panel()
    ok()
    out = {
        "kept_after_ok": first in RETIRED,
        "python_widgets_kept": first is not None
        and all(f.widget is not None for f in first.fields if f.kind not in QUANTITY),
        "freecad_widgets_let_go": first is not None
        and all(f.widget is None for f in first.fields if f.kind in QUANTITY),
        "form_deleted_by_qt": first is not None and not sb.isValid(first.kept_form),
    }
    Gui.ActiveDocument.setEdit(obj.Name, 0)
    settle()
    out["let_go_at_the_next_panel"] = first not in RETIRED
    out["retired"] = len(RETIRED)
    cancel()
    return out


@step("save and reopen")
def _():
    doc = state["doc"]
    path = os.path.join(OUT, "panels.FCStd")
    doc.saveAs(path)
    name = state["pattern"].Name
    App.closeDocument(doc.Name)
    again = App.openDocument(path)
    again.recompute()
    settle()
    obj = again.getObject(name)
    state.update(doc=again, pattern=obj)
    Gui.ActiveDocument.setEdit(obj.Name, 0)
    settle()
    form = panel_form()
    out = {"panel": form.objectName() if form else None, "width": field("Width").property("rawValue")}
    cancel()
    out["width_after"] = obj.Width.Value
    return out


@step("the panel and its buttons fit the combo view")
def _():
    """Last: it looks up the task view's buttons in the main window."""
    obj = state["pattern"]
    Gui.ActiveDocument.setEdit(obj.Name, 0)
    settle()
    form = panel_form()
    combo = task_docks()
    buttons = [b for box in mw().findChildren(QtGui.QDialogButtonBox) for b in box.buttons() if b.isVisible()]
    out = {
        "form_min_width": form.minimumSizeHint().width(),
        "combo_view_width": combo[0].width() if combo else None,
        "buttons": [b.text() for b in buttons],
        "buttons_inside": all(b.mapTo(combo[0], QtCore.QPoint(b.width(), 0)).x() <= combo[0].width() for b in buttons)
        if combo
        else None,
    }
    cancel()
    return out


def run():
    os.makedirs(OUT, exist_ok=True)
    try:
        # FreeCAD 1.1 animates a change of view: a picture taken right after shows the camera on its way
        App.ParamGet("User parameter:BaseApp/Preferences/View").SetBool("UseNavigationAnimations", False)
        Gui.activateWorkbench("GeodesicPatternsWorkbench")
        for name, fn in STEPS:
            try:
                result[name] = fn()
            except Exception:
                result[name] = {"error": traceback.format_exc()}
                if Gui.Control.activeDialog():
                    Gui.Control.closeDialog()
    finally:
        result["report"] = report_text()
        with open(os.path.join(OUT, "result.json"), "w") as f:
            json.dump(result, f, indent=1, default=str)
        os._exit(0)


QtCore.QTimer.singleShot(500, run)
