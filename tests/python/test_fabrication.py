"""Materials, admissibility and "Make admissible" (issue 7), against closed forms."""

import json
import math
import os
import tempfile

import FreeCAD as App
import numpy as np
import Part
import pytest
from conftest import end_cut_setbacks

import geopat
from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import fabrication, nesting, outlines


def test_material_constants_of_the_thesis():
    m = fabrication.load_materials()
    assert {"Timber", "Structural steel", "Titanium", "Aluminium", "Plywood"} <= set(m)
    assert fabrication.material_constant(m["Timber"]) == pytest.approx(0.11, abs=0.005)
    assert fabrication.material_constant(m["Structural steel"]) == pytest.approx(0.05, abs=0.001)
    for entry in m.values():
        assert entry.source and entry.thicknesses and entry.name in m


def test_user_materials_file_adds_and_checks_entries():
    path = os.path.join(tempfile.mkdtemp(), "mine.json")
    with open(path, "w") as f:
        json.dump(
            {
                "materials": {
                    "Bamboo": {
                        "E": 17000,
                        "G": 1000,
                        "sigma_max": 120,
                        "tau_max": 10,
                        "thicknesses": [10],
                        "source": "test",
                    }
                }
            },
            f,
        )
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
        assert r.K_max == pytest.approx(1 / R**2, rel=1e-3)
        assert r.rho_min == pytest.approx(R, rel=1e-3)
        assert r.strain == pytest.approx(0.5 * (d / (2 * R)) ** 2, rel=1e-2)
        assert r.d_max == pytest.approx(2 * R * C, rel=1e-3)
    # the source row runs along a great circle: bending E h / 2R, no twist
    mid = adm.Proxy.result.rows[len(adm.Proxy.result.rows) // 2]
    assert mid.sigma_b == pytest.approx(timber.E * h / (2 * R), rel=0.05)
    assert mid.tau < 0.05 * timber.tau_max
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
    utilisation_before = adm.MaxUtilisation
    width = api.make_admissible(adm)
    print(
        "make admissible: 6000 mm (utilisation %.2f before) -> %.1f mm (utilisation %.3f)"
        % (utilisation_before, width, adm.MaxUtilisation)
    )
    assert adm.Admissible and adm.MaxUtilisation <= 1.0
    assert 1000.0 < width < 6000.0 and pat.Width.Value == pytest.approx(width)
    # a plank far too thick cannot pass at any width: a clear error, the document intact
    adm.Material = "Structural steel"
    adm.Thickness = 400.0
    doc.recompute()
    with pytest.raises(ValueError, match="thinner plank"):
        api.make_admissible(adm)
    assert doc.getObject(adm.Name) is adm


def _nested_roof(doc, width=1500.0):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=width, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    nest = api.make_nesting(flat, board_length=6000.0, board_width=2000.0, kerf=5.0)
    doc.recompute()
    return pan, flat, nest


def _face(pts):
    v = [App.Vector(float(x), float(y), 0.0) for x, y in pts]
    return Part.Face(Part.makePolygon(v + [v[0]]))


def test_planks_are_cut_to_stock_length_and_nested_without_overlap(doc):
    pan, flat, nest = _nested_roof(doc)
    assert "Invalid" not in nest.State
    res = pan.Proxy.panels_result(pan)
    boards = nest.Proxy.nested_boards(nest)
    pieces = [p for b in boards for p in b.pieces]
    assert nest.Pieces == len(pieces) > pan.Panels  # the 30 m planks need several 6 m pieces
    # the pieces make up the planks (their outlines simplified to the workshop's tolerance): areas
    # add up, and differ from the exact outlines' by at most that tolerance times their perimeters
    shop = [outlines.flat_outline(f, outlines.OUTLINE_TOLERANCE) for f in res.flats]
    assert sum(p.area for p in pieces) == pytest.approx(sum(map(outlines.polygon_area, shop)), rel=1e-9)
    exact = [outlines.flat_outline(f) for f in res.flats]
    perimeter = sum(np.linalg.norm(np.diff(np.vstack([o, o[:1]]), axis=0), axis=1).sum() for o in exact)
    difference = abs(sum(map(outlines.polygon_area, shop)) - sum(map(outlines.polygon_area, exact)))
    assert 0 < difference <= outlines.OUTLINE_TOLERANCE * perimeter
    assert max(p.length for p in pieces) <= 6000.0 - 10.0 + 1e-6
    # inside their boards, kerf apart, never overlapping: measured by OpenCASCADE on the outlines
    # wherever two bounding boxes come within a kerf (pieces slide past each other's slanted ends)
    close = 0
    for b in boards:
        placed = []
        for p in b.pieces:
            q = p.placed(p.outline)
            lo, hi = q.min(axis=0), q.max(axis=0)
            assert lo[0] >= 5.0 - 1e-6 and lo[1] >= 5.0 - 1e-6
            assert hi[0] <= b.length - 5.0 + 1e-6 and hi[1] <= b.width - 5.0 + 1e-6
            for other, (a0, a1) in placed:
                if (
                    hi[0] + 5.0 <= a0[0] + 1e-6
                    or a1[0] + 5.0 <= lo[0] + 1e-6
                    or hi[1] + 5.0 <= a0[1] + 1e-6
                    or a1[1] + 5.0 <= lo[1] + 1e-6
                ):
                    continue
                close += 1
                assert _face(q).distToShape(_face(other))[0] >= 5.0 - 1e-6, p.label
            placed.append((q, (lo, hi)))
    assert close > 0  # (some pieces do slide into each other's bounding boxes)
    assert nest.Boards >= math.ceil(sum(map(outlines.polygon_area, exact)) / (6000.0 * 2000.0))
    assert 0 < nest.Yield <= 1 and nest.Yield == pytest.approx(nesting.material_yield(boards))


def test_nesting_rejects_pieces_that_do_not_fit(doc):
    pan, flat, nest = _nested_roof(doc)
    pieces = nesting.plank_pieces(pan.Proxy.panels_result(pan).flats, pan.PanelIDs, 6000.0)
    with pytest.raises(ValueError, match="does not fit"):
        nesting.nest(pieces, board_length=6000.0, board_width=1000.0)


def test_dxf_has_only_lines_polylines_and_text_on_its_layers(doc):
    import ezdxf

    pan, flat, nest = _nested_roof(doc)
    folder = tempfile.mkdtemp()
    (path,) = api.export_dxf(nest, os.path.join(folder, "panels.dxf"))
    d = ezdxf.readfile(path)
    assert {"CUT", "MARK", "TEXT"} <= {layer.dxf.name for layer in d.layers}
    msp = d.modelspace()
    kinds = {e.dxftype() for e in msp}
    assert kinds <= {"LWPOLYLINE", "LINE", "TEXT", "ARC"}  # no splines
    cut = [e for e in msp if e.dxf.layer == "CUT"]
    texts = [e.dxf.text for e in msp if e.dxftype() == "TEXT"]
    joints = [t for t in texts if t.startswith("joint ")]
    assert len(joints) == nest.Pieces - pan.Panels  # every piece but a plank's first starts at a joint
    cuts = [t for t in texts if t.startswith("end cut ")]
    assert len(cuts) == 2 * pan.Panels  # both end cuts of every plank, with their set-backs
    res = pan.Proxy.panels_result(pan)
    expected = sorted("end cut %.0f" % x for f, p in zip(res.flats, res.panels) for x in end_cut_setbacks(f, p))
    assert sorted(cuts) == expected
    texts = [t for t in texts if t not in joints and t not in cuts]
    assert len(cut) == nest.Pieces and len(texts) == nest.Pieces + nest.Boards
    assert all(e.closed for e in cut)
    # every piece by its label, every board by its name with the pieces on it
    boards = nest.Proxy.nested_boards(nest)
    named = [t for t in texts if t.startswith("B") and " pieces " in t]
    assert sorted(t for t in texts if t not in named) == sorted(nest.PieceLabels)
    assert [t.split()[0] for t in named] == ["B%02d" % (i + 1) for i in range(nest.Boards)]
    for t, b in zip(named, boards):
        assert t.split(" pieces ")[1].split() == [p.label for p in b.pieces]
        assert "6000 x 2000 mm" in t and "yield" in t
    # the cut outlines keep the pieces' areas
    areas = sorted(outlines.polygon_area(np.array([(x, y) for x, y, *_ in e.get_points()])) for e in cut)
    pieces = sorted(p.area for b in nest.Proxy.nested_boards(nest) for p in b.pieces)
    assert areas == pytest.approx(pieces, rel=1e-9)
    # one file per board
    paths = api.export_dxf(nest, os.path.join(folder, "boards.dxf"), per_board=True)
    assert len(paths) == nest.Boards and all(os.path.exists(p) for p in paths)
    # nothing is replaced unasked
    with pytest.raises(FileExistsError, match="overwrite=True"):
        api.export_dxf(nest, os.path.join(folder, "panels.dxf"))
    assert api.export_dxf(nest, os.path.join(folder, "panels.dxf"), overwrite=True) == [path]


def test_schedule_csv_lists_every_panel(doc):
    import csv

    pan, flat, nest = _nested_roof(doc)
    adm = api.make_admissibility(pan, "Timber", thickness=24.0)
    doc.recompute()
    path = api.export_schedule(nest, os.path.join(tempfile.mkdtemp(), "schedule.csv"), admissibility=adm)
    rows = list(csv.reader(open(path)))
    assert rows[0][0] == "Panel" and len(rows) == pan.Panels + 1
    assert [r[0] for r in rows[1:]] == list(pan.PanelIDs)
    assert rows[0][5:8] == ["Material", "Thickness mm", "Utilisation"]
    assert all(r[5] == "Timber" and r[6] == "24.0" and float(r[7]) > 0 and int(r[8]) >= 1 for r in rows[1:])
    boards = {b for r in rows[1:] for b in r[9].split()}
    assert boards == {"B%02d" % (i + 1) for i in range(nest.Boards)}


def test_export_workshop_writes_material_and_boards_and_replaces_nothing_unasked(doc, tmp_path):
    import csv

    import ezdxf

    pan, flat, nest = _nested_roof(doc)
    adm = api.make_admissibility(pan, "Timber", thickness=24.0)
    doc.recompute()
    folder = str(tmp_path / "shop")
    files = api.export_workshop(nest, folder, admissibility=adm)
    assert sorted(os.path.basename(f) for f in files) == ["panels.dxf", "schedule.csv"]
    assert files == api.workshop_files(nest, folder)
    boards = [
        e.dxf.text for e in ezdxf.readfile(files[0]).modelspace() if e.dxftype() == "TEXT" and " pieces " in e.dxf.text
    ]
    assert len(boards) == nest.Boards and all("Timber 24 mm" in t for t in boards)
    rows = list(csv.reader(open(files[1])))
    assert all(r[5] == "Timber" and r[6] == "24.0" for r in rows[1:])
    with pytest.raises(FileExistsError, match="panels.dxf"):
        api.export_workshop(nest, folder, admissibility=adm)
    assert api.export_workshop(nest, folder, admissibility=adm, overwrite=True) == files
    with pytest.raises(RuntimeError, match="GUI"):
        api.export_workshop(nest, folder, drawings=api.make_shop_drawings(flat), overwrite=True)


@pytest.mark.parametrize("method", ["parallel transport", "level set"])
def test_the_whole_chain_on_a_roof_with_a_hole(doc, method):
    """The trimmed roof of tests/data (a 4 m hole): every object computes, and the trimmed
    planks keep off the hole."""
    shape = Part.Shape()
    shape.read(os.path.join(os.path.dirname(__file__), "..", "data", "roof_hole.brep"))
    obj = doc.addObject("Part::Feature", "HoleRoof")
    obj.Shape = shape
    pat = api.make_pattern(obj, "Face1", width=1500.0, method=method, source_angle=0.0, uv=(0.2, 0.5))
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    nest = api.make_nesting(flat, board_width=3100.0)
    adm = api.make_admissibility(pan, "Timber", thickness=24.0)
    doc.recompute()
    assert all("Invalid" not in o.State for o in (pat, pan, flat, nest, adm))
    assert pan.Panels >= 8 and nest.Yield > 0.5 and adm.Admissible
    face = obj.Shape.Face1
    res = pan.Proxy.panels_result(pan)
    worst = 0.0
    for p in res.panels:
        for q in list(p.left)[::3] + list(p.right)[::3]:
            worst = max(worst, face.distToShape(Part.Vertex(App.Vector(*q)))[0])
    print(
        "roof with a hole, %s: %d panels, ruling ends off the face by %.1f mm at most, largest centreline "
        "move %.1f mm, largest offset from the surface %.1f mm"
        % (method, pan.Panels, worst, max(p.centre_offset for p in res.panels), pan.MaxDeviation.Value)
    )
    # the planks' ends stay on the face: off it by their offset from the surface, not over the hole
    # (a straight plank on a level set's slightly curved line stands further off than on a geodesic)
    assert worst <= max(100.0, 1.05 * pan.MaxDeviation.Value)


def _joint_points(flat, panel, joints):
    """3D points of a plank's joints on its centreline, with the plank's unit tangent there."""
    lo = outlines.flat_outline(flat)[:, 0].min()
    out = []
    for x in joints:
        X = lo + x
        fx = flat.centre[:, 0]
        k = int(np.clip(np.searchsorted(fx, X) - 1, 0, len(fx) - 2))
        t = (X - fx[k]) / (fx[k + 1] - fx[k])
        c = np.asarray(panel.centre)
        tangent = (c[k + 1] - c[k]) / np.linalg.norm(c[k + 1] - c[k])
        out.append((c[k] + t * (c[k + 1] - c[k]), tangent))
    return out


def _in_line(pan, nest):
    """For every joint of a plank and every joint of its neighbour, the offset along the plank
    between them (the joint's 3D point against the neighbour's, measured along the tangent):
    the smallest per neighbouring pair of planks, and how many joints there are."""
    res = pan.Proxy.panels_result(pan)
    pieces = [p for b in nest.Proxy.nested_boards(nest) for p in b.pieces]
    joints = dict(nesting.joints_of(pieces, res.ids))
    pts = [_joint_points(f, p, joints[pid]) for f, p, pid in zip(res.flats, res.panels, res.ids)]
    offsets = []
    for i, j in res.pairs:
        for a, _ in pts[i]:
            for b, t in pts[j]:
                if np.linalg.norm(a - b) < 3 * pan.Proxy.panels_result(pan).flats[j].max_width:
                    offsets.append(abs(float(np.dot(a - b, t))))
    return offsets, sum(len(v) for v in joints.values())


def test_joints_are_staggered_between_neighbouring_planks(doc):
    """The stagger is measured in 3D, independently of how it was found: each joint's point on
    the plank's centreline against every joint of the neighbouring plank, along the plank."""
    pan, flat, nest = _nested_roof(doc)
    in_line, n0 = _in_line(pan, nest)
    assert nest.JointStagger.Value == 1000.0  # the default of a new Nesting
    # (the stagger is kept along the neighbour's centreline from the nearest point; the tangent
    # at a joint measures it a little differently on the curved roof)
    assert min(in_line) >= 0.99 * 1000.0
    # pieces stay within the stock, and the stagger costs at most one piece a plank
    stock = nest.BoardLength.Value - 2 * nest.Kerf.Value
    pieces = [p for b in nest.Proxy.nested_boards(nest) for p in b.pieces]
    assert max(p.length for p in pieces) <= stock + 1e-6
    pieces_staggered = nest.Pieces
    nest.JointStagger = 0.0
    doc.recompute()
    unstaggered, _ = _in_line(pan, nest)
    assert min(unstaggered) < 200.0  # without it, joints fall nearly in line
    assert pieces_staggered <= nest.Pieces + pan.Panels
    # every plank's joints listed, in mm from its start
    assert len(nest.Joints) == pan.Panels and nest.Joints[0].startswith("P01: ")
    # too large a stagger is refused with the parameter's name and value
    nest.JointStagger = 3500.0
    doc.recompute()
    assert "Invalid" in nest.State or "Error" in nest.State
    with pytest.raises(ValueError, match="joint stagger"):
        nesting.staggered_joints([], [], [], 6000.0, 3500.0)


def _parallelogram(label, length=2000.0, slant=1000.0, width=1000.0):
    outline = np.array([(0.0, 0.0), (length - slant, 0.0), (length, width), (slant, width)])
    return nesting.Piece(label, outline, [], [], 0.0)


def test_nesting_on_outlines_slides_slanted_ends_past_each_other():
    """Parallelograms 2000 mm long with 45-degree ends on a 5000 x 1010 mm board (one shelf):
    on bounding boxes 2 fit; on their outlines each slides 1010 mm on from the last (its 1000 mm
    base and twice the 5 mm kerf: a kerf in x within a kerf of height keeps them 5 mm apart), so
    3 fit, and OpenCASCADE measures at least the kerf between them."""
    pieces = [_parallelogram("S%d" % i) for i in range(6)]
    boxed = nesting.nest(pieces, 5000.0, 1010.0, 5.0, slide=False)
    assert [len(b.pieces) for b in boxed] == [2, 2, 2]
    pieces = [_parallelogram("S%d" % i) for i in range(6)]
    slid = nesting.nest(pieces, 5000.0, 1010.0, 5.0)
    assert [len(b.pieces) for b in slid] == [3, 3]
    xs = sorted(p.placed(p.outline)[:, 0].min() for p in slid[0].pieces)
    assert np.diff(xs) == pytest.approx([1010.0, 1010.0], abs=1e-9)
    faces = [_face(p.placed(p.outline)) for p in slid[0].pieces]
    assert min(faces[i].distToShape(faces[j])[0] for i in range(3) for j in range(i)) >= 5.0 - 1e-9
    assert nesting.material_yield(slid) == pytest.approx(1.5 * nesting.material_yield(boxed))


def test_the_board_catalogue_and_the_best_board(doc, tmp_path):
    catalogue = nesting.load_boards()
    assert "Large-format panel 6000 x 3100" in catalogue and len(catalogue) >= 8
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=1500.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    nest = api.make_nesting(flat)  # Board = auto
    doc.recompute()
    assert nest.Board == "auto" and "Invalid" not in nest.State
    result = nest.Proxy.result
    widest = max(float(np.ptp(outlines.flat_outline(f)[:, 1])) for f in pan.Proxy.panels_result(pan).flats)
    assert result.board.width >= widest + 2 * nest.Kerf.Value
    assert nest.BoardUsed.startswith(result.board.name)
    narrow = [name for name, why in result.tried if why == "narrower than the widest plank"]
    assert sorted(narrow) == sorted(n for n, b in catalogue.items() if b.width < widest + 10.0)
    nested = [y for _, y in result.tried if not isinstance(y, str)]
    assert len(nested) == nesting.NESTED_CANDIDATES
    assert nest.Yield >= max(nested) - 1e-12  # the best of those nested (then on its outlines)
    assert nest.BoardsLowerBound <= nest.Boards and nest.Yield <= nest.MaxYield <= 1.0
    # a board of the user's own catalogue, chosen by name
    path = tmp_path / "boards.json"
    path.write_text('{"boards": {"Mill board 7000 x 3200": {"length": 7000, "width": 3200}}}')
    nest.BoardsFile = str(path)
    nest.Proxy.setup(nest)  # (the file's boards join the choices, as on restore)
    nest.Board = "Mill board 7000 x 3200"
    doc.recompute()
    assert nest.BoardUsed == "Mill board 7000 x 3200 (7000 x 3200 mm)"
    assert max(p.length for p in nest.Proxy.result.pieces) <= 7000.0 - 10.0 + 1e-6
    # a board narrower than the planks: a message that says what to do
    with pytest.raises(ValueError, match="no board takes the widest plank"):
        nesting.nest_planks(pan.Proxy.panels_result(pan).flats, pan.PanelIDs, [catalogue["Plywood 2500 x 1250"]])
    with pytest.raises(ValueError, match="unknown board"):
        api.make_nesting(flat, board="Gold leaf")
    # a stock length that would cut the planks into dust: refused before the cutting, saying so
    # (1 mm ran for minutes, and then blamed the widest plank)
    flats = pan.Proxy.panels_result(pan).flats
    for choices in (list(catalogue.values()), [nesting.StockBoard("wide", 6000.0, 2000.0)]):
        with pytest.raises(ValueError, match=r"the stock length 1 mm would cut the \d+ planks .* give a stock length of at least \d+ mm"):
            nesting.nest_planks(flats, pan.PanelIDs, choices, stock_length=1.0)
    bad = tmp_path / "bad.json"
    bad.write_text('{"boards": {"X": {"length": -1, "width": 3}}}')
    with pytest.raises(ValueError, match="positive"):
        nesting.load_boards(str(bad))
    # a catalogue without its "boards" table, or with a list there, is refused, not ignored
    for text, found in (('{"board": {}}', "no 'boards' table"), ('{"boards": []}', "a 'boards' that is a list"),
                        ("[]", "no 'boards' table")):  # fmt: skip
        bad.write_text(text)
        with pytest.raises(ValueError, match=r"board catalogue .*bad.json' has %s: write it as" % found):
            nesting.load_boards(str(bad))


def test_nesting_turns_a_piece_end_for_end_to_pair_slanted_ends():
    """Two trapezoids with one 45-degree end on a 3100 mm board: as cut, the second stands
    behind the first's square end (4005 mm on); turned end for end its slant lies along the
    first's, 1010 mm on (3010 mm), so both fit on one board."""

    def trapezoid(label):
        outline = np.array([(0.0, 0.0), (2000.0, 0.0), (1000.0, 1000.0), (0.0, 1000.0)])
        return nesting.Piece(label, outline, [], [], 0.0)

    assert len(nesting.nest([trapezoid("A"), trapezoid("B")], 3100.0, 1010.0, 5.0, turn=False)) == 2
    (board,) = nesting.nest([trapezoid("A"), trapezoid("B")], 3100.0, 1010.0, 5.0)
    a, b = board.pieces
    assert not a.turned and b.turned
    assert b.placed(b.outline)[:, 0].max() == pytest.approx(5.0 + 3010.0, abs=1e-9)  # (5: the kerf at the edge)
    assert _face(a.placed(a.outline)).distToShape(_face(b.placed(b.outline)))[0] >= 5.0 - 1e-9
    # the turned piece's marks and labels turn with it: the same rigid motion
    assert outlines.polygon_area(b.placed(b.outline)) == pytest.approx(1.5e6)


def test_the_admissibility_table_reads_small_values_in_their_units(doc):
    """|K|max in 1/m2 and the edge strain in per mille, to four significant digits: small values
    read as what they are, never as 0.00."""
    pan, flat, nest = _nested_roof(doc)
    adm = api.make_admissibility(pan, "Timber", thickness=24.0)
    doc.recompute()
    table = adm.Proxy.result.table()
    head = table[0]
    k, e = head.index("|K|max 1/m2"), head.index("Strain per mille")
    for row, r in zip(table[1:], adm.Proxy.result.rows):
        assert float(row[k]) == pytest.approx(r.K_max * 1e6, rel=1e-3) and float(row[k]) > 0
        assert float(row[e]) == pytest.approx(r.strain * 1e3, rel=1e-3) and float(row[e]) > 0


def test_a_centreline_is_clipped_to_its_plank_outline():
    # a trapezoid (an end cut at 45 degrees) and a line through it along x: the part inside runs
    # from x = 0 to where the slanted end crosses y = 0.5, exactly; a zig-zag outline leaves two parts
    trapezoid = np.array([[0.0, 0.0], [4.0, 0.0], [3.0, 1.0], [0.0, 1.0]])
    line = np.array([[-1.0, 0.5], [1.0, 0.5], [5.0, 0.5]])
    parts = outlines.clip_to_outline(line, trapezoid)
    assert len(parts) == 2  # one per segment of the polyline inside
    assert parts[0][0] == pytest.approx([0.0, 0.5]) and parts[-1][1] == pytest.approx([3.5, 0.5])
    notch = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [2.5, 1.0], [2.0, 0.2], [1.5, 1.0], [0.0, 1.0]])
    parts = outlines.clip_to_outline(np.array([[-1.0, 0.5], [5.0, 0.5]]), notch)
    xs = sorted((round(float(a[0]), 9), round(float(b[0]), 9)) for a, b in parts)
    assert xs == [(0.0, 1.8125), (2.1875, 4.0)]


