"""Gridshell laths from a geodesic web (issue 14): the development that says how straight a lath
lies, against exact answers, and the laths, nodes and files of a web on the roof."""

import csv
import math

import FreeCAD as App  # noqa: F401  (FreeCAD before geopat's users)
import numpy as np
import pytest

import geopat
from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import gridshell


def _on_grid(mesh, points):
    """(faces, barycentric) of planar points (z = 0) on a planar mesh, found by brute force."""
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    A, B, C = V[F[:, 0], :2], V[F[:, 1], :2], V[F[:, 2], :2]
    faces, bary = [], []
    for p in points:
        d = (B[:, 1] - C[:, 1]) * (A[:, 0] - C[:, 0]) + (C[:, 0] - B[:, 0]) * (A[:, 1] - C[:, 1])
        l1 = ((B[:, 1] - C[:, 1]) * (p[0] - C[:, 0]) + (C[:, 0] - B[:, 0]) * (p[1] - C[:, 1])) / d
        l2 = ((C[:, 1] - A[:, 1]) * (p[0] - C[:, 0]) + (A[:, 0] - C[:, 0]) * (p[1] - C[:, 1])) / d
        l3 = 1 - l1 - l2
        k = int(np.argmax(np.minimum(np.minimum(l1, l2), l3)))
        faces.append(k)
        bary.append((l1[k], l2[k], l3[k]))
    return np.array(faces), np.array(bary)


def test_a_plane_curve_develops_into_itself():
    """On a plane the development is the curve itself (up to a rigid motion): an arc of radius
    R = 600 mm over 90 degrees keeps every distance between its points, and its bow is the
    arc's sagitta R (1 - cos 45 degrees)."""
    mesh = geopat.make_grid(20, 20, 2000.0, 2000.0)
    t = np.linspace(0.0, 0.5 * math.pi, 40)
    pts = np.column_stack([1000.0 + 600.0 * np.cos(t), 1000.0 + 600.0 * np.sin(t)])
    V = np.asarray(mesh.vertices)
    assert np.ptp(V[:, 2]) == 0.0 and V[:, 0].min() <= 400.0 and V[:, 0].max() >= 1600.0
    faces, bary = _on_grid(mesh, pts)
    dev = gridshell.development(mesh, faces, bary)
    d0 = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    d1 = np.linalg.norm(dev[:, None] - dev[None], axis=2)
    assert np.abs(d1 - d0).max() < 1e-9
    assert gridshell.bow(dev) == pytest.approx(gridshell.bow(pts), rel=1e-12)
    assert gridshell.bow(pts) == pytest.approx(600.0 * (1 - math.cos(math.pi / 4)), rel=2e-3)  # (a 40-gon)


@pytest.mark.parametrize(
    "mesh, start, direction, length",
    [
        (geopat.make_cylinder(1000.0, 3000.0, 64, 24), (0, (0.3, 0.3, 0.4)), (0.0, 0.6, 0.8), 5000.0),
        (geopat.make_saddle(1000.0, 800.0, 40), (5, (0.3, 0.3, 0.4)), (1.0, 0.3, 0.0), 2500.0),
        (geopat.make_icosphere(1000.0, 4), (7, (0.2, 0.3, 0.5)), (0.0, 0.0, 1.0), 2500.0),
    ],
    ids=["helix on a cylinder", "saddle", "great circle"],
)
def test_a_geodesic_develops_straight(mesh, start, direction, length):
    """A straightest geodesic of the mesh, unfolded along itself, is a straight line (to
    round-off), whatever the surface's curvature: the lath along it needs no lateral bending."""
    n = np.asarray(mesh.face_normals())[start[0]]
    d = np.asarray(direction) - np.dot(direction, n) * n
    t = geopat.trace_geodesic(mesh, start, d / np.linalg.norm(d), length)
    assert len(t.faces) > 20
    dev = gridshell.development(mesh, t.faces, t.barycentric)
    assert gridshell.bow(dev) < 1e-9 * t.length
    assert np.linalg.norm(dev[-1]) == pytest.approx(t.length, rel=1e-9)  # straight: the chord is the length


