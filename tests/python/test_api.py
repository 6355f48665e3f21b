"""The workbench's Python API headless: parametric Geodesic objects on exact surfaces."""

import dataclasses
import math
import os
import tempfile

import FreeCAD as App
import Mesh
import numpy as np
import Part
import pytest

import geopat
from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import outlines, panels, patterns


def sample(edge, n=40):
    a, b = edge.FirstParameter, edge.LastParameter
    return [edge.valueAt(a + (b - a) * k / n) for k in range(n + 1)]


def max_distance(face, points):
    return max(face.distToShape(Part.Vertex(p))[0] for p in points)


def test_geodesic_on_roof_lies_on_surface_and_recomputes(doc):
    roof = api.make_example_roof(doc)
    g = api.make_geodesic(roof, "Face1", uv=(0.2, 0.5), angle=10.0, length=60000.0)
    doc.recompute()
    assert "Invalid" not in g.State
    assert g.StopReason == "boundary"
    assert len(g.Shape.Edges) == 1
    edge = g.Shape.Edges[0]
    assert max_distance(roof.Shape.Face1, sample(edge)) < 1e-4
    assert edge.Length == pytest.approx(g.TracedLength.Value, rel=1e-3)
    start = roof.Shape.Face1.valueAt(0.2, 0.5)
    assert min(edge.Vertexes[0].Point.distanceToPoint(start), edge.Vertexes[-1].Point.distanceToPoint(start)) < 1e-3
    before = edge.Vertexes[-1].Point
    g.Angle = 40.0
    doc.recompute()
    assert g.Shape.Edges[0].Vertexes[-1].Point.distanceToPoint(before) > 100.0
    # changing the face recomputes the geodesic
    roof.Placement.Base = App.Vector(0, 0, 1000)
    doc.recompute()
    assert max_distance(roof.Shape.Face1, sample(g.Shape.Edges[0])) < 1e-4


def test_plane_geodesic_is_the_straight_segment(doc):
    box = doc.addObject("Part::Box", "Box")
    box.Length, box.Width, box.Height = 1000, 600, 100
    doc.recompute()
    top = None
    for i, f in enumerate(box.Shape.Faces):
        if abs(f.normalAt(0.5, 0.5).z - 1) < 1e-9:
            top = "Face%d" % (i + 1)
    g = api.make_geodesic(box, top, point=(100, 100, 100), angle=0.0, length=500.0)
    doc.recompute()
    edge = g.Shape.Edges[0]
    assert g.StopReason == "length"
    assert edge.Length == pytest.approx(500.0, rel=1e-9)
    p0, p1 = edge.Vertexes[0].Point, edge.Vertexes[-1].Point
    assert p0.distanceToPoint(App.Vector(100, 100, 100)) < 1e-6
    assert abs(p1.z - 100) < 1e-9 and abs(abs(p1.x - p0.x) + abs(p1.y - p0.y) - 500.0) < 1e-6


def test_cylinder_geodesic_is_a_helix(doc):
    r, h = 500.0, 3000.0
    cyl = doc.addObject("Part::Cylinder", "Cyl")
    cyl.Radius, cyl.Height = r, h
    doc.recompute()
    face = cyl.Shape.Face1
    v_start = 0.5 * (face.ParameterRange[2] + face.ParameterRange[3])
    g = api.make_geodesic(cyl, "Face1", uv=(0.3, v_start), angle=30.0, length=2500.0)
    g.MaxEdgeLength = 20.0
    doc.recompute()
    face = cyl.Shape.Face1
    res = api.trace_on_face(face, (0.3, v_start), 30.0, 2500.0, max_edge_length=20.0)
    # exact helix: u advances by s cos(a) / r, v by s sin(a) (u: angle, v: height)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(res.points, axis=0), axis=1))])
    a = math.radians(30.0)
    du = res.uv[:, 0] - 0.3
    dv = res.uv[:, 1] - v_start
    # (the signs depend on the face's orientation; the helix's shape does not)
    np.testing.assert_allclose(np.sign(du[-1]) * du, s * math.cos(a) / r, atol=2e-3)
    np.testing.assert_allclose(np.sign(dv[-1]) * dv, s * math.sin(a), atol=2.0)
    assert g.Shape.Edges[0].Length == pytest.approx(2500.0, rel=2e-3)


def test_save_reopen_and_recompute(doc):
    roof = api.make_example_roof(doc)
    g = api.make_geodesic(roof, "Face1", uv=(0.5, 0.5), angle=90.0, length=10000.0)
    doc.recompute()
    length = g.TracedLength.Value
    path = os.path.join(tempfile.mkdtemp(), "geo.FCStd")
    doc.saveAs(path)
    name = g.Name
    App.closeDocument(doc.Name)
    d2 = App.openDocument(path)
    try:
        g2 = d2.getObject(name)
        assert g2.Proxy.__class__.__name__ == "GeodesicFeature"
        assert g2.TracedLength.Value == pytest.approx(length)
        g2.Length = 5000.0
        d2.recompute()
        assert g2.TracedLength.Value == pytest.approx(5000.0)
        assert g2.Shape.Edges[0].Length == pytest.approx(5000.0, rel=1e-3)
    finally:
        App.closeDocument(d2.Name)


def test_creation_is_one_undo_step(doc):
    doc.UndoMode = 1
    roof = api.make_example_roof(doc)
    doc.recompute()
    doc.openTransaction("Geodesic")
    api.make_geodesic(roof, "Face1", angle=45.0)
    doc.recompute()
    doc.commitTransaction()
    assert len(doc.Objects) == 2
    doc.undo()
    assert [o.Name for o in doc.Objects] == ["Roof"]
    doc.redo()
    assert len(doc.Objects) == 2


def test_bad_input_gives_clear_errors_and_keeps_document(doc):
    roof = api.make_example_roof(doc)
    with pytest.raises(ValueError, match="not a face"):
        api.make_geodesic(roof, "Edge1")
    with pytest.raises(ValueError, match="no Face9"):
        api.make_geodesic(roof, "Face9")
    g = api.make_geodesic(roof, "Face1", uv=(0.5, 0.5), length=5000.0)
    doc.recompute()
    good = g.Shape.copy()
    g.StartU = 7.0  # outside the face's parameter range [0, 1]
    doc.recompute()
    assert "Invalid" in g.State or "Error" in g.State
    assert g.Shape.isEqual(good) or g.Shape.Length == pytest.approx(good.Length)
    assert doc.getObject("Roof") is not None
    g.StartU = 0.5
    doc.recompute()
    assert "Invalid" not in g.State


def test_mesh_from_freecad_mesh():
    import Mesh

    m = Mesh.Mesh()
    m.addFacet(App.Vector(0, 0, 0), App.Vector(1, 0, 0), App.Vector(0, 1, 0))
    m.addFacet(App.Vector(1, 0, 0), App.Vector(1, 1, 0), App.Vector(0, 1, 0))
    sm = api.mesh_from_mesh_object(m)
    assert sm.n_faces == 2 and sm.n_vertices == 4
    assert sm.total_area() == pytest.approx(1.0)


