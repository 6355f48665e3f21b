"""Shop drawings as parametric as the model (issue 14): after every change of width, method,
material and surface the pages show what the model holds, no more and no less.

The oracle for each dimension is the flat plank itself (the extent of its outline's points, taken
from the Panels result), not the shapes the drawings made; the oracle for the sheets is the
layout's arithmetic (planks a sheet from the scale and the widest plank)."""

import math
import os

import FreeCAD as App
import numpy as np
import Part
import pytest
from conftest import RESOURCES, ROOT, end_cut_setbacks

from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import sheets


def _roof_chain(doc, width=1500.0, method="parallel transport"):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=width, method=method, source_angle=0.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    nest = api.make_nesting(flat, board_length=6000.0, board_width=2500.0, kerf=5.0)
    adm = api.make_admissibility(pan, "Timber", thickness=24.0)
    doc.recompute()
    return roof, pat, pan, flat, nest, adm


def _plank_extents(pan):
    """(ids, overall lengths, overall widths, end cuts' set-backs) of the flat planks, from their
    outline points (not from what the drawings were made from)."""
    res = pan.Proxy.panels_result(pan)
    lengths, widths, cuts = [], [], []
    for f, panel in zip(res.flats, res.panels):
        pts = np.vstack([f.left, f.right])
        lengths.append(float(np.ptp(pts[:, 0])))
        widths.append(float(np.ptp(pts[:, 1])))
        cuts.append(end_cut_setbacks(f, panel))
    return list(res.ids), lengths, widths, cuts