def _distance_to_ring(points, ring):
    """Each point's distance (N) from the closed polyline ``ring`` (M x 2)."""
    a, b = ring, np.roll(ring, -1, axis=0)
    ab = b - a
    p = np.asarray(points)[:, None, :]
    t = np.clip(np.einsum("nmi,mi->nm", p - a, ab) / np.maximum(np.einsum("mi,mi->m", ab, ab), 1e-300), 0.0, 1.0)
    return np.linalg.norm(a + t[..., None] * ab - p, axis=2).min(axis=1)


def test_simplified_keeps_every_point_within_the_tolerance_and_no_more_than_the_arc_needs():
    # an arc of radius R sampled every 1 mm: a chord of length c strays c^2 / (8 R) from it, so
    # within a tolerance t the arc needs about its length / sqrt(8 R t) chords
    R, t = 1.0e6, 0.01
    s = np.arange(0.0, 30000.0, 1.0)
    arc = np.column_stack([R * np.sin(s / R), R * (1 - np.cos(s / R))])
    kept = outlines.simplified(arc, t, keep=[12345])
    assert kept[0] == 0 and kept[-1] == len(arc) - 1 and 12345 in kept
    assert _distance_to_ring(arc, np.vstack([arc[kept], arc[kept][::-1]])).max() <= t
    needed = s[-1] / math.sqrt(8 * R * t)
    assert needed <= len(kept) - 1 <= 2 * needed + 2
    # a line that turns back on itself keeps its turning point
    line = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.5, 0.0]])
    assert list(outlines.simplified(line, 1e-3)) == [0, 2, 3]