def test_both_ways_joins_two_halves(doc):
    roof = api.make_example_roof(doc)
    one = api.make_geodesic(roof, "Face1", uv=(0.5, 0.5), angle=20.0, length=100000.0)
    two = api.make_geodesic(roof, "Face1", uv=(0.5, 0.5), angle=20.0, length=100000.0, both_ways=True)
    back = api.make_geodesic(roof, "Face1", uv=(0.5, 0.5), angle=200.0, length=100000.0)
    doc.recompute()
    assert two.StopReason == "boundary"
    assert two.TracedLength.Value == pytest.approx(one.TracedLength.Value + back.TracedLength.Value, rel=1e-9)
    assert two.Shape.Length == pytest.approx(one.Shape.Length + back.Shape.Length, rel=1e-4)
    assert max_distance(roof.Shape.Face1, sample(two.Shape.Edges[0])) < 1e-4


@pytest.mark.parametrize("angle", [0.0, 20.0, 45.0, 70.0, 110.0, 160.0, 250.0, 330.0])
def test_edge_follows_the_traced_polyline(angle):
    from freecad.geodesic_patterns.compute import examples

    face = examples.roof_face()
    res = api.trace_on_face(face, (0.5, 0.5), angle, 100000.0, max_edge_length=800.0)
    assert res.edge.Length == pytest.approx(res.length, rel=2e-3)
    # every traced point (on the exact surface) is close to the edge
    worst = max(res.edge.distToShape(Part.Vertex(App.Vector(*p)))[0] for p in res.points[::5])
    assert worst < 5.0  # mm, on a 40 m roof meshed at 800 mm


def test_geodesic_on_a_trimmed_face_with_a_hole(doc):
    """A trimmed face (the roof with a hole): the mesh follows the trim, the geodesic stops at
    the hole's rim or the outer edge, and the edge stays on the face."""
    roof = api.make_example_roof(doc)
    hole = Part.makeCylinder(4000, 20000, App.Vector(20000, 15000, -5000))
    cut = doc.addObject("Part::Feature", "Cut")
    cut.Shape = roof.Shape.cut(hole)
    doc.recompute()
    face = cut.Shape.Face1
    mesh = api.mesh_from_face(face, max_edge_length=600.0)
    assert len(mesh.boundary_loops()) == 2
    angles = mesh.corner_angles().min(axis=1)
    assert (angles >= math.radians(20)).mean() >= 0.99
    # aimed at the centre of the hole from the left edge: stops at the hole's rim (r = 4 m)
    g = api.make_geodesic(cut, "Face1", uv=(0.05, 0.5), angle=0.0, length=100000.0)
    doc.recompute()
    end = g.Shape.Edges[0].Vertexes[-1].Point
    assert g.StopReason == "boundary"
    assert math.hypot(end.x - 20000, end.y - 15000) == pytest.approx(4000, abs=1e-3)
    assert max_distance(face, sample(g.Shape.Edges[0])) < 1e-3
    with pytest.raises(ValueError, match="outside the trimmed face"):
        api.trace_on_face(face, (0.5, 0.5), 0.0, 1000.0, mesh=mesh)


def test_shortest_geodesic_object(doc):
    roof = api.make_example_roof(doc)
    face = roof.Shape.Face1
    sg = api.make_shortest_geodesic(roof, "Face1", uv_a=(0.1, 0.2), uv_b=(0.9, 0.7))
    doc.recompute()
    assert "Invalid" not in sg.State
    edge = sg.Shape.Edges[0]
    a, b = face.valueAt(0.1, 0.2), face.valueAt(0.9, 0.7)
    ends = [edge.Vertexes[0].Point, edge.Vertexes[-1].Point]
    assert min(e.distanceToPoint(a) for e in ends) < 1e-6 and min(e.distanceToPoint(b) for e in ends) < 1e-6
    assert edge.Length == pytest.approx(sg.GeodesicLength.Value, rel=2e-3)
    assert max_distance(face, sample(edge)) < 1e-4
    # shorter than the straightest geodesics the other way round, longer than the chord
    assert sg.GeodesicLength.Value >= a.distanceToPoint(b)
    sg.EndU = 0.5
    doc.recompute()
    assert sg.Shape.Edges[0].Length < edge.Length
    with pytest.raises(ValueError, match="give the end point"):
        api.make_shortest_geodesic(roof, "Face1", uv_a=(0.1, 0.2))


def test_shortest_geodesic_on_a_plane_and_a_cylinder(doc):
    box = doc.addObject("Part::Box", "Box")
    box.Length, box.Width, box.Height = 1000, 600, 100
    doc.recompute()
    top = [i for i, f in enumerate(box.Shape.Faces) if abs(f.normalAt(0.5, 0.5).z - 1) < 1e-9][0]
    sg = api.make_shortest_geodesic(box, "Face%d" % (top + 1), point_a=(50, 70, 100), point_b=(930, 410, 100))
    cyl = doc.addObject("Part::Cylinder", "Cyl")
    cyl.Radius, cyl.Height = 500, 3000
    doc.recompute()
    f = cyl.Shape.Face1
    v0, v1 = f.ParameterRange[2:]
    cg = api.make_shortest_geodesic(cyl, "Face1", uv_a=(0.2, v0 + 500), uv_b=(2.2, v0 + 2500))
    cg.MaxEdgeLength = 25
    doc.recompute()
    assert sg.GeodesicLength.Value == pytest.approx(math.hypot(880, 340), rel=1e-9)
    # on the cylinder: the developed straight line (the inscribed prism is a little shorter)
    assert cg.GeodesicLength.Value == pytest.approx(math.hypot(500 * 2.0, 2000), rel=1e-3)


def test_shortest_geodesic_survives_save_and_reopen(doc):
    roof = api.make_example_roof(doc)
    sg = api.make_shortest_geodesic(roof, "Face1", uv_a=(0.2, 0.2), uv_b=(0.8, 0.8))
    doc.recompute()
    length = sg.GeodesicLength.Value
    path = os.path.join(tempfile.mkdtemp(), "sg.FCStd")
    doc.saveAs(path)
    App.closeDocument(doc.Name)
    d2 = App.openDocument(path)
    try:
        s2 = d2.getObject("ShortestGeodesic")
        s2.touch()
        d2.recompute()
        assert s2.GeodesicLength.Value == pytest.approx(length, rel=1e-9)
    finally:
        App.closeDocument(d2.Name)


@pytest.mark.parametrize("method", ["parallel transport", "evolution"])
def test_pattern_object_on_the_roof(doc, method):
    roof = api.make_example_roof(doc)
    p = api.make_pattern(roof, "Face1", width=1500.0, method=method)
    doc.recompute()
    assert "Invalid" not in p.State
    assert p.Curves == len(p.Shape.Edges) >= 15
    # the spacing stays near the width on this gently curved roof
    assert 0.7 * 1500 < p.MinSpacing.Value <= p.MeanSpacing.Value <= p.MaxSpacing.Value < 1.3 * 1500
    assert p.SpacingCV < 0.05 and p.Coverage > 0.9
    face = roof.Shape.Face1
    for e in p.Shape.Edges[::5]:
        assert max_distance(face, sample(e, 10)) < 1e-3
    n = p.Curves
    p.Width = 3000.0
    doc.recompute()
    assert p.Curves < n
    if method == "evolution":
        assert "covered" in p.StopReason


