"""Runs inside a real FreeCAD window (under Xvfb): activates the workbench, runs the Geodesic
command on the example roof, accepts its task panel, and writes what it saw to
$GEOPAT_GUI_OUT/result.json with a screenshot of the 3D view. Launched by test_gui_smoke.py."""

import json
import os
import shutil
import traceback

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

OUT = os.environ.get("GEOPAT_GUI_OUT", "/tmp/geopat-gui")
result = {"steps": [], "ok": False}


def report_text():
    mw = Gui.getMainWindow()
    for w in mw.findChildren(QtGui.QTextEdit):
        if w.objectName() == "Report view":
            return w.toPlainText()
    return ""


def click_ok(mw):
    """Clicks the open task panel's OK button; whether there was one."""
    ok = [
        b
        for box in mw.findChildren(QtGui.QDialogButtonBox)
        for b in box.buttons()
        if box.buttonRole(b) == QtGui.QDialogButtonBox.AcceptRole
    ]
    if ok:
        ok[0].click()
    return bool(ok)


def run():
    try:
        os.makedirs(OUT, exist_ok=True)
        # FreeCAD 1.1 animates a change of view: a picture taken right after shows the camera on its way
        App.ParamGet("User parameter:BaseApp/Preferences/View").SetBool("UseNavigationAnimations", False)
        Gui.activateWorkbench("GeodesicPatternsWorkbench")
        result["workbench"] = Gui.activeWorkbench().name()
        result["steps"].append("workbench activated")
        mw = Gui.getMainWindow()
        result["toolbar"] = any(tb.windowTitle() == "Geodesic Patterns" for tb in mw.findChildren(QtGui.QToolBar))
        result["menu"] = any(a.text() == "Geodesic Patterns" for a in mw.menuBar().actions())
        doc = App.newDocument("Smoke")
        doc.UndoMode = 1
        Gui.runCommand("GeodesicPatterns_ExampleRoof")
        roof = doc.getObject("Roof")
        result["roof"] = roof is not None
        face = roof.Shape.Face1
        p = face.valueAt(0.2, 0.5)
        Gui.Selection.clearSelection()
        Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", p.x, p.y, p.z)
        Gui.runCommand("GeodesicPatterns_Geodesic")
        panel = Gui.Control.activeDialog()
        result["task_panel"] = bool(panel)
        geos = [o for o in doc.Objects if o.TypeId == "Part::FeaturePython"]
        result["geodesics"] = len(geos)
        geo = geos[0]
        # edit the angle in the task panel, as a user would, then press OK
        # found in the panel's form, not the main window's (whose findChildren would keep a wrapper
        # of every spin box Qt deletes later), and let go of before OK
        from freecad.geodesic_patterns.gui.task_panels.base import OPEN

        spin = OPEN[-1].form.findChildren(QtGui.QAbstractSpinBox, "Angle")
        result["angle_widget"] = bool(spin)
        result["angle_keyboard_tracking"] = spin[0].keyboardTracking() if spin else None
        spin[0].setProperty("rawValue", 15.0)
        Gui.updateGui()
        result["angle_after_edit"] = geo.Angle.Value
        del spin
        result["ok_button"] = click_ok(mw)
        Gui.updateGui()
        result["dialog_open_after_ok"] = bool(Gui.Control.activeDialog())
        result["state"] = list(geo.State)
        result["traced_length"] = geo.TracedLength.Value
        result["stop"] = geo.StopReason
        result["edge_count"] = len(geo.Shape.Edges)
        result["distance_to_face"] = max(
            face.distToShape(Part_vertex(geo.Shape.Edges[0], k / 20.0))[0] for k in range(21)
        )
        Gui.SendMsgToActiveView("ViewFit")
        Gui.ActiveDocument.ActiveView.viewIsometric()
        Gui.SendMsgToActiveView("ViewFit")
        Gui.updateGui()
        shot = os.path.join(OUT, "geodesic_view.png")
        Gui.ActiveDocument.ActiveView.saveImage(shot, 1200, 800, "White")
        result["screenshot"] = shot if os.path.exists(shot) else None
        doc.undo()
        result["after_undo"] = len([o for o in doc.Objects if o.TypeId == "Part::FeaturePython"])
        # Shortest geodesic: click the start on the face, run the command, click the end
        a, b = face.valueAt(0.15, 0.2), face.valueAt(0.85, 0.75)
        Gui.Selection.clearSelection()
        Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", a.x, a.y, a.z)
        Gui.runCommand("GeodesicPatterns_ShortestGeodesic")
        Gui.updateGui()
        result["shortest_panel"] = bool(Gui.Control.activeDialog())
        Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", b.x, b.y, b.z)  # the pick
        Gui.updateGui()
        click_ok(mw)
        Gui.updateGui()
        sg = [o for o in doc.Objects if o.Name.startswith("ShortestGeodesic")]
        result["shortest_count"] = len(sg)
        edge = sg[0].Shape.Edges[0]
        ends = [edge.Vertexes[0].Point, edge.Vertexes[-1].Point]
        result["shortest_ends"] = [min(e.distanceToPoint(a) for e in ends), min(e.distanceToPoint(b) for e in ends)]
        result["shortest_length"] = sg[0].GeodesicLength.Value
        result["shortest_chord"] = a.distanceToPoint(b)
        Gui.updateGui()
        shot2 = os.path.join(OUT, "shortest_view.png")
        Gui.ActiveDocument.ActiveView.saveImage(shot2, 1200, 800, "White")
        # Geodesic pattern: select the face, run the command, press OK
        c = face.valueAt(0.5, 0.5)

        def run_and_accept(select, command):
            """Selects (select()), runs the command, presses OK; whether its task panel opened."""
            Gui.Selection.clearSelection()
            select()
            Gui.runCommand(command)
            Gui.updateGui()
            opened = bool(Gui.Control.activeDialog())
            click_ok(mw)
            Gui.updateGui()
            return opened

        def run_on_face_and_accept(command):
            return run_and_accept(
                lambda: Gui.Selection.addSelection(doc.Name, roof.Name, "Face1", c.x, c.y, c.z), command
            )

        def run_command_on(obj, command, prefix):
            """Selects obj, runs a command (OK on its task panel, if it opens one); how many objects named
            prefix* exist then."""
            Gui.Selection.clearSelection()
            Gui.Selection.addSelection(obj)
            Gui.runCommand(command)
            Gui.updateGui()
            if Gui.Control.activeDialog():
                click_ok(mw)
                Gui.updateGui()
            return len([o for o in doc.Objects if o.Name.startswith(prefix) and "Invalid" not in o.State])

        def run_on_object_and_accept(obj, command):
            return run_and_accept(lambda: Gui.Selection.addSelection(obj), command)

        result["pattern_panel"] = run_on_face_and_accept("GeodesicPatterns_Pattern")
        pats = [o for o in doc.Objects if o.Name.startswith("GeodesicPattern")]
        result["pattern_curves"] = pats[0].Curves if pats else 0
        result["pattern_state"] = list(pats[0].State) if pats else ["missing"]
        Gui.updateGui()
        Gui.ActiveDocument.ActiveView.saveImage(os.path.join(OUT, "pattern_view.png"), 1200, 800, "White")
        # the level-set method, with FreeCAD's progress bar
        if pats:
            pats[0].Method = "level set"
            doc.recompute()
            Gui.updateGui()
            result["level_set_curves"] = pats[0].Curves
            result["level_set_state"] = list(pats[0].State)
        # Geodesic web: select the face, run the command, press OK
        result["web_panel"] = run_on_face_and_accept("GeodesicPatterns_Web")
        webs = [o for o in doc.Objects if o.Name.startswith("GeodesicWeb")]
        result["web_nodes"] = webs[0].Nodes if webs else 0
        result["web_state"] = list(webs[0].State) if webs else ["missing"]
        result["web_colours"] = len(set(tuple(c) for c in webs[0].ViewObject.LineColorArray)) if webs else 0
        if pats:
            pats[0].ViewObject.Visibility = False
        Gui.SendMsgToActiveView("ViewFit")
        Gui.updateGui()
        Gui.ActiveDocument.ActiveView.saveImage(os.path.join(OUT, "web_view.png"), 1200, 800, "White")

        # Panels along the pattern (back to the parallel transport method), then Unroll
        if pats:
            pats[0].Method = "parallel transport"
            doc.recompute()
            result["panels_panel"] = run_on_object_and_accept(pats[0], "GeodesicPatterns_Panels")
        pans = [o for o in doc.Objects if o.Name.startswith("Panels")]
        result["panels"] = pans[0].Panels if pans else 0
        result["panels_state"] = list(pans[0].State) if pans else ["missing"]
        result["panel_colours"] = len(pans[0].ViewObject.DiffuseColor) if pans else 0
        for o in webs + [roof]:
            o.ViewObject.Visibility = False
        Gui.updateGui()
        Gui.ActiveDocument.ActiveView.saveImage(os.path.join(OUT, "panels_view.png"), 1200, 800, "White")
        roof.ViewObject.Visibility = True
        if pans:
            result["unroll_panel"] = run_on_object_and_accept(pans[0], "GeodesicPatterns_Unroll")
        flats = [o for o in doc.Objects if o.Name.startswith("FlatPanels")]
        result["flat_panels"] = flats[0].Panels if flats else 0
        result["flat_state"] = list(flats[0].State) if flats else ["missing"]
        # admissibility, nesting, shop drawings and the workshop's files (PDF needs the GUI)
        if pans and flats:
            result["admissibility"] = run_command_on(pans[0], "GeodesicPatterns_Admissibility", "Admissibility")
            result["nesting"] = run_command_on(flats[0], "GeodesicPatterns_Nest", "Nesting")
            result["drawings"] = run_command_on(flats[0], "GeodesicPatterns_ShopDrawings", "ShopSheet")
            from freecad.geodesic_patterns import api

            # a second run makes no second set: the drawings follow the planks
            result["drawings_again"] = run_command_on(flats[0], "GeodesicPatterns_ShopDrawings", "ShopSheet")
            sd = doc.getObject("ShopDrawings")
            result["drawings_pages"] = len(sd.Pages)
            result["drawings_children"] = len(sd.ViewObject.Proxy.claimChildren()) - sd.Planks
            result["drawings_schedule_boards"] = sd.ScheduleSheet.get("J2")
            nest = doc.getObject("Nesting")
            files = api.export_pages(sd, os.path.join(OUT, "sheets"), overwrite=True)
            files += api.export_dxf(nest, os.path.join(OUT, "sheets", "panels.dxf"), overwrite=True)
            # the Export command: no undo step, lists its files, never replaces one unasked
            from freecad.geodesic_patterns.gui.commands import ExportCommand

            folder = os.path.join(OUT, "workshop")
            shutil.rmtree(folder, ignore_errors=True)
            undo_before = doc.UndoCount
            result["export_first"] = ExportCommand.export(nest, folder)
            written = sorted(os.listdir(folder))
            stamp = os.path.getmtime(os.path.join(folder, "panels.dxf"))
            result["export_unasked"] = ExportCommand.export(nest, folder)  # files exist, nobody asked: nothing
            result["export_kept"] = os.path.getmtime(os.path.join(folder, "panels.dxf")) == stamp

            class Yes:
                Yes, No = 1, 0

                @staticmethod
                def question(*args):
                    return 1

            result["export_replaced"] = ExportCommand.export(nest, folder, ask=Yes)
            result["export_files"] = written
            result["export_undo_steps"] = doc.UndoCount - undo_before
            result["exported"] = [os.path.basename(f) for f in files if os.path.getsize(f) > 0]
        if flats:
            for o in doc.Objects:
                o.ViewObject.Visibility = o is flats[0]
            Gui.ActiveDocument.ActiveView.viewTop()
            Gui.SendMsgToActiveView("ViewFit")
            Gui.updateGui()
            Gui.ActiveDocument.ActiveView.saveImage(os.path.join(OUT, "flat_view.png"), 1600, 1000, "White")
        # a shell of two faces picked on a box, and a mesh object, as bases
        box = doc.addObject("Part::Box", "Box")
        box.Length, box.Width, box.Height = 1000, 600, 400
        mesh = doc.addObject("Mesh::Feature", "Scan")
        import Mesh

        mesh.Mesh = Mesh.Mesh(os.path.join(os.environ["GEOPAT_TEST_DATA"], "cutty.off"))
        doc.recompute()

        def pick_two_faces():
            Gui.Selection.addSelection(doc.Name, box.Name, "Face6", 500.0, 300.0, 400.0)
            Gui.Selection.addSelection(doc.Name, box.Name, "Face2", 1000.0, 300.0, 200.0)

        result["shell_panel"] = run_and_accept(pick_two_faces, "GeodesicPatterns_Pattern")
        shell_pats = [o for o in doc.Objects if o.Name.startswith("GeodesicPattern") and o.Face[0] == box]
        result["shell_pattern"] = (
            (list(shell_pats[0].Face[1]), shell_pats[0].Curves, list(shell_pats[0].State)) if shell_pats else None
        )
        result["mesh_panel"] = run_and_accept(lambda: Gui.Selection.addSelection(mesh), "GeodesicPatterns_Geodesic")
        mesh_geos = [o for o in doc.Objects if o.Name.startswith("Geodesic") and o.Face[0] == mesh]
        result["mesh_geodesic"] = (mesh_geos[0].TracedLength.Value, list(mesh_geos[0].State)) if mesh_geos else None
        # a document saved by version 0.1.0 (view providers then in features/): they restore
        saved = App.openDocument(os.path.join(os.environ["GEOPAT_TEST_DATA"], "documents", "workbench_0.1.0.FCStd"))
        restored = {}
        for o in saved.Objects:
            if o.TypeId.endswith("Python") and o.ViewObject is not None and hasattr(o.ViewObject, "Proxy"):
                restored[o.Name] = type(o.ViewObject.Proxy).__name__ if o.ViewObject.Proxy is not None else None
        result["saved_view_providers"] = restored
        saved.recompute()
        Gui.updateGui()
        pat = saved.getObject("GeodesicPattern")
        result["saved_pattern_colours"] = len(pat.ViewObject.LineColorArray) if pat else 0
        result["saved_pattern_edges"] = len(pat.Shape.Edges) if pat else -1
        App.closeDocument(saved.Name)
        # a document made without the GUI: its objects get the view providers when it opens
        headless = App.openDocument(os.environ["GEOPAT_HEADLESS_DOC"])
        result["headless_view_providers"] = {
            o.Name: type(o.ViewObject.Proxy).__name__ for o in headless.Objects if o.TypeId.endswith("Python")
        }
        headless.recompute()
        Gui.updateGui()
        hpan = headless.getObject("Panels")
        result["headless_panel_colours"] = (len(hpan.ViewObject.DiffuseColor), len(hpan.Shape.Faces)) if hpan else None
        App.closeDocument(headless.Name)
        result["report"] = report_text()
        result["ok"] = True
    except Exception:
        result["error"] = traceback.format_exc()
        result["report"] = report_text()
    with open(os.path.join(OUT, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    os._exit(0)


def Part_vertex(edge, t):
    import Part

    a, b = edge.FirstParameter, edge.LastParameter
    return Part.Vertex(edge.valueAt(a + t * (b - a)))


QtCore.QTimer.singleShot(500, run)