def test_shop_outlines_do_not_grow_with_the_mesh_and_keep_the_planks_measures(doc):
    # the roof's planks at two tessellations: their exact outlines carry a point per ruling, the
    # workshop's (drawings, nesting, DXF) as many as the tolerance needs, within it of every exact
    # point, with the same overall extents and end cut corners
    roof = api.make_example_roof(doc)
    counts = {}
    for edge in (400.0, 200.0):
        pat = api.make_pattern(roof, "Face1", width=1500.0, method="parallel transport", source_angle=0.0)
        pat.MaxEdgeLength = edge
        pan = api.make_panels(pat)
        doc.recompute()
        flats = pan.Proxy.panels_result(pan).flats
        exact = [outlines.flat_outline(f) for f in flats]
        shop = [outlines.flat_outline(f, outlines.OUTLINE_TOLERANCE) for f in flats]
        for f, e, o in zip(flats, exact, shop):
            assert _distance_to_ring(e, o).max() <= outlines.OUTLINE_TOLERANCE
            np.testing.assert_array_equal(o.min(axis=0), e.min(axis=0))
            np.testing.assert_array_equal(o.max(axis=0), e.max(axis=0))
            (sl, sr), (el, er) = f.end_corners
            for corner in (f.left[sl], f.right[sr], f.left[el], f.right[er]):
                assert np.min(np.linalg.norm(o - corner, axis=1)) <= 1e-9 * np.abs(e).max()
        rulings = sum(len(outlines.drawn_rulings(f)) for f in flats)
        counts[edge] = (sum(map(len, exact)), sum(map(len, shop)), rulings, sum(len(f.left) for f in flats))
        print("MaxEdgeLength %g mm: outline points %d exact, %d at %g mm; rulings drawn %d of %d"
              % ((edge,) + counts[edge][:2] + (outlines.OUTLINE_TOLERANCE,) + counts[edge][2:]))  # fmt: skip
    (e1, s1, r1, n1), (e2, s2, r2, n2) = counts[400.0], counts[200.0]
    assert n2 > 1.6 * n1 and e2 > 1.2 * e1  # the planks' stations and exact outlines grow with the mesh
    assert s2 / s1 - 1 < 0.3 * (n2 / n1 - 1) and r2 / r1 - 1 < 0.3 * (n2 / n1 - 1)  # what is drawn hardly does


def test_nesting_reports_progress_and_cancels_between_boards(doc):
    # told after each board tried and each nesting, rising to 1; returning False stops it there
    from freecad.geodesic_patterns.compute import panels

    roof = api.make_example_roof(doc)
    face = roof.Shape.Face1
    res = panels.panels_on_face(face, 1500.0, mesh=api.mesh_from_face(face, max_edge_length=1000.0))
    choices = list(nesting.load_boards().values())
    told = []
    nesting.nest_planks(res.flats, res.ids, choices, progress=lambda f: told.append(f) or True)
    assert len(told) > len(choices) and told == sorted(told) and told[-1] <= 1.0
    calls = []
    with pytest.raises(geopat.Cancelled, match="nesting cancelled"):
        nesting.nest_planks(res.flats, res.ids, choices, progress=lambda f: calls.append(f) or len(calls) < 2)
    assert len(calls) == 2