def test_pattern_bad_input(doc):
    roof = api.make_example_roof(doc)
    with pytest.raises(ValueError, match="unknown pattern method"):
        api.make_pattern(roof, "Face1", method="simulated annealing")
    with pytest.raises(ValueError, match="width must be positive"):
        api.pattern_on_face(roof.Shape.Face1, 0.0)
    with pytest.raises(ValueError, match="width must be positive"):
        api.pattern_on_face(roof.Shape.Face1, float("nan"))
    with pytest.raises(TypeError, match="widht"):  # a misspelt parameter is no silent default
        api.pattern_on_face(roof.Shape.Face1, 1000.0, widht=2.0)


def test_one_pattern_specification_from_the_object_to_the_panels(doc):
    """The GeodesicPattern object's property defaults are PatternSpec's, the object's properties
    make one PatternSpec, and panels remaking the pattern (tangent developable) use it at half the
    width: the same curves as the pattern computed headless from that specification."""
    from freecad.geodesic_patterns.compute.patterns import PatternSpec
    from freecad.geodesic_patterns.features.pattern import pattern_spec

    roof = api.make_example_roof(doc)
    p = api.make_pattern(roof, "Face1", width=3000.0, method="evolution", source_angle=None)
    defaults = PatternSpec(width=1.0)
    assert (p.MaxCurves, p.Tolerance, p.Alignment, p.Lambda, p.Nu, p.MaxIterations) == (
        defaults.max_curves,
        defaults.tolerance,
        defaults.alignment,
        defaults.lambda_,
        defaults.nu,
        defaults.max_iterations,
    )
    assert p.AutoSource and p.Angle.Value == defaults.angle
    spec = pattern_spec(p)
    assert spec.width == 3000.0 and spec.method == "evolution" and spec.source_angle is None
    pan = api.make_panels(p, method="tangent developable")
    doc.recompute()
    assert "Invalid" not in pan.State
    half = api.pattern_on_face(roof.Shape.Face1, spec=spec.at_width(1500.0), mesh=pan.Proxy.panels_mesh(pan))
    assert pan.Proxy.panels_result(pan).pattern.spec == half.spec
    assert len(pan.Proxy.panels_result(pan).pattern.curves) == len(half.curves)


def test_piecewise_pattern_and_automatic_source(doc):
    roof = api.make_example_roof(doc)
    p = api.make_pattern(roof, "Face1", width=1500.0, method="piecewise evolution", source_angle=None, tolerance=0.03)
    doc.recompute()
    assert "Invalid" not in p.State and p.AutoSource
    assert p.Pieces >= p.Curves >= 15 and len(p.Shape.Edges) == p.Pieces
    assert "covered" in p.StopReason and p.Coverage > 0.9
    res = api.pattern_on_face(roof.Shape.Face1, 1500.0, method="piecewise evolution", tolerance=0.03)
    assert all(d <= 0.03 + 1e-9 for row in res.core.deviation for d in row)
    assert isinstance(res.core, geopat.PiecewisePattern) and [len(r) for r in res.rows] == [
        len(r) for r in res.core.rows
    ]
    # the automatic source runs along the roof's longest extent
    face = roof.Shape.Face1
    angle = api.longest_direction(face, (0.5, 0.5), api.mesh_from_face(face))
    lengths = {}
    for a in (0.0, angle, 90.0):
        r = api.trace_on_face(face, (0.5, 0.5), a, 1e6, both_ways=True)
        lengths[a] = r.length
    assert lengths[angle] >= max(lengths.values()) - 1e-6


def test_pattern_from_an_edge_snapped_to_a_geodesic(doc):
    roof = api.make_example_roof(doc)
    face = roof.Shape.Face1
    # a wiggly curve drawn on the roof, roughly along u at v = 0.5
    import Part

    pts = [face.valueAt(0.1 + 0.8 * k / 30, 0.5 + 0.01 * math.sin(k)) for k in range(31)]
    drawn = doc.addObject("Part::Feature", "Drawn")
    drawn.Shape = Part.BSplineCurve(pts).toShape()
    doc.recompute()
    snapped = api.snap_to_geodesic(face, drawn.Shape.Edges[0])
    assert isinstance(snapped, geopat.GeodesicFit) and snapped.rms < 200.0  # mm: the wiggle's size, not a wrong fit
    p = api.make_pattern(roof, "Face1", width=2000.0, method="evolution")
    p.SourceEdge = (drawn, ["Edge1"])
    doc.recompute()
    assert "Invalid" not in p.State and p.Curves >= 10


@pytest.mark.parametrize("start", ["distance", "direction"])
def test_level_set_pattern_on_the_roof(doc, start):
    roof = api.make_example_roof(doc)
    p = api.make_pattern(roof, "Face1", width=1500.0, method="level set")
    p.LevelSetStart = start
    doc.recompute()
    assert "Invalid" not in p.State
    assert p.Curves >= 15 and p.Pieces >= p.Curves
    assert 0.7 * 1500 < p.MinSpacing.Value <= p.MeanSpacing.Value <= p.MaxSpacing.Value < 1.3 * 1500
    assert p.SpacingCV < 0.05 and p.Coverage > 0.9 and p.FinalEnergy > 0
    face = roof.Shape.Face1
    for e in p.Shape.Edges[::5]:
        assert max_distance(face, sample(e, 10)) < 1e-3


def test_level_set_direct_call_reports_the_optimisation(doc):
    roof = api.make_example_roof(doc)
    res = api.pattern_on_face(roof.Shape.Face1, 1500.0, method="level set", source_angle=0.0)
    e = res.core.energy
    assert all(b <= a for a, b in zip(e, e[1:]))  # monotone
    assert res.core.final.curvature < res.core.initial.curvature
    assert res.core.stop in (geopat.PatternStop.converged, geopat.PatternStop.iteration_limit)
    assert res.stop_reason == res.core.stop.name.replace("_", " ")
    assert res.final_energy == res.core.final.total
    # the result is frozen: a script cannot change it behind the document's back
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.coverage = 0.0


def test_segmented_level_set_on_the_roof(doc):
    roof = api.make_example_roof(doc)
    p = api.make_pattern(roof, "Face1", width=1500.0, method="segmented level set")
    doc.recompute()
    assert "Invalid" not in p.State
    assert "patch" in p.StopReason and p.Curves >= 15


def test_segmented_level_set_starts_its_field_from_a_coarser_tessellation_of_the_face(doc, monkeypatch):
    """Above geopat.COARSE_START_ABOVE triangles, the face is tessellated at COARSE_EDGE_FACTOR
    times the mesh's edge length for the vector field's coarse start (the core's own decimation
    takes 4.0-4.2 s at 100k vertices, the tessellation 0.044 s on the roof at 446 mm)."""
    from freecad.geodesic_patterns.compute import patterns, surfaces

    asked = []
    tessellate = surfaces.FaceSurface.tessellate

    def spy(self, max_edge_length=0.0, deflection=0.0, progress=None):
        asked.append(max_edge_length)
        return tessellate(self, max_edge_length, deflection, progress)

    monkeypatch.setattr(surfaces.FaceSurface, "tessellate", spy)
    monkeypatch.setattr(geopat, "COARSE_START_ABOVE", 100)
    roof = api.make_example_roof(doc)
    p = api.make_pattern(roof, "Face1", width=1500.0, method="segmented level set")
    p.MaxEdgeLength = 800.0
    doc.recompute()
    assert "Invalid" not in p.State
    fine = p.Proxy.result.mesh
    assert asked[-1] == pytest.approx(patterns.COARSE_EDGE_FACTOR * fine.mean_edge_length())


