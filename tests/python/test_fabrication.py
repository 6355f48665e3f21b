"""Materials, admissibility and "Make admissible" (issue 7), against closed forms."""

import json
import math
import os
import tempfile

import pytest

import FreeCAD as App
import Part
from freecad.geodesic_patterns import api, fabrication


@pytest.fixture
def doc():
    d = App.newDocument("FabricationTest")
    yield d
    App.closeDocument(d.Name)


def test_material_constants_of_the_thesis():
    m = fabrication.load_materials()
    assert {"Timber", "Structural steel", "Titanium", "Aluminium", "Plywood"} <= set(m)
    assert fabrication.material_constant(m["Timber"]) == pytest.approx(0.11, abs=0.005)
    assert fabrication.material_constant(m["Structural steel"]) == pytest.approx(0.05, abs=0.001)
    for entry in m.values():
        assert entry["source"] and entry["thicknesses"]


def test_user_materials_file_adds_and_checks_entries():
    path = os.path.join(tempfile.mkdtemp(), "mine.json")
    with open(path, "w") as f:
        json.dump({"materials": {"Bamboo": {"E": 17000, "G": 1000, "sigma_max": 120, "tau_max": 10,
                                            "thicknesses": [10], "source": "test"}}}, f)
    m = fabrication.load_materials(path)
    assert "Bamboo" in m and "Timber" in m
    with open(path, "w") as f:
        json.dump({"materials": {"Broken": {"E": 1}}}, f)
    with pytest.raises(ValueError, match="lacks"):
        fabrication.load_materials(path)
    with pytest.raises(ValueError, match="does not exist"):
        fabrication.load_materials(path + ".missing")


def test_sphere_strain_and_admissible_width_match_the_closed_forms(doc):
    R, d, h = 10000.0, 1000.0, 18.0
    s = Part.Sphere()
    s.Radius = R
    face = s.toShape(0.0, 1.2, -0.45, 0.45)
    obj = doc.addObject("Part::Feature", "Cap")
    obj.Shape = face
    pat = api.make_pattern(obj, "Face1", width=d, method="parallel transport", source_angle=0.0)
    pat.MaxEdgeLength = 300.0
    pan = api.make_panels(pat)
    adm = api.make_admissibility(pan, "Timber", thickness=h)
    doc.recompute()
    assert "Invalid" not in adm.State and pan.Panels >= 5
    timber = fabrication.load_materials()["Timber"]
    C = fabrication.material_constant(timber)
    for r in adm.Proxy.result.rows:
        assert r["K_max"] == pytest.approx(1 / R ** 2, rel=1e-3)
        assert r["rho_min"] == pytest.approx(R, rel=1e-3)
        assert r["strain"] == pytest.approx(0.5 * (d / (2 * R)) ** 2, rel=1e-2)
        assert r["d_max"] == pytest.approx(2 * R * C, rel=1e-3)
    # the source row runs along a great circle: bending E h / 2R, no twist
    mid = adm.Proxy.result.rows[len(adm.Proxy.result.rows) // 2]
    assert mid["sigma_b"] == pytest.approx(timber["E"] * h / (2 * R), rel=0.05)
    assert mid["tau"] < 0.05 * timber["tau_max"]
    assert adm.Admissible and adm.MaterialConstant == pytest.approx(C)
    # the table in the spreadsheet: a header and a row per panel
    sheet = adm.Table
    assert sheet.get("A1") == "Panel" and sheet.get("B2") == "Timber"
    assert sheet.get("A%d" % (pan.Panels + 1)) == pan.PanelIDs[-1]


def test_a_failing_design_becomes_admissible(doc):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=6000.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    adm = api.make_admissibility(pan, "Timber", thickness=24.0)
    doc.recompute()
    assert not adm.Admissible and adm.Failing and adm.MaxUtilisation > 1
    width = api.make_admissible(adm)
    assert adm.Admissible and adm.MaxUtilisation <= 1.0
    assert 1000.0 < width < 6000.0 and pat.Width.Value == pytest.approx(width)
    # a plank far too thick cannot pass at any width: a clear error, the document intact
    adm.Material = "Structural steel"
    adm.Thickness = 400.0
    doc.recompute()
    with pytest.raises(ValueError, match="thinner plank"):
        api.make_admissible(adm)
    assert doc.getObject(adm.Name) is adm
