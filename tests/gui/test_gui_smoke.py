"""GUI smoke test: a real FreeCAD window under Xvfb loads the workbench from a user Mod
folder, runs the Geodesic command on the example roof and saves a screenshot."""

import os
import subprocess

import pytest
from gui_runner import HERE, OUT, gui_environment, run_in_freecad


@pytest.fixture(scope="module")
def gui_result():
    out = os.path.join(OUT, "gui")
    env = gui_environment(out)
    # a document made by a script without the GUI, for the GUI to open
    env["GEOPAT_HEADLESS_DOC"] = os.path.join(out, "headless.FCStd")
    made = subprocess.run(
        ["freecadcmd", os.path.join(HERE, "headless_document.py")], env=env, capture_output=True, text=True, timeout=300
    )
    assert os.path.exists(env["GEOPAT_HEADLESS_DOC"]), made.stdout + made.stderr
    return run_in_freecad(os.path.join(HERE, "smoke_script.py"), env, timeout=300)


def test_workbench_loads(gui_result):
    assert gui_result.get("error") is None, gui_result.get("error")
    assert gui_result["workbench"] == "GeodesicPatternsWorkbench"
    assert gui_result["toolbar"] and gui_result["menu"]


def test_geodesic_command_makes_an_edge_on_the_face(gui_result):
    assert gui_result["ok"], gui_result.get("error")
    assert gui_result["task_panel"]
    assert gui_result["geodesics"] == 1
    assert gui_result["angle_widget"] and gui_result["angle_after_edit"] == 15.0
    # typed numbers recompute on Enter, not on every keystroke (issue 13)
    assert gui_result["angle_keyboard_tracking"] is False
    assert gui_result["ok_button"] and not gui_result["dialog_open_after_ok"]
    assert gui_result["state"] == ["Up-to-date"] or gui_result["state"] == []
    assert gui_result["edge_count"] == 1
    assert gui_result["traced_length"] > 1000.0
    assert gui_result["distance_to_face"] < 1e-3


def test_report_view_has_no_error(gui_result):
    text = gui_result["report"]
    for bad in ("Traceback", "Error", "Exception"):
        assert bad not in text, text


def test_undo_removes_the_geodesic(gui_result):
    assert gui_result["after_undo"] == 0


def test_screenshot_saved(gui_result):
    shot = gui_result["screenshot"]
    assert shot and os.path.getsize(shot) > 10000


def test_shortest_geodesic_command_with_a_picked_end(gui_result):
    assert gui_result["ok"], gui_result.get("error")
    assert gui_result["shortest_panel"] and gui_result["shortest_count"] == 1
    start_gap, end_gap = gui_result["shortest_ends"]
    assert start_gap < 1e-3 and end_gap < 1e-3  # the picked end was taken
    assert gui_result["shortest_chord"] <= gui_result["shortest_length"] < 1.1 * gui_result["shortest_chord"]


def test_pattern_command(gui_result):
    assert gui_result["ok"], gui_result.get("error")
    assert gui_result["pattern_panel"]
    assert gui_result["pattern_curves"] >= 10
    assert "Invalid" not in gui_result["pattern_state"]


def test_level_set_method_in_the_gui(gui_result):
    assert gui_result["level_set_curves"] >= 10
    assert "Invalid" not in gui_result["level_set_state"]


def test_web_command(gui_result):
    assert gui_result["web_panel"]
    assert gui_result["web_nodes"] >= 20
    assert "Invalid" not in gui_result["web_state"]
    assert gui_result["web_colours"] == 2  # each family in its own colour


def test_panels_and_unroll_commands(gui_result):
    assert gui_result["panels_panel"] and gui_result["unroll_panel"]
    assert gui_result["panels"] >= 10 and "Invalid" not in gui_result["panels_state"]
    assert gui_result["panel_colours"] == gui_result["panels"]  # one false colour per panel
    assert gui_result["flat_panels"] == gui_result["panels"] and "Invalid" not in gui_result["flat_state"]


def test_fabrication_commands_and_pdf_export(gui_result):
    assert gui_result["admissibility"] >= 1 and gui_result["nesting"] == 1  # (and its table)
    assert gui_result["drawings"] >= 2  # plank pages and the schedule
    assert gui_result["drawings_again"] == gui_result["drawings"]  # no second set
    # the tree shows its sheets, the schedule's spreadsheet and the planks' shapes under it
    assert gui_result["drawings_children"] == gui_result["drawings_pages"] + 1
    assert gui_result["drawings_schedule_boards"]  # the nesting's boards, found by the command
    assert "sheets.pdf" in gui_result["exported"] and "panels.dxf" in gui_result["exported"]
    # Export for the workshop: the DXF, the schedule and the drawings' sheets; no undo step; asks first
    assert gui_result["export_first"] is True
    assert {"panels.dxf", "schedule.csv", "sheets"} <= set(gui_result["export_files"])
    assert gui_result["export_unasked"] is None and gui_result["export_kept"]
    assert gui_result["export_replaced"] is True
    assert gui_result["export_undo_steps"] == 0
    assert any(f.endswith(".svg") for f in gui_result["exported"])


def test_commands_take_a_shell_of_picked_faces_and_a_mesh(gui_result):
    assert gui_result["ok"], gui_result.get("error")
    assert gui_result["shell_panel"] and gui_result["mesh_panel"]
    subs, curves, state = gui_result["shell_pattern"]
    assert subs == ["Face6", "Face2"] and curves >= 5 and "Invalid" not in state
    traced, state = gui_result["mesh_geodesic"]
    assert traced > 1.0 and "Invalid" not in state


def test_view_providers_of_a_document_saved_by_0_1_0_restore(gui_result):
    assert gui_result["ok"], gui_result.get("error")
    vps = gui_result["saved_view_providers"]
    for name in ("Geodesic", "ShortestGeodesic", "GeodesicPattern", "GeodesicWeb", "Panels", "FlatPanels", "Nesting"):
        assert vps.get(name, "").startswith("ViewProvider"), (name, vps)
    # after a recompute the pattern colours itself from its results, one colour per edge
    assert gui_result["saved_pattern_colours"] == gui_result["saved_pattern_edges"] > 0


def test_a_document_made_without_the_gui_gets_view_providers_when_opened(gui_result):
    assert gui_result["ok"], gui_result.get("error")
    vps = gui_result["headless_view_providers"]
    assert vps.get("GeodesicPattern") == "ViewProviderGeodesicPattern", vps
    assert vps.get("Panels") == "ViewProviderPanels", vps
    # and the panels colour themselves by their offset from the surface, one colour per face
    colours, faces = gui_result["headless_panel_colours"]
    assert colours == faces > 0