def test_a_mesh_base_s_coarse_start_is_decimated_once_and_kept_for_the_next_recompute(doc, monkeypatch):
    """A Mesh object has no surface to tessellate coarser: its coarse start is the mesh decimated
    (4.0-4.2 s at 100k vertices), made once per mesh and kept with its tessellation; the pattern is the
    one the core makes with its own decimation."""
    from freecad.geodesic_patterns.compute import patterns

    made = []
    coarse_start_mesh = patterns.coarse_start_mesh

    def spy(face, mesh, progress=None):
        out = coarse_start_mesh(face, mesh, progress)
        made.append(out)
        return out

    monkeypatch.setattr(patterns, "coarse_start_mesh", spy)
    monkeypatch.setattr(geopat, "COARSE_START_ABOVE", 500)
    roof = api.make_example_roof(doc)
    fine = api.mesh_from_face(roof.Shape.Face1, max_edge_length=800.0)
    scan = doc.addObject("Mesh::Feature", "Scan")
    scan.Mesh = Mesh.Mesh(np.asarray(fine.vertices)[np.asarray(fine.faces)].reshape(-1, 3).tolist())
    p = api.make_pattern(scan, width=1500.0, method="segmented level set")
    doc.recompute()
    assert "Invalid" not in p.State and p.Curves >= 10
    mesh = p.Proxy.result.mesh
    assert len(made) == 1 and made[0].n_vertices < mesh.n_vertices / 8  # decimated
    p.Width = 1400.0
    doc.recompute()
    assert "Invalid" not in p.State and len(made) == 1  # kept
    # the same pattern as with the core's own decimation (coarse=None: the core decimates), and
    # not the one without a coarse start
    from freecad.geodesic_patterns.features.pattern import pattern_spec

    monkeypatch.setattr(patterns, "coarse_start_mesh", lambda face, mesh, progress=None: None)
    own = patterns.pattern_on_face(scan, spec=pattern_spec(p), mesh=mesh)
    assert [e.Length for e in own.edges] == [e.Length for e in p.Proxy.result.edges]
    assert own.core.field.coarse_iterations > 0
    monkeypatch.setattr(geopat, "COARSE_START_ABOVE", 0)
    direct = patterns.pattern_on_face(scan, spec=pattern_spec(p), mesh=mesh)
    assert direct.core.field.coarse_iterations == 0


def test_cancelled_optimisation_keeps_the_previous_result(doc, monkeypatch):
    import geopat
    from freecad.geodesic_patterns.features import progress as base

    roof = api.make_example_roof(doc)
    with pytest.raises(geopat.Cancelled):
        api.pattern_on_face(roof.Shape.Face1, 1500.0, method="level set", progress=lambda f: False)
    p = api.make_pattern(roof, "Face1", width=1500.0, method="level set")
    doc.recompute()
    edges = len(p.Shape.Edges)
    assert edges >= 15
    # the user presses Esc during the next recompute: it fails, the shape and the document stay
    monkeypatch.setattr(base.CoreProgress, "__enter__", lambda self: self)
    monkeypatch.setattr(base.CoreProgress, "__call__", lambda self, fraction: False)
    p.Width = 1000.0
    doc.recompute()
    assert "Invalid" in p.State or "Error" in p.State
    assert len(p.Shape.Edges) == edges and doc.getObject(p.Name) is p


