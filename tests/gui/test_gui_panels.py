"""The task panels driven as a user would, in a real FreeCAD window under Xvfb (panels_script.py):
one test per step, named as the step, so a failure says which."""

import os

import pytest
from gui_runner import HERE, OUT, gui_environment, run_in_freecad


@pytest.fixture(scope="module")
def steps():
    out = os.path.join(OUT, "gui_panels")
    return run_in_freecad(os.path.join(HERE, "panels_script.py"), gui_environment(out), timeout=600)


def step(steps, name):
    got = steps.get(name)
    assert got is not None, "the step %r did not run" % name
    assert "error" not in got, "%s:\n%s" % (name, got["error"])
    return got


def test_the_pattern_panel_has_unit_fields(steps):
    got = step(steps, "open the pattern panel")
    assert got["form"] == "PatternTaskPanel"
    assert got["width_widget"] == got["angle_widget"] == got["source_angle_widget"] == "Gui::QuantitySpinBox"


def test_a_length_typed_in_metres(steps):
    got = step(steps, "type 1.5 m into the width")
    assert got["width"] == 1500.0  # not 1.5 mm
    assert "GeodesicPattern').Width = '1500.0 mm'" in got["echo"]  # the console shows the Python
    assert ".recompute([" in got["echo"] and got["state"] == ["Up-to-date"] and got["curves"] > 10
    assert os.path.getsize(got["screenshot"]) > 10000


def test_only_the_chosen_methods_rows_show(steps):
    got = step(steps, "show the rows of the chosen method")
    assert got["visible"]["parallel transport"] == {"Angle": True, "Tolerance": False, "Lambda": False}
    assert got["visible"]["piecewise evolution"] == {"Angle": False, "Tolerance": True, "Lambda": False}
    assert ".Method = 'piecewise evolution'" in got["echo"]


def test_commands_are_greyed_while_a_panel_is_open(steps):
    got = step(steps, "commands greyed while the panel is open")
    assert not any(got["active"].values()), got["active"]
    assert got["toolbar_enabled"] == {"Geodesic pattern": False}
    assert got["objects_added"] == 0  # no orphan


def test_the_source_is_picked_on_the_face(steps):
    got = step(steps, "pick the source point on the face")
    assert got["picked"] == pytest.approx(got["expected"], abs=1e-7)
    assert got["button_up"] and got["state"] == ["Up-to-date"]


def test_the_source_direction_is_aimed_at_a_click(steps):
    got = step(steps, "aim the source direction at a click")
    assert abs(got["angle"] - got["expected"]) < 1e-6 and got["button_up"]
    assert got["state"] == ["Up-to-date"]
    # the source geodesic is previewed through the source, along the aimed direction
    assert got["preview_shown"] and got["preview_points"] > 10
    assert got["preview_through_source"] < 1.0 and got["preview_direction_cos"] > 0.999


def test_ok_is_one_undo_step(steps):
    got = step(steps, "OK is one undo step; undo and redo")
    assert not got["dialog_after_ok"] and got["undo_steps"] == 1 and not got["preview_after_ok"]
    assert not got["after_undo"] and got["after_redo"] and got["redo_width"] == 1500.0


def test_cancel_removes_the_new_object(steps):
    got = step(steps, "Cancel removes a new object")
    assert got["left"] == [] and got["undo_steps"] == 0 and not got["dialog"]
    assert "removeObject('GeodesicPattern001')" in got["echo"]


def test_cancel_restores_an_edited_object(steps):
    got = step(steps, "double-click edits; Cancel restores")
    assert got["opened"] == "PatternTaskPanel"
    assert got["edited"] == 2000.0 and got["restored"] == 1500.0
    assert ".Width = '1500.0 mm'" in got["echo"] and got["undo_steps"] == 0


def test_the_user_unit_schema_is_shown(steps):
    got = step(steps, "the MKS unit schema")
    assert got["shown"].endswith(" m") and not got["shown"].endswith("mm"), got["shown"]
    assert got["typed"] == 1800.0 and got["restored"] == 1500.0
    # shown rounded ("1.23 m"), kept exact when another field is edited (it was written back as 1230)
    assert got["fine_shown"] == "1.23 m" and got["fine_kept"] == 1234.5