@pytest.fixture(scope="module")
def roof_laths():
    doc = App.newDocument("Laths")
    roof = api.make_example_roof(doc)
    web = api.make_web(roof, "Face1", width=2500.0)
    web.MaxEdgeLength = 1200.0
    laths = api.make_gridshell_laths(web, lath_width=60.0)
    doc.recompute()
    yield doc, web, laths
    App.closeDocument(doc.Name)


def test_laths_and_nodes_of_a_web_on_the_roof(roof_laths, tmp_path):
    doc, web, laths = roof_laths
    assert "Invalid" not in laths.State
    shell = laths.Proxy.gridshell(laths)
    assert laths.Laths == len(shell.laths) >= 30 and laths.Nodes == web.Nodes == len(shell.nodes)
    # every node lies on one lath of each of its two families, at the same point of both
    on = {}
    for lath in shell.laths:
        for n in lath.nodes:
            on.setdefault(n.node, []).append((lath, n))
    assert all(len(v) == 2 and v[0][0].family != v[1][0].family for v in on.values())
    assert shell.node_gap < 0.01 * 1200.0  # (both on the mesh: chords of its triangles)
    for lath in shell.laths:
        # positions along the lath: in order, within it, adding up to its length
        s = [n.s for n in lath.nodes]
        assert s == sorted(s) and all(0.0 <= x <= lath.length + 1e-6 for x in s)
        assert sum(lath.between_nodes) == pytest.approx(lath.length, rel=1e-12)
        # between two nodes the chord is no longer than the arc, and close to it (the spacing W)
        pts = {n.node: np.array(next(w.point for w in shell.nodes if w.id == n.node)) for n in lath.nodes}
        for a, b in zip(lath.nodes, lath.nodes[1:]):
            chord = np.linalg.norm(pts[b.node] - pts[a.node])
            assert chord <= (b.s - a.s) + 2 * shell.node_gap + 1e-6
            assert chord >= 0.95 * (b.s - a.s)
    # the crossing angles are the web's
    angles = [w.angle for w in shell.nodes]
    assert np.mean(angles) == pytest.approx(web.MeanCrossingAngle.Value, abs=1e-9)
    # a lath's length is its curve's on the exact surface (the web's B-spline edge) to 0.1 %
    edges = sorted(e.Length for e in web.Shape.Edges)
    assert sorted(lath.length for lath in shell.laths)[-1] == pytest.approx(edges[-1], rel=1e-3)
    assert laths.MaxBow.Value == pytest.approx(shell.max_bow) and laths.MaxBow.Value > 0
    # the workshop's files
    files = api.export_laths(laths, str(tmp_path))
    import ezdxf

    msp = ezdxf.readfile(files[0]).modelspace()
    cut = [e for e in msp if e.dxf.layer == "CUT"]
    texts = [e.dxf.text for e in msp if e.dxftype() == "TEXT"]
    assert len(cut) == laths.Laths and all(e.closed for e in cut)
    assert sorted(t for t in texts if t in laths.LathIDs) == sorted(laths.LathIDs)
    marks = [t.split()[0] for t in texts if t.startswith("N")]
    assert sorted(marks) == sorted([w.id for w in shell.nodes] * 2)  # every node on both its laths
    lengths = sorted(max(p[0] for p in e.get_points()) for e in cut)
    assert lengths == pytest.approx(sorted(lath.length for lath in shell.laths), rel=1e-12)
    rows = list(csv.reader(open(files[1])))
    assert rows[0] == gridshell.LATH_HEADER and rows[laths.Laths + 2] == gridshell.NODE_HEADER
    assert len(rows) == laths.Laths + laths.Nodes + 3
    with pytest.raises(FileExistsError):
        api.export_laths(laths, str(tmp_path))
    # a wider lath: the same curves, the new width in the DXF
    laths.LathWidth = 90.0
    doc.recompute()
    assert laths.Proxy.gridshell(laths).lath_width == 90.0
    with pytest.raises(ValueError, match="lath_width"):
        api.make_gridshell_laths(web, lath_width=-5.0)