def test_geodesic_web_on_the_roof(doc):
    roof = api.make_example_roof(doc)
    w = api.make_web(roof, "Face1", width=2500.0)
    w.MaxEdgeLength = 1200.0  # (the default, 1000 mm, takes five times as long and checks nothing more)
    doc.recompute()
    assert "Invalid" not in w.State
    assert len(w.CurvesPerFamily) == 2 and min(w.CurvesPerFamily) >= 8
    assert w.Nodes >= 50 and len(w.Shape.Vertexes) >= w.Nodes
    assert abs(w.MeanCrossingAngle.Value - 90.0) < 2.0 and w.MinCrossingAngle.Value > 75.0
    face = roof.Shape.Face1
    assert max(face.distToShape(Part.Vertex(v.Point))[0] for v in w.Shape.Vertexes[:: max(1, w.Nodes // 20)]) < 1e-3
    # three families at 60 degrees
    w.Families = 3
    doc.recompute()
    assert "Invalid" not in w.State and len(w.CurvesPerFamily) == 3
    assert abs(w.MeanCrossingAngle.Value - 60.0) < 3.0
    with pytest.raises(ValueError, match="2 or 3 families"):
        api.make_web(roof, "Face1", families=4)


def test_binormal_panels_and_their_developments_on_the_roof(doc):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=1500.0, method="parallel transport", source_angle=0.0)
    pat.MaxEdgeLength = 400.0
    pan = api.make_panels(pat, method="binormal")
    pan.TrimToBoundary = False  # the whole strips: rectangles when unrolled
    flat = api.make_flat_panels(pan)
    doc.recompute()
    for o in (pat, pan, flat):
        assert "Invalid" not in o.State, o.Name
    assert pan.Panels >= 15 and len(pan.Shape.Faces) == pan.Panels == len(pan.PanelIDs)
    assert pan.MaxTwist < 1e-9 and pan.LengthError < 1e-4
    assert pan.MaxDeviation.Value < 100.0 and pan.MaxGap.Value < 1500.0
    # every face is a B-spline of degree 1 across (its rulings), through the rulings within the tolerance
    res = pan.Proxy.panels_result(pan)
    for f, p in list(zip(pan.Shape.Faces, res.panels))[::7]:
        s = f.Surface
        assert min(s.UDegree, s.VDegree) == 1
        for q in list(p.left)[::5] + list(p.right)[::5]:
            assert f.distToShape(Part.Vertex(App.Vector(*q)))[0] < 2 * pan.FitTolerance.Value
    # developments: rectangles of the plank width, lengths kept, also against the B-spline faces'
    # long edges (the iso-lines at the ends of their straight direction)
    worst_face_vs_flat = 0.0
    for f, fl in zip(pan.Shape.Faces, res.flats):
        s = f.Surface
        u0, u1, v0, v1 = s.bounds()
        along = [s.vIso(v) for v in (v0, v1)] if s.VDegree == 1 else [s.uIso(u) for u in (u0, u1)]
        flat_lengths = [
            float(np.sum(np.linalg.norm(np.diff(getattr(fl, k), axis=0), axis=1))) for k in ("left", "right")
        ]
        for c in along:
            rel = min(abs(c.length() - L) for L in flat_lengths) / c.length()
            worst_face_vs_flat = max(worst_face_vs_flat, rel)
            assert rel < 1e-4
    print("B-spline faces' long edges against the flat outlines: within %.1e of their length" % worst_face_vs_flat)
    assert flat.Panels == pan.Panels and len(flat.LabelPositions) == flat.Panels
    assert flat.Straightness < 1e-6 and flat.LengthError < 1e-4
    assert flat.FlatArea.Value == pytest.approx(1500.0 * flat.TotalLength.Value, rel=1e-3)
    assert all(abs(v.Point.z) < 1e-9 for v in flat.Shape.Vertexes)
    # each panel's ID as outline text inside its flat panel, after the outline, centreline and rulings
    rulings = sum(len(p) for p in res.panels)
    assert len(flat.Shape.Edges) > 2 * flat.Panels + rulings
    # gaps per neighbour pair
    assert len(pan.PairIDs) == len(pan.PairMaxGap) == len(pan.PairOverlapArea) >= pan.Panels - 3
    assert max(pan.PairMaxGap) == pytest.approx(pan.MaxGap.Value)
    # the pattern changes: panels and developments follow
    n = pan.Panels
    pat.Width = 2500.0
    doc.recompute()
    assert pan.Panels < n and flat.Panels == pan.Panels


def test_panels_trimmed_at_the_border_stay_on_the_face(doc):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=2000.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    pan.TrimToBoundary = False
    flat = api.make_flat_panels(pan)
    doc.recompute()
    overhanging_area = flat.FlatArea.Value
    full_faces = [f.Area for f in pan.Shape.Faces]
    pan.TrimToBoundary = True  # the default
    doc.recompute()
    # smooth faces cut to the trimmed outlines: valid, as large as their developments (which keep
    # lengths, so areas), less than the planks that overhang
    res = pan.Proxy.panels_result(pan)
    assert all(f.isValid() for f in pan.Shape.Faces)
    for f, fl in zip(pan.Shape.Faces, res.flats):
        assert f.Area == pytest.approx(outlines.polygon_area(outlines.flat_outline(fl)), rel=1e-3)
    assert sum(f.Area for f in pan.Shape.Faces) < sum(full_faces)
    assert "Invalid" not in pan.State and "Invalid" not in flat.State
    assert flat.FlatArea.Value < overhanging_area and pan.MaxTwist < 1e-9 and flat.LengthError < 1e-9
    # the ruling ends do not pass the roof's border (they may stand off its surface)
    face = roof.Shape.Face1
    u0, u1, v0, v1 = face.ParameterRange
    res = pan.Proxy.panels_result(pan)
    for p in res.panels[::4]:
        for q in list(p.left) + list(p.right):
            u, v = face.Surface.parameter(App.Vector(*q))
            assert u0 - 1e-6 <= u <= u1 + 1e-6 and v0 - 1e-6 <= v <= v1 + 1e-6
    # and every point where a plank was cut lies on the border (before, a plank stopped at the last
    # ruling station inside, up to 2.2 m short, and then at the ruling where its centreline crossed
    # the border, a triangle short on one side); measured in the surface against the exact face
    # (the mesh's border is its chords); no outline point hangs over the border by more than 1 mm,
    # and the end cuts run from corner to corner along it
    cut, rest = [], []
    for p, fl in zip(res.panels, res.flats):
        c, k = panels.cut_points(p)
        cut, rest = cut + c, rest + k
        (sl, sr), (el, er) = fl.end_corners
        assert sl + sr > 0 and el + er < 2 * (len(p) - 1), "an end cut along the border, not a ruling"
    on_cut, elsewhere = panels.border_offsets(face, cut), panels.border_offsets(face, rest)
    print(
        "border cuts: %d points, within %.1e mm of the roof's edge; overhang of all %d outline points at most %.1e mm"
        % (len(cut), np.abs(on_cut).max(), len(cut) + len(rest), max(0.0, -min(on_cut.min(), elsewhere.min())))
    )
    assert np.abs(on_cut).max() < 1.0 and min(on_cut.min(), elsewhere.min()) > -1.0


def test_tangent_developable_panels_report_their_gaps(doc):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=1500.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat, method="tangent developable")
    doc.recompute()
    assert "Invalid" not in pan.State
    assert pan.Panels >= 10 and pan.MaxTwist < 1e-9
    assert 0 < pan.MaxGap.Value < 1500.0 and pan.MaxOverlap.Value < 1500.0
    assert pan.GapArea.Value > 0 and pan.MaxDeviation.Value < 100.0


def test_panels_survive_save_and_reopen(doc):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=2000.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan, spacing=200.0)
    doc.recompute()
    n = flat.Panels
    path = os.path.join(tempfile.mkdtemp(), "panels.FCStd")
    doc.saveAs(path)
    d2 = App.openDocument(path)
    try:
        f2 = d2.getObject(flat.Name)
        f2.touch()
        d2.recompute()
        assert "Invalid" not in f2.State and f2.Panels == n
    finally:
        App.closeDocument(d2.Name)


def test_panels_bad_input(doc):
    roof = api.make_example_roof(doc)
    with pytest.raises(ValueError, match="GeodesicPattern"):
        api.make_panels(roof)
    pat = api.make_pattern(roof, "Face1", width=1500.0)
    with pytest.raises(ValueError, match="unknown panel method"):
        api.make_panels(pat, method="origami")
    from freecad.geodesic_patterns.compute import panels

    with pytest.raises(ValueError, match="ruling angle"):
        panels.panels_on_face(roof.Shape.Face1, 1500.0, min_ruling_angle=95.0)