def test_panels_and_unroll_panels(steps):
    got = step(steps, "panels and unroll panels")
    assert got["panel"] == "PanelsTaskPanel" and got["unroll_panel"] == "UnrollTaskPanel"
    assert got["ruling_angle"] == 15.0 and got["ruling_widget"] == "Gui::QuantitySpinBox"
    assert got["spacing"] == 500.0 and got["panels"] > 10
    assert got["panels_state"] == got["flat_state"] == ["Up-to-date"]


def test_the_preview_recomputes_the_edited_object_on_a_coarse_mesh_first(steps):
    got = step(steps, "the preview: the edited object only, a coarse mesh first")
    full = got["full_triangles"]
    assert got["dependents_box"]  # the pattern has panels depending on it
    # an edit recomputes the pattern only: its panels wait (touched) for OK
    assert got["first"]["triangles"] == full and "Touched" in got["first"]["panels_state"]
    assert ".recompute([App.getDocument(" in got["first"]["echo"]
    # a slow preview: the next edit on a mesh 2x coarser (about a quarter of the triangles), said so
    assert got["coarse"]["triangles"] < 0.5 * full and got["coarse"]["width"] == 1700.0
    assert "coarser" in got["coarse"]["text"]
    # refined on the full mesh after a pause
    assert got["refined"]["triangles"] == full and "coarser" not in got["refined"]["text"]
    # OK right after a coarse preview: what is kept is full, the dependents recomputed
    assert got["coarse_again"] < 0.5 * full
    after = got["after_ok"]
    assert after["triangles"] == full and after["width"] == 1800.0 and after["coarsening"] == 1.0
    assert after["pattern_state"] == ["Up-to-date"] and after["panels_state"] == ["Up-to-date"]


def test_every_false_colour_view_has_a_legend_with_values_and_units(steps):
    got = step(steps, "legends of the false colours")
    pattern, planks = got["both"]["ViewProviderGeodesicPattern"], got["both"]["ViewProviderPanels"]
    assert pattern == ["Pattern: spacing off the width", "≥ 10 %", "5 %", "0 %", True]
    assert planks[0] == "Planks: offset from the surface" and planks[-1] is True
    assert planks[1] == "%.3g mm" % got["max_offset"] and planks[3] == "0 mm"
    # hidden, the pattern's legend goes; the planks' stays
    assert list(got["after_hiding"]) == ["ViewProviderPanels"]


def test_the_curvature_analysis_colours_every_triangle_with_a_legend(steps):
    got = step(steps, "curvature analysis")
    assert got["panel"] == "CurvatureTaskPanel" and got["icon"] == "CurvatureAnalysis.svg"
    assert got["coloured"] == got["triangles"] > 100
    lo, hi = got["range"]
    top = max(-lo, hi)
    assert got["legend"] == ["Gaussian curvature", "%.3g 1/m²" % top, "0 1/m²", "%.3g 1/m²" % -top]


def test_the_preferences_page_stores_its_settings(steps):
    got = step(steps, "the preferences page")
    assert got["loaded"]["Material"] == "Timber" and got["loaded"]["Board"] == "auto"  # the defaults
    assert got["saved"] == ["Structural steel", 3.0, "m"]


def test_admissibility_panel(steps):
    got = step(steps, "admissibility panel")
    assert got["panel"] == "AdmissibilityTaskPanel"
    assert got["widgets"]["Material"] == "QComboBox" and got["widgets"]["Thickness"] == "Gui::QuantitySpinBox"
    assert got["from_preferences"] == ["Structural steel", 3.0]  # the command took the preferences
    assert got["material"] == "Timber" and got["thickness"] == got["used"] == 18.0  # then typed as 1.8 cm
    assert " at 0.0180 m: " in got["result_line"], got["result_line"]  # the report unit preferred, m
    assert got["icon"] == "Admissibility.svg" and got["state"] == ["Up-to-date"]