def test_shop_drawings_of_the_laths(roof_laths):
    doc, web, laths = roof_laths
    laths.LathWidth = 60.0
    sd = api.make_shop_drawings(laths, project="Gridshell")
    doc.recompute()
    assert "Invalid" not in sd.State and sd.Planks == laths.Laths
    shell = laths.Proxy.gridshell(laths)
    for lath, d, w in zip(shell.laths, sd.LengthDimensions, sd.WidthDimensions):
        assert d.getRawValue() == pytest.approx(lath.length, rel=1e-6)
        assert w.getRawValue() == pytest.approx(60.0, rel=1e-6)
    sheet = sd.ScheduleSheet
    assert sheet.get("A1") == "Lath" and [sheet.get("A%d" % (i + 2)) for i in range(laths.Laths)] == list(laths.LathIDs)
    texts = sd.Pages[0].Template.EditableTexts
    assert texts["count"] == "Laths: %d" % laths.Laths and texts["title"].startswith("Laths A")
    assert list(sd.PlankLabels[0].Text) == [shell.laths[0].id, "%d nodes" % len(shell.laths[0].nodes)]
    # the laths follow the web
    web.Width = 3000.0
    doc.recompute()
    assert "Invalid" not in sd.State and sd.Planks == laths.Laths
    assert [sheet.get("A%d" % (i + 2)) for i in range(laths.Laths)] == list(laths.LathIDs)


def test_nodes_on_slivers_at_the_border_are_left_out_not_the_laths():
    """A level that is only a sliver at the border (under three points) makes no lath. The nodes on
    it were "on no lath" and the GridshellLaths failed as a whole (the README's example did, at
    W = 2500 mm on the default mesh, before the level-set stop changed on 2026-12-18 and the sliver
    went): they are left out and counted, and every node kept lies on one lath of each family. The
    web's level of family A carrying the most nodes is cut down to a sliver here."""
    from types import SimpleNamespace

    doc = App.newDocument("Slivers")
    try:
        roof = api.make_example_roof(doc)
        web = api.make_web(roof, "Face1", width=2500.0, families=2)
        laths = api.make_gridshell_laths(web, lath_width=60.0)
        doc.recompute()
        assert "Invalid" not in laths.State, laths.State
        assert laths.Nodes + laths.BorderNodes == web.Nodes
        res = web.Proxy.in_memory(web, "result")
        core = res.core
        fields = core.fields
        on_level = {}
        for node in core.nodes:
            for fam, k in ((node.family_a, node.level_a), (node.family_b, node.level_b)):
                if fam == 0:
                    on_level[k] = on_level.get(k, 0) + 1
        cut, count = max(on_level.items(), key=lambda kv: kv[1])
        levels = [list(fam) for fam in fields.levels]
        values = [list(v) for v in fields.level_values]
        levels[0][values[0].index(cut)] = [[None, None]]  # a sliver: two points
        sliver_web = SimpleNamespace(
            mesh=res.mesh,
            core=SimpleNamespace(
                fields=SimpleNamespace(levels=levels, level_values=values),
                node_points=core.node_points,
                nodes=core.nodes,
            ),
        )
        shell = gridshell.gridshell(sliver_web, 60.0)
        assert shell.border_nodes == count > 0
        assert len(shell.nodes) == web.Nodes - count
        on = {}
        for lath in shell.laths:
            for n in lath.nodes:
                on.setdefault(n.node, []).append(lath.family)
        assert len(on) == len(shell.nodes) and all(sorted(v) == [0, 1] for v in on.values())
        print("roof web W=2500: %d nodes, %d on a level cut to a sliver left out" % (len(shell.nodes), count))
    finally:
        App.closeDocument(doc.Name)