def test_negative_lengths_are_refused_by_name_not_clamped_to_zero(doc):
    """FreeCAD's length properties clamp negative values to 0: the make_* functions check first."""
    roof = api.make_example_roof(doc)
    with pytest.raises(ValueError, match=r"the pattern width must be positive, in mm \(got -100"):
        api.make_pattern(roof, "Face1", width=-100.0)
    with pytest.raises(ValueError, match="the web width must be positive"):
        api.make_web(roof, "Face1", width=float("nan"))
    with pytest.raises(ValueError, match="length must be positive"):
        api.make_geodesic(roof, "Face1", length=-1.0)
    pat = api.make_pattern(roof, "Face1", width=3000.0)
    with pytest.raises(ValueError, match="panel_width must be >= 0"):
        api.make_panels(pat, panel_width=-5.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    with pytest.raises(ValueError, match=r"kerf must be >= 0 \(0: no kerf\), in mm \(got -5"):
        api.make_nesting(flat, kerf=-5.0)
    with pytest.raises(ValueError, match="board_width must be positive"):
        api.make_nesting(flat, board_width=0.0)
    with pytest.raises(ValueError, match="the plank thickness must be >= 0"):
        api.make_admissibility(pan, "Timber", thickness=-24.0)
    # a refused call leaves nothing behind: roof, pattern, panels and flat panels only
    assert [o.TypeId for o in doc.Objects].count("Part::FeaturePython") == 3
    assert api.make_nesting(flat, kerf=0.0).Kerf.Value == 0.0


def test_overlaps_of_planks_wider_than_their_spacing_are_reported_not_hidden(doc):
    """Planks d wide on curves W apart overlap by about d - W: a 60 m plank on a 1.5 m pattern
    used to report no overlap at all (pairs were dropped when the overlap exceeded 3 W)."""
    from freecad.geodesic_patterns.compute import panels as panel_compute

    roof = api.make_example_roof(doc)
    face = roof.Shape.Face1
    wide = panel_compute.panels_on_face(face, 1500.0, panel_width=60000.0)
    assert wide.max_overlap > 0.9 * (60000.0 - 1500.0)
    assert all(g.alongside > 0 for g in wide.gaps) and all(
        wide.panels[i].curve != wide.panels[j].curve for i, j in wide.pairs
    )
    normal = panel_compute.panels_on_face(face, 1500.0)
    assert normal.max_overlap < 0.5 * 1500.0 and len(normal.gaps) >= 10


def test_objects_recomputed_one_by_one_hand_on_their_results(doc):
    """obj.recompute() object by object, as scripts (and the demo) do: FreeCAD 0.20 leaves each
    touched, and the next object must still get the results; a failed one's are refused."""
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=2000.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    for o in (roof, pat, pan, flat):
        o.recompute()
    assert flat.Panels == pan.Panels > 0 and "Invalid" not in flat.State
    pat.Width = -1.0  # (clamped to 0 by the length property: a failed recompute)
    pat.recompute()
    assert "Invalid" in pat.State or "Error" in pat.State
    with pytest.raises(ValueError, match="failed at its last recompute"):
        pat.Proxy.in_memory(pat, "result")


def test_border_rows_reach_the_border_where_the_pattern_stops_short():
    # a plane 10 x 7, planks 3 wide across a source along x through the middle: the pattern's
    # curves lie at x = 2, 5 and 8, so its planks cover 0.5 <= x <= 9.5 (63 of the 70 m2); the
    # border rows beyond them, at x = -1 and 11 on the plane continued past its border, cut at it,
    # cover the rest: exactly 70, every cut point on the border
    plane = Part.makePlane(10, 7).Faces[0]
    kw = dict(trim=True, uv=(5.0, 3.5), source_angle=0.0)
    without = panels.panels_on_face(plane, 3.0, **kw)
    res = panels.panels_on_face(plane, 3.0, border_rows=True, **kw)
    area = [sum(outlines.polygon_area(outlines.flat_outline(f)) for f in r.flats) for r in (without, res)]
    print(
        "plane: %d planks cover %.9f m2, with the border rows %d cover %.9f of %.1f"
        % (len(without.panels), area[0], len(res.panels), area[1], plane.Area)
    )
    assert area[0] == pytest.approx(63.0, abs=1e-6) and area[1] == pytest.approx(70.0, abs=1e-6)
    assert without.coverage == pytest.approx(0.9, abs=1e-6) and res.coverage == pytest.approx(1.0, abs=1e-6)
    assert [p.curve for p in res.panels] == [-1, 0, 1, 2, 3]
    assert res.border.added == 2 and res.border.left_out == 0
    cut = [q for p in res.panels for q in panels.cut_points(p)[0]]
    assert max(min(abs(q[0]), abs(q[0] - 10), abs(q[1]), abs(q[1] - 7)) for q in cut) < 1e-6
    assert len(res.gaps) == 4 and max(g.max_gap for g in res.gaps) < 1e-6  # the new rows butt on the old


def test_border_rows_close_the_roof_to_its_edge_corners_included(doc):
    # the outermost geodesics bow away from the roof's left edge, and its corners are saddles where
    # a row along the edge runs near an asymptotic direction: split at the pattern's 20 degree
    # ruling angle, its ends were left to the planar continuation (263 mm off the roof) and cut
    # away, leaving the two left corners open over 2 m (1,172 mm at most). Border rows rule down to
    # 10 degrees (kept by their measured standoff) and put a station through each corner of the
    # border a plank's end covers.
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=1500.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    doc.recompute()
    res = pan.Proxy.panels_result(pan)
    print("roof: %d planks, %s" % (pan.Panels, res.border))
    assert pan.BorderRows and pan.BorderPlanks == res.border.added >= 3
    assert pan.BorderPlanksLeftOut == res.border.left_out == 0
    # the planks' area less their overlaps: all but the gaps between neighbours (73 mm at most)
    assert pan.Coverage == pytest.approx(res.coverage) and 0.99 < res.coverage < 1.0
    inner = [d.max for p, d in zip(res.panels, res.deviation) if 0 <= p.curve < len(res.pattern.curves)]
    border = [d.max for p, d in zip(res.panels, res.deviation) if not 0 <= p.curve < len(res.pattern.curves)]
    print("border planks stand off the roof %.1f mm at most, the planks inside %.1f" % (max(border), max(inner)))
    assert max(border) <= max(inner) + 1e-6
    planks = Part.Compound(list(pan.Shape.Faces))
    face = roof.Shape.Face1
    edge = [p for e in face.OuterWire.Edges for p in e.discretize(max(2, int(e.Length / 500)))]
    gap = [planks.distToShape(Part.Vertex(p))[0] for p in edge]
    corners = [planks.distToShape(v)[0] for v in face.Vertexes]
    print("roof edge to the nearest plank: max %.1f mm, at the corners %s mm" % (max(gap), np.round(corners, 1)))
    # in 3D: the planks stand up to max(inner) = 33 mm off the roof
    assert max(gap) < max(inner) + 5.0 and max(corners) < max(inner) + 5.0
    # a border plank that stands off more than allowed is cut there (the stretches that fit stay)
    q = next(p for p in res.panels if p.curve < 0)
    off = np.asarray(geopat.panel_surface_distance(res.pattern.mesh, q).per_ruling)
    pieces, dropped = panels._fitting_pieces(res.pattern.mesh, q, 0.5 * off.max())
    assert dropped == pytest.approx(off.max()) and all(len(p) < len(q) for p in pieces)
    pan.BorderRows = False
    doc.recompute()
    assert pan.Panels == len(res.panels) - res.border.added and pan.BorderPlanks == 0


def _ruling_ends_off_the_face(face, panel):
    """How far each ruling's two ends lie from the face (OpenCASCADE's distance, mm)."""
    shape = Part.Compound([face])
    ends = list(panel.left) + list(panel.right)
    return np.array([shape.distToShape(Part.Vertex(*map(float, q)))[0] for q in ends])


def test_planks_are_cut_where_they_stand_off_the_roof_more_than_the_bound(doc, console_warnings):
    # an explicit bound of 15 mm on the roof's planks (they stand off up to 33 mm): every ruling
    # that stands off more is cut away, every run of two or more that does not is kept, and the
    # ends of the rulings kept lie within the bound of the roof's own face (OpenCASCADE's distance)
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=1500.0, method="parallel transport", source_angle=0.0)
    pan = api.make_panels(pat)
    pan.BorderRows = False
    doc.recompute()
    whole = pan.Proxy.panels_result(pan)
    mesh = whole.pattern.mesh
    auto = panels.STANDOFF_FACTOR * np.median([d.max for d in whole.deviation])
    assert pan.StandoffBound.Value == pytest.approx(auto) and pan.RulingsOffSurface == 0
    assert whole.standoff.rulings == 0 and max(d.max for d in whole.deviation) < auto
    pan.MaxStandoff = 15.0
    doc.recompute()
    res = pan.Proxy.panels_result(pan)
    warned = console_warnings()
    expected = 0
    for p in whole.panels:
        ok = np.asarray(geopat.panel_surface_distance(mesh, p).per_ruling) <= 15.0
        runs = np.diff(np.flatnonzero(np.diff(np.r_[0, ok.astype(int), 0])))[::2]
        expected += int(runs[runs >= 2].sum())
    kept = sum(len(p) for p in res.panels)
    print(
        "roof: bound 15 mm cut %d of %d rulings on %d planks (up to %.1f mm off); %d planks now, coverage %.3f -> %.3f"
        % (
            res.standoff.rulings,
            sum(map(len, whole.panels)),
            res.standoff.planks,
            res.standoff.largest,
            len(res.panels),
            whole.coverage,
            res.coverage,
        )
    )
    assert kept == expected == sum(map(len, whole.panels)) - pan.RulingsOffSurface
    assert pan.RulingsOffSurface == res.standoff.rulings > 0 and pan.StandoffBound.Value == 15.0
    assert 15.0 < res.standoff.largest <= max(d.max for d in whole.deviation) + 1e-9
    assert max(d.max for d in res.deviation) <= 15.0 and res.coverage < whole.coverage
    assert "stood off the surface by more than 15 mm" in warned
    # the mesh lies within its deflection of the face, so its distances and OpenCASCADE's agree to that
    face = roof.Shape.Face1
    off = max(_ruling_ends_off_the_face(face, p).max() for p in res.panels)
    assert off <= 15.0 + 2.0, off