def test_nesting_panel(steps):
    got = step(steps, "nesting panel")
    assert got["panel"] == "NestingTaskPanel"
    assert not got["custom_rows_before"] and got["custom_rows"]  # a custom board's size only for Board = custom
    assert got["board"] == [12000.0, 2500.0, 4.0] and got["yield_"] > 0 and got["state"] == ["Up-to-date"]


def test_shop_drawings_panel(steps):
    got = step(steps, "shop drawings panel")
    assert got["panel"] == "ShopDrawingsTaskPanel" and got["project"] == "Roof A" and got["pages"] >= 2


def test_export_panel_lists_and_writes_the_files(steps):
    got = step(steps, "export panel")
    assert got["panel"] == "ExportTaskPanel" and "panels.dxf" in got["listing"] and "schedule.csv" in got["listing"]
    assert {"panels.dxf", "schedule.csv", "sheets"} <= set(got["written"])
    assert got["undo_steps"] == 0 and not got["dialog"]


def test_web_and_gridshell_laths_panels(steps):
    got = step(steps, "web and gridshell laths panels")
    assert got["web_panel"] == "WebTaskPanel" and got["web_width"] == 3000.0 and got["web_state"] == ["Up-to-date"]
    assert got["laths_panel"] == "LathsTaskPanel" and got["lath_width"] == 80.0  # typed as 8 cm
    assert got["laths"] > 5 and got["laths_state"] == ["Up-to-date"]


def test_make_admissible_is_one_undo_step_echoed(steps):
    got = step(steps, "make admissible is one undo step")
    assert got["too_wide"][1] is False  # 1.3 times the admissible width fails
    assert got["undo_steps"] == 1 and "api.make_admissible(" in got["echo"]
    assert got["admissible"] and got["width"] < got["too_wide"][0]


def test_a_point_on_a_mesh_is_a_length(steps):
    got = step(steps, "a point on a mesh is in mm")
    assert got["widget"] == "Gui::QuantitySpinBox"
    assert got["typed"] == pytest.approx(got["u"] + 2.0, abs=1e-9)  # typed in cm, stored in mm
    assert got["state"] == ["Up-to-date"]
    assert got["left"] is False  # Cancel removed the new geodesic


def test_double_click_opens_each_objects_panel(steps):
    got = step(steps, "double-click opens every object's own panel")
    assert got["opened"] == {
        "pattern": "PatternTaskPanel",
        "panels": "PanelsTaskPanel",
        "flat": "UnrollTaskPanel",
        "admissibility": "AdmissibilityTaskPanel",
        "nesting": "NestingTaskPanel",
        "drawings": "ShopDrawingsTaskPanel",
        "curvature": "CurvatureTaskPanel",
        "web": "WebTaskPanel",
        "laths": "LathsTaskPanel",
    }


def test_a_closed_panel_keeps_its_widgets_until_qt_has_deleted_its_form(steps):
    got = step(steps, "a closed panel keeps its widgets until Qt has deleted its form")
    assert got["kept_after_ok"] and got["python_widgets_kept"] and got["freecad_widgets_let_go"]
    assert got["form_deleted_by_qt"], "Qt did not delete the closed panel's form"
    assert got["let_go_at_the_next_panel"] and got["retired"] <= 2, got


def test_a_saved_document_reopens_in_its_panel(steps):
    got = step(steps, "save and reopen")
    assert got["panel"] == "PatternTaskPanel" and got["width"] == 1500.0 and got["width_after"] == 1500.0


def test_the_panel_fits_the_default_combo_view(steps):
    got = step(steps, "the panel and its buttons fit the combo view")
    print(
        "\npattern panel: %d px wide at least, in a combo view of %d px"
        % (got["form_min_width"], got["combo_view_width"])
    )
    assert got["form_min_width"] <= got["combo_view_width"]
    assert got["buttons"] == ["OK", "Cancel"] and got["buttons_inside"]


def test_no_error_in_the_report_view(steps):
    for bad in ("Traceback", "Error", "Exception"):
        assert bad not in steps["report"], steps["report"]