def assert_drawings_show_the_model(sd, pan, material=None):
    """Every number and every page of the ShopDrawings object `sd` agrees with the Panels `pan`."""
    doc = sd.Document
    assert "Invalid" not in sd.State and "Touched" not in sd.State, sd.State
    ids, lengths, widths, cuts = _plank_extents(pan)
    n = len(ids)
    assert sd.Planks == n == len(sd.PlankViews) == len(sd.LengthDimensions) == len(sd.WidthDimensions)
    assert len(sd.PlankLabels) == len(sd.PlankShapes) == n
    # the sheets: as many as the layout's arithmetic asks for, plus the schedule's
    scale = getattr(sd, "DrawingScale", 0) or sheets.choose_scale(
        max(lengths), 420.0 - 2 * 20.0 - 15.0, max(widths), 297.0 - 82.0
    )
    # a row: the widest plank at the scale, or its label's lines (5 mm, 1.2 apart) where taller
    label_height = 1.2 * 5.0 * max(len(lab.Text) for lab in sd.PlankLabels)
    rows = int((297.0 - 82.0) // (max(max(widths) / scale, label_height) + 16.0))
    assert sd.Scale == scale
    pages = list(sd.Pages)
    assert len(pages) == math.ceil(n / rows) + 1
    for i, pid in enumerate(ids):
        view, dl, dw, label = sd.PlankViews[i], sd.LengthDimensions[i], sd.WidthDimensions[i], sd.PlankLabels[i]
        page = pages[i // rows]
        assert view in page.Views and dl in page.Views and dw in page.Views and label in page.Views, pid
        assert all(view not in p.Views for p in pages if p != page), pid
        # the dimensions read the plank (measured on the view as it is drawn now)
        assert dl.getRawValue() == pytest.approx(lengths[i], rel=1e-6, abs=1e-3), pid
        assert dw.getRawValue() == pytest.approx(widths[i], rel=1e-6, abs=1e-3), pid
        assert dl.References2D[0][0] == view and dw.References2D[0][0] == view
        # the sheet shows whole mm whatever the unit schema (1.1's would give 30352 mm as "30")
        for d in (dl, dw, sd.StartCutDimensions[i], sd.EndCutDimensions[i]):
            assert d.Arbitrary and d.FormatSpec == "%.0f" % d.getRawValue(), (pid, d.FormatSpec)
        # the end cuts: how far each is set back across the plank
        assert sd.StartCutDimensions[i].getRawValue() == pytest.approx(cuts[i][0], abs=1e-3), pid
        assert sd.EndCutDimensions[i].getRawValue() == pytest.approx(cuts[i][1], abs=1e-3), pid
        assert sd.StartCutDimensions[i] in page.Views and sd.EndCutDimensions[i] in page.Views
        assert label.Text[0] == pid
        assert abs(float(view.Scale) - 1.0 / scale) < 1e-12
    assert sd.Dimensions == [
        "%s %.1f x %.1f, end cuts %.1f and %.1f" % (p, a, b, c[0], c[1])
        for p, a, b, c in zip(ids, lengths, widths, cuts)
    ]
    assert max(max(c) for c in cuts) > 50.0  # (the roof's border is oblique to the planks: real set-backs)
    # the title blocks
    for k, page in enumerate(pages):
        texts = page.Template.EditableTexts
        assert texts["sheet"] == "%d / %d" % (k + 1, len(pages))
        assert texts["count"] == "Panels: %d" % n
        assert texts["scale"] == ("-" if k == len(pages) - 1 else "1:%d" % scale)
        if material is not None:
            assert texts["material"] == material
    first = [ids[i] for i in range(n) if i // rows == 0]
    assert pages[0].Template.EditableTexts["title"] == "Planks %s to %s" % (first[0], first[-1])
    # the schedule: one row a plank, nothing left over from an earlier recompute
    sheet = sd.ScheduleSheet
    assert sheet.get("A1") == "Panel"
    assert [sheet.get("A%d" % (i + 2)) for i in range(n)] == ids
    assert sheet.get("B2") == "%.1f" % pan.Proxy.panels_result(pan).flats[0].length
    with pytest.raises(Exception):
        sheet.get("A%d" % (n + 2))
    assert sd.ScheduleView in pages[-1].Views
    # the joints of the nesting: on the plank's label and in the schedule
    if sd.Nesting is not None:
        for i, line in enumerate(sd.Nesting.Joints):
            pid, xs = line.split(":")
            xs = xs.strip()
            if xs:  # (a plank shorter than the stock has no joint: an empty cell, its ID alone)
                assert sheet.get("K%d" % (i + 2)) == xs
                assert list(sd.PlankLabels[i].Text) == [pid, "joints " + xs]
            else:
                assert list(sd.PlankLabels[i].Text) == [pid]
    # nothing stale anywhere: every TechDraw object of the document belongs to these drawings
    owned = {o.Name for o in sd.Proxy.owned(sd)}
    techdraw = {o.Name for o in doc.Objects if o.TypeId.startswith("TechDraw::")}
    assert techdraw <= owned, techdraw - owned
    bad = [o.Name for o in doc.Objects if "Invalid" in o.State or "Error" in o.State or "Touched" in o.State]
    assert not bad, bad


def test_shop_drawings_follow_width_material_and_method(doc, tmp_path):
    roof, pat, pan, flat, nest, adm = _roof_chain(doc)
    sd = api.make_shop_drawings(flat, project="Test roof", nesting=nest, admissibility=adm)
    doc.recompute()
    assert_drawings_show_the_model(sd, pan, material="Timber 24 mm")
    assert sd.Pages[0].Template.EditableTexts["project"] == "Test roof"
    assert sd.Pages[0].Template.Template.endswith("A3_Landscape_GeodesicPatterns.svg")
    n_before = pan.Panels
    # the nesting's boards and the admissibility's utilisation are in the schedule
    sheet = sd.ScheduleSheet
    assert all(int(sheet.get("I%d" % (i + 2))) >= 1 for i in range(n_before))  # pieces
    assert all(float(sheet.get("H%d" % (i + 2))) > 0 for i in range(n_before))  # utilisation
    assert all(sheet.get("J%d" % (i + 2)).startswith("B") for i in range(n_before))  # boards
    texts = sd.Pages[0].Template.EditableTexts
    assert texts["boards"] == "%d, yield %.1f %%" % (nest.Boards, 100 * nest.Yield)
    assert texts["utilisation"] == "max %.2f" % adm.MaxUtilisation
    # wider planks: fewer of them, other lengths; views, dimensions and sheets follow
    pat.Width = 2000.0
    doc.recompute()
    assert pan.Panels < n_before
    assert_drawings_show_the_model(sd, pan, material="Timber 24 mm")
    # narrower: more planks than ever (new views and a new sheet)
    pat.Width = 1000.0
    doc.recompute()
    assert pan.Panels > n_before
    assert_drawings_show_the_model(sd, pan, material="Timber 24 mm")
    # another material and thickness: every title block and the schedule
    adm.Material = "Plywood"
    adm.Thickness = 18.0
    doc.recompute()
    assert_drawings_show_the_model(sd, pan, material="Plywood 18 mm")
    assert (sd.ScheduleSheet.get("F2"), sd.ScheduleSheet.get("G2")) == ("Plywood", "18.0")
    # another pattern method
    pat.Method = "evolution"
    doc.recompute()
    assert_drawings_show_the_model(sd, pan, material="Plywood 18 mm")
    # a bigger sheet: new templates, another scale
    sd.SheetSize = "A1"
    doc.recompute()
    assert sd.Pages[0].Template.Template.endswith("A1_Landscape_GeodesicPatterns.svg")
    assert sd.Pages[0].Template.EditableTexts["size"] == "A1"
    with pytest.raises(RuntimeError, match="GUI"):
        api.export_pages(sd, str(tmp_path))


def test_shop_drawings_follow_another_surface(doc):
    roof, pat, pan, flat, nest, adm = _roof_chain(doc, width=2000.0)
    sd = api.make_shop_drawings(flat)
    doc.recompute()
    assert_drawings_show_the_model(sd, pan)
    # the roof with a hole of tests/data: trimmed planks, other counts
    shape = Part.Shape()
    shape.read(os.path.join(os.path.dirname(__file__), "..", "data", "roof_hole.brep"))
    roof.Shape = shape
    pat.SourceU, pat.SourceV = 0.2, 0.5
    doc.recompute()
    assert_drawings_show_the_model(sd, pan)


def test_undo_of_a_width_change_gives_back_the_drawings_of_the_old_width(doc):
    doc.UndoMode = 1
    roof, pat, pan, flat, nest, adm = _roof_chain(doc)
    doc.openTransaction("drawings")
    sd = api.make_shop_drawings(flat)
    doc.recompute()
    doc.commitTransaction()
    names = sorted(o.Name for o in doc.Objects)
    doc.openTransaction("width")
    pat.Width = 2000.0
    doc.recompute()
    doc.commitTransaction()
    assert_drawings_show_the_model(sd, pan)
    doc.undo()
    assert pat.Width.Value == 1500.0
    doc.recompute()
    assert_drawings_show_the_model(sd, pan)
    assert sorted(o.Name for o in doc.Objects) == names
    doc.redo()
    doc.recompute()
    assert pat.Width.Value == 2000.0
    assert_drawings_show_the_model(sd, pan)


def test_shop_drawings_survive_save_and_reopen(doc, tmp_path):
    roof, pat, pan, flat, nest, adm = _roof_chain(doc, width=2000.0)
    sd = api.make_shop_drawings(flat, nesting=nest)
    doc.recompute()
    path = str(tmp_path / "drawings.FCStd")
    doc.saveAs(path)
    names = (sd.Name, pan.Name, pat.Name)
    App.closeDocument(doc.Name)
    again = App.openDocument(path)
    try:
        sd2, pan2, pat2 = (again.getObject(n) for n in names)
        again.recompute()
        assert_drawings_show_the_model(sd2, pan2)
        pat2.Width = 1500.0
        again.recompute()
        assert_drawings_show_the_model(sd2, pan2)
    finally:
        App.closeDocument(again.Name)


def test_shop_drawings_refuse_bad_links_with_a_message(doc):
    roof, pat, pan, flat, nest, adm = _roof_chain(doc, width=2000.0)
    with pytest.raises(ValueError, match="FlatPanels"):
        api.make_shop_drawings(pan)
    with pytest.raises(ValueError, match="sheet size"):
        api.make_shop_drawings(flat, size="B5")
    with pytest.raises(ValueError, match="Nesting"):
        api.make_shop_drawings(flat, nesting=adm)
    # a nesting of other flat planks is refused at recompute, and the document keeps its objects
    other = api.make_flat_panels(pan, spacing=100.0, name="OtherFlat")
    nest.Source = other
    sd = api.make_shop_drawings(flat, nesting=nest)
    doc.recompute()
    assert "Invalid" in sd.State or "Error" in sd.State
    assert pat.Curves > 0 and "Invalid" not in pan.State


def test_the_templates_are_the_workbenchs_own_and_every_field_is_filled(doc):
    """The sheets use the templates in Resources/templates (FreeCAD 1.0 no longer ships the ISO 7200
    ones 0.20 had), which are what scripts/make_templates.py writes, and the drawings fill every
    field of their title block; a template without those fields is refused, not left half blank."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_templates", os.path.join(ROOT, "scripts", "make_templates.py"))
    maker = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(maker)
    for size, (name, _w, _h) in sheets.SHEETS.items():
        with open(os.path.join(RESOURCES, "templates", name)) as f:
            assert f.read() == maker.template(size), "run python3 scripts/make_templates.py"
    roof, pat, pan, flat, nest, adm = _roof_chain(doc, width=2000.0)
    sd = api.make_shop_drawings(flat, project="Fields", nesting=nest, admissibility=adm)
    doc.recompute()
    for page in sd.Pages:
        assert page.Template.Template.startswith(os.path.join(os.path.dirname(api.__file__), "Resources", "templates"))
        texts = page.Template.EditableTexts
        assert sorted(texts) == sorted(sheets.TITLE_FIELDS)
        assert all(v.strip() for v in texts.values()), texts
    assert sd.Pages[0].Template.EditableTexts["project"] == "Fields"
    # a template of someone else's, without the fields: refused with its name
    from freecad.geodesic_patterns.features import drawings

    foreign = doc.addObject("TechDraw::DrawSVGTemplate", "Foreign")
    path = os.path.join(str(doc.TransientDir), "foreign.svg")
    with open(path, "w") as f:
        f.write(
            '<svg xmlns="http://www.w3.org/2000/svg" xmlns:freecad="http://www.freecad.org/wiki/index.php?'
            'title=Svg_Namespace" width="420mm" height="297mm" viewBox="0 0 420 297">'
            '<text freecad:editable="title" x="10" y="10"><tspan>T</tspan></text></svg>'
        )
    foreign.Template = path
    with pytest.raises(ValueError, match="no field .*project"):
        drawings._fill_template(foreign, {k: "x" for k in sheets.TITLE_FIELDS})


def test_sheet_layout_arithmetic():
    assert sheets.choose_scale(33000.0, 370.0) == 100 and sheets.choose_scale(33000.0, 790.0) == 50
    lay = sheets.layout([30000.0, 20000.0, 10000.0], [1500.0, 1500.0, 800.0], "A3")
    assert lay.scale == 100 and lay.rows_per_sheet == int(215.0 // 31.0) and lay.sheets == 1
    assert [p.sheet for p in lay.places] == [0, 0, 0]
    assert lay.places[0].x == pytest.approx(20.0 + 5.0 + 150.0)
    # a plank too wide for one row at the length's scale takes a smaller scale
    lay = sheets.layout([1000.0], [40000.0], "A3")
    assert 40000.0 / lay.scale + 16.0 <= 215.0
    with pytest.raises(ValueError, match="larger sheet"):
        sheets.layout([1e9], [10.0], "A3")
    with pytest.raises(ValueError, match="positive"):
        sheets.layout([float("nan")], [10.0], "A3")
    with pytest.raises(ValueError, match="sheet size"):
        sheets.layout([10.0], [10.0], "B5")
    # a scale of the user's: kept when the planks fit, refused with the one that fits when not
    lay = sheets.layout([30000.0, 20000.0, 10000.0], [1500.0, 1500.0, 800.0], "A3", scale=200)
    assert lay.scale == 200 and lay.places[0].x == pytest.approx(20.0 + 5.0 + 75.0)
    with pytest.raises(ValueError, match="at 1:50 the longest plank .* use 1:100 or more"):
        sheets.layout([30000.0], [1500.0], "A3", scale=50)
    # laths 60 mm wide: 0.6 mm on the sheet at 1:100, their two-line labels 12 mm tall make the rows
    lay = sheets.layout([30000.0] * 20, [60.0] * 20, "A3", label_height=12.0)
    assert lay.scale == 100 and lay.rows_per_sheet == int(215.0 // (12.0 + 16.0)) == 7 and lay.sheets == 3
    assert sheets.layout([30000.0] * 20, [60.0] * 20, "A3").rows_per_sheet == int(215.0 // 16.6)


def test_shop_drawings_at_a_scale_of_the_users(doc):
    """DrawingScale 200 (the automatic one is 1:100 on the roof): every view at 1:200, every
    dimension still the plank's; 1:50 is refused with the scale that fits, the drawings kept."""
    roof, pat, pan, flat, nest, adm = _roof_chain(doc)
    sd = api.make_shop_drawings(flat, project="Roof", nesting=nest, admissibility=adm)
    doc.recompute()
    auto = sd.Scale
    sd.DrawingScale = 2 * auto
    doc.recompute()
    assert sd.Scale == 2 * auto
    assert_drawings_show_the_model(sd, pan, material="Timber 24 mm")
    pages = len(sd.Pages)
    sd.DrawingScale = max(1, auto // 2)
    doc.recompute()
    assert "Invalid" in sd.State and sd.Scale == 2 * auto and len(sd.Pages) == pages