def test_level_set_plank_ends_near_an_asymptotic_direction_are_cut_with_a_warning(doc, console_warnings):
    # the roof's level-set pattern has curves whose ends run near an asymptotic direction, where a
    # plank W wide stands off about W^2/8 |K|/|kn|: five planks stood off 152-470 mm at their first
    # or last rulings, silently, while the others stand off 10-28 mm. The automatic bound (five
    # times the median) cuts those ends and says so
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=1500.0, method="level set", source_angle=0.0)
    pan = api.make_panels(pat)
    doc.recompute()
    res = pan.Proxy.panels_result(pan)
    warned = console_warnings()
    inner = [d.max for p, d in zip(res.panels, res.deviation) if 0 <= p.curve < len(res.pattern.curves)]
    print("level set on the roof: %s; the planks stand off %.0f mm at most" % (res.standoff, max(inner)))
    assert res.standoff.planks >= 3 and res.standoff.largest > 3 * res.standoff.bound
    assert res.standoff.bound == pytest.approx(pan.StandoffBound.Value) and res.standoff.bound < 150.0
    assert max(inner) <= res.standoff.bound and pan.MaxDeviation.Value <= res.standoff.bound + 1e-6
    assert "were cut away (the bound is 5 times the planks' median)" in warned
    face = roof.Shape.Face1
    off = max(_ruling_ends_off_the_face(face, p).max() for p in res.panels)
    assert off <= res.standoff.bound + 2.0, off


def test_panels_report_progress_plank_by_plank_and_cancel_within_the_step(doc):
    # told after the pattern and after each plank's distance, face and development: fractions
    # rising from above 0 to 1; returning False after a few planks' faces stops the computation
    roof = api.make_example_roof(doc)
    face = roof.Shape.Face1
    mesh = api.mesh_from_face(face, max_edge_length=1000.0)
    told = []
    res = panels.panels_on_face(face, 1500.0, mesh=mesh, progress=lambda f: told.append(f) or True)
    n = len(res.panels)
    print("%d planks: %d progress calls" % (n, len(told)))
    assert len(told) >= 3 * n and told == sorted(told) and 0 < told[0] and told[-1] == 1.0
    calls = []

    def cancel(f):
        calls.append(f)
        return f < 0.6

    with pytest.raises(geopat.Cancelled):
        panels.panels_on_face(face, 1500.0, mesh=mesh, progress=cancel)
    assert max(calls) < 0.7 and len(calls) < len(told)


_PLANE = Part.makePlane(1000, 1000).Faces[0]
_NAN = float("nan")


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda m: api.trace_on_face(_PLANE, (0.5, 0.5), _NAN, 500, mesh=m), r"angle .*degrees \(got nan\)"),
        (lambda m: api.trace_on_face(_PLANE, (0.5, 0.5), 30, _NAN, mesh=m), r"length must be positive \(got nan\)"),
        (lambda m: api.trace_on_face(_PLANE, (_NAN, 0.5), 30, 500, mesh=m), r"start parameters \(nan, 0.5\)"),
        (lambda m: api.pattern_on_face(_PLANE, _NAN, mesh=m), r"width must be positive, in mm \(got nan\)"),
        (lambda m: api.pattern_on_face(_PLANE, 100, method="magic", mesh=m), r"unknown pattern method 'magic'"),
        (lambda m: api.shortest_on_face(_PLANE, (0.1, 0.2), (_NAN, 0.7), mesh=m), r"parameters \(nan, 0.7\)"),
        (lambda m: api.mesh_from_face(_PLANE, max_edge_length=_NAN), r"max_edge_length .*got nan"),
        (lambda m: api.web_on_face(_PLANE, _NAN, mesh=m), r"web width must be positive, in mm \(got nan\)"),
        (lambda m: api.web_on_face(_PLANE, 200, families=5, mesh=m), r"2 or 3 families \(got 5\)"),
        (lambda m: panels.panels_on_face(_PLANE, 200, max_standoff=-5, mesh=m), r"largest standoff .*\(got -5\)"),
        (lambda m: panels.panels_on_face(_PLANE, 200, max_standoff=_NAN, mesh=m), r"largest standoff .*\(got nan\)"),
    ],
)
def test_the_headless_api_refuses_bad_values_naming_them(call, match):
    mesh = api.mesh_from_face(_PLANE, max_edge_length=100)
    with pytest.raises(ValueError, match=match):
        call(mesh)


@pytest.mark.parametrize("method", patterns.PATTERN_METHODS)
def test_a_width_no_method_can_resolve_is_refused_by_every_method(method):
    """1e-12 mm gave one curve by the evolution and 401 rows by the piecewise evolution, silently
    (issue 38): every method now refuses it, before it runs, saying the least width it takes."""
    mesh = api.mesh_from_face(_PLANE, max_edge_length=100)
    with pytest.raises(ValueError, match=r"width 1e-12 mm is too small .*give a width of at least 0.\d+ mm"):
        patterns.pattern_on_face(_PLANE, width=1e-12, method=method, mesh=mesh)


def test_a_standoff_bound_no_plank_meets_is_refused_naming_it():
    sphere = Part.makeSphere(1000.0).Faces[0]
    mesh = api.mesh_from_face(sphere, max_edge_length=100.0)
    with pytest.raises(
        ValueError, match=r"every plank stands off the surface more than the largest standoff of 0.01 mm"
    ):
        panels.panels_on_face(sphere, 400.0, mesh=mesh, max_standoff=0.01)


def test_face_names_as_freecad_hands_them(doc):
    """Selections and links hand faces as "Face3", behind a subobject path, or (FreeCAD 1.0 on) as
    mapped names of the topological naming, with or without their plain name."""
    from freecad.geodesic_patterns.features.links import face_name

    assert face_name("Face3") == "Face3"
    assert face_name("Body.Pad.Face3") == "Face3"
    assert face_name(";#7:1;:G0;XTR;:H11a:8,F.Face3") == "Face3"
    for bad in ("Edge2", "Face", "Face3x", "Vertex1", ""):
        assert face_name(bad) is None, bad
    a, b = doc.addObject("Part::Box", "A"), doc.addObject("Part::Box", "B")
    b.Placement.Base = App.Vector(5, 5, 5)
    fused = doc.addObject("Part::Fuse", "Fused")
    fused.Base, fused.Tool = a, b
    doc.recompute()
    mapped = [(k, v) for k, v in getattr(fused.Shape, "ElementMap", {}).items() if v.startswith("Face")]
    if not mapped:
        pytest.skip("FreeCAD %s maps no element names (topological naming came with 1.0)" % ".".join(App.Version()[:2]))
    for name, plain in mapped:
        assert face_name(";" + name, fused.Shape) == plain, name
        assert face_name("Fused.;" + name + "." + plain) == plain, name


def test_objects_are_recognised_by_their_kind_not_by_a_property_they_have(doc):
    """A look-alike with a pattern's and a flat plank set's properties is refused, naming what it
    is; the real objects are taken (features.kinds)."""
    from freecad.geodesic_patterns.features import kinds

    fake = doc.addObject("App::FeaturePython", "LooksLikeAPattern")
    for prop in ("Width", "Method", "SpacingCV", "LabelPositions", "PanelIDs", "FitTolerance"):
        fake.addProperty("App::PropertyFloat", prop)
    got = r"\(got 'LooksLikeAPattern', a App::FeaturePython\)"
    with pytest.raises(ValueError, match=r"pattern must be a GeodesicPattern object " + got):
        api.make_panels(fake)
    with pytest.raises(ValueError, match=r"panels must be a Panels object \(got 'LooksLikeAPattern'"):
        api.make_flat_panels(fake)
    with pytest.raises(ValueError, match=r"flat panels must be a FlatPanels object \(got nothing\)"):
        api.make_nesting(None)
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=3000, method="parallel transport")
    pan = api.make_panels(pat)
    assert kinds.kind(pat) == kinds.PATTERN and kinds.is_a(pan, kinds.PANELS) and not kinds.is_a(fake, kinds.PATTERN)
    with pytest.raises(ValueError, match=r"a Panels object \(got 'GeodesicPattern', a GeodesicPattern\)"):
        api.make_admissibility(pat)


def test_flat_panels_hand_on_what_they_laid_out(doc):
    roof = api.make_example_roof(doc)
    pat = api.make_pattern(roof, "Face1", width=3000, method="parallel transport")
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    doc.recompute()
    laid = flat.Proxy.flat_result(flat)
    assert laid is pan.Proxy.panels_result(pan) and list(laid.ids) == list(flat.PanelIDs)
    flat.Proxy.laid_out = None  # as in a document just opened: not computed yet
    with pytest.raises(ValueError, match="has not been computed since the document was opened"):
        flat.Proxy.flat_result(flat)
    assert flat.Proxy.mustExecute(flat)


def test_a_web_s_defaults_have_one_source_its_spec(doc):
    """WebSpec holds the web's defaults: the object's properties, api.make_web's and web_on_face's
    come from it; the spec an object says round-trips."""
    import dataclasses
    import inspect

    from freecad.geodesic_patterns.compute.patterns import WebSpec
    from freecad.geodesic_patterns.features.web import web_spec

    d = WebSpec(width=1000.0)
    make = inspect.signature(api.make_web).parameters
    assert (make["width"].default, make["families"].default, make["angle"].default) == (d.width, d.families, d.angle)
    web = api.make_web(api.make_example_roof(doc), "Face1")
    got = web_spec(web)
    assert dataclasses.replace(got, uv=None, source_angle=None) == d and got.crossing_angle == 90.0
    assert (web.AngleWeight, web.Lambda, web.Nu) == (d.angle_weight, d.lambda_, d.nu)
    assert web.MaxIterations == d.max_iterations
    with pytest.raises(ValueError, match=r"2 or 3 families \(got 4\)"):
        api.make_web(doc.getObject("Roof"), "Face1", families=4)
    assert len(doc.Objects) == 2  # (the refused web was never added)


def test_the_planks_defaults_have_one_source_their_spec(doc):
    """PanelsSpec holds the planks' defaults: panels_on_face's, api.make_panels' and the Panels
    object's (which also cuts at the border and adds border rows); an object's spec round-trips,
    and a spec and keywords together are refused."""
    import dataclasses
    import inspect

    from freecad.geodesic_patterns.compute.panels import PanelsSpec
    from freecad.geodesic_patterns.features import kinds
    from freecad.geodesic_patterns.features.panels import panels_spec

    d = PanelsSpec()
    for fn in (panels.panels_on_face, api.make_panels):
        ps = inspect.signature(fn).parameters
        assert (ps["method"].default, ps["min_ruling_angle"].default, ps["tolerance"].default) == (
            d.method,
            d.min_ruling_angle,
            d.tolerance,
        )
    roof = api.make_example_roof(doc)
    pan = api.make_panels(api.make_pattern(roof, "Face1", width=3000, method="parallel transport"))
    assert panels_spec(pan) == dataclasses.replace(d, trim=True, border_rows=True)
    with pytest.raises(ValueError, match=r"smallest ruling angle must be between 0 and 90 degrees \(got 95"):
        api.make_panels(pan.Pattern, min_ruling_angle=95)
    assert len([o for o in doc.Objects if kinds.is_a(o, kinds.PANELS)]) == 1
    with pytest.raises(ValueError, match="as spec or as keywords"):
        panels.panels_on_face(roof.Shape.Face1, 3000, method="tangent developable", spec=d)


def test_the_nesting_s_defaults_have_one_source_its_spec(doc):
    """NestingSpec holds the nesting's defaults: api.make_nesting's and the Nesting object's; a new
    object's spec is the default one, a custom board's stagger a quarter of a small board."""
    import inspect

    from freecad.geodesic_patterns.compute.nesting import NestingSpec
    from freecad.geodesic_patterns.features.nesting import nesting_spec

    d = NestingSpec()
    ps = inspect.signature(api.make_nesting).parameters
    assert (ps["kerf"].default, ps["stock_length"].default) == (d.kerf, d.stock_length)
    roof = api.make_example_roof(doc)
    flat = api.make_flat_panels(api.make_panels(api.make_pattern(roof, "Face1", width=3000)))
    assert nesting_spec(api.make_nesting(flat)) == d
    small = nesting_spec(api.make_nesting(flat, board_length=2400, board_width=1200))
    assert (small.board, small.board_length, small.joint_stagger) == ("custom", 2400.0, 600.0)
