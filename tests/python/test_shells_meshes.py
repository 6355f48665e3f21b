"""Shells of several faces and FreeCAD meshes as bases: one mesh with a chart per face joined
along the shared edges, geodesics straight in the development across them, curves that come
back as edges per face meeting on the shared edges; meshes from OBJ, OFF, PLY and STL files
used as they are, bad ones refused with a message; every command's document object on both."""

import math
import os

import FreeCAD as App
import Mesh
import numpy as np
import Part
import pytest
from conftest import DATA

from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import examples, panels

MESHES = os.path.join(DATA, "meshes")


def box(l=1000.0, w=600.0, h=400.0):
    return Part.makeBox(l, w, h)


def filleted_box(r=8.0):
    b = box()
    return b.makeFillet(r, b.Edges)


def angle_of(face, uv, direction):
    """The angle (degrees from the face's u direction about its normal) of a 3D direction."""
    d0 = api.direction_at(face, uv, 0.0)
    d90 = api.direction_at(face, uv, 90.0)
    return math.degrees(math.atan2(np.dot(direction, d90), np.dot(direction, d0)))


def on_shape(shape, edges, samples=12):
    return max(shape.distToShape(Part.Vertex(p))[0] for e in edges for p in e.discretize(samples))


def sewn_roof_halves():
    """The example roof cut into two B-spline faces along u = 0.63 and sewn: a two-face shell of
    the same surface (its shared edge a real seam between two faces)."""
    roof = examples.roof_face()
    a, b = roof.Surface.copy(), roof.Surface.copy()
    a.segment(0.0, 0.63, 0.0, 1.0)
    b.segment(0.63, 1.0, 0.0, 1.0)
    shell = Part.Shell([Part.Face(a), Part.Face(b)])
    shell.sewShape()
    return roof, shell


def test_a_geodesic_across_box_faces_is_straight_in_the_development():
    shape = box()
    surface = api.as_surface(shape)
    assert surface.kind == "shell" and len(surface.faces) == 6
    mesh = surface.tessellate(40.0)
    assert mesh.n_charts == 6 and not mesh.boundary_loops()  # closed
    assert abs(mesh.total_area() - shape.Area) <= 1e-9 * shape.Area
    d = np.array([1.0, 0.3, 0.0]) / math.sqrt(1.09)
    uv = surface.uv_of_point((500.0, 300.0, 400.0))
    top = surface.faces[uv[2]]
    assert abs(top.CenterOfMass.z - 400.0) < 1e-9  # the start is on the top face
    length = 900.0 * math.sqrt(1.09)
    r = api.trace_on_face(shape, uv, angle_of(top, uv[:2], d), length, mesh=mesh)
    # across the edge x = 1000 and down the side: (1000, 300 + 0.3 * 900, 0)
    assert np.linalg.norm(r.points[-1] - [1000.0, 570.0, 0.0]) < 1e-6
    assert abs(r.length - length) < 1e-9 * length
    wire = r.edge
    assert wire.ShapeType == "Wire" and len(wire.Edges) == 2
    assert abs(wire.Length - length) < 1e-5 * length
    assert on_shape(shape, wire.Edges) < 1e-6
    a, b = wire.Edges
    assert a.Vertexes[-1].Point.distanceToPoint(b.Vertexes[0].Point) < 1e-7  # they meet on the edge
    assert abs(b.Vertexes[0].Point.x - 1000.0) < 1e-6


def test_start_parameters_name_a_face_of_the_shell():
    shape = box()
    with pytest.raises(ValueError, match="face 9 does not exist"):
        api.trace_on_face(shape, (10.0, 10.0, 9), 0.0, 100.0, max_edge_length=50.0)
    with pytest.raises(ValueError, match="on face 5 of the selection"):
        api.trace_on_face(shape, (5000.0, 10.0, 5), 0.0, 100.0, max_edge_length=50.0)


def test_the_face_of_a_shell_start_is_kept_from_uv_and_from_a_point(doc):
    """uv=(u, v, k) and a 3D point on face k of a shell give StartFace k, and the geodesic starts
    there (it started on face 0 before, 678 mm away on this box); k that names no face is refused."""
    b = doc.addObject("Part::Box", "Box")
    b.Length, b.Width, b.Height = 1000.0, 600.0, 400.0
    doc.recompute()
    face3 = b.Shape.Face3
    u, v = face3.Surface.parameter(face3.CenterOfMass)
    by_uv = api.make_geodesic(b, ["Face6", "Face3"], uv=(u, v, 1), angle=0.0, length=300.0)
    by_point = api.make_geodesic(b, ["Face6", "Face3"], point=tuple(face3.CenterOfMass), angle=0.0, length=300.0)
    on_a_hole = api.make_pattern(b, None, width=150.0, point=tuple(face3.CenterOfMass))
    ends = api.make_shortest_geodesic(
        b, ["Face6", "Face3"], uv_a=(500.0, 300.0, 0), point_b=tuple(face3.CenterOfMass + App.Vector(0, 0, 100))
    )
    doc.recompute()
    for o in (by_uv, by_point, on_a_hole, ends):
        assert "Invalid" not in o.State, (o.Name, o.State)
    assert by_uv.StartFace == by_point.StartFace == 1 and ends.EndFace == 1
    assert on_a_hole.SourceFace == 2  # Face3 of the whole box
    for g in (by_uv, by_point):
        start = g.Shape.Vertexes[0].Point
        assert (start - face3.CenterOfMass).Length < 1e-6
    for bad in (5, -1, 0.5, True):
        with pytest.raises(ValueError, match=r"uv, the start: face k = %s of the selection does not exist" % bad):
            api.make_geodesic(b, ["Face6", "Face3"], uv=(u, v, bad))
    with pytest.raises(ValueError, match=r"uv_b, the end: face k = 2 .*from 0 to 1"):
        api.make_shortest_geodesic(b, ["Face6", "Face3"], uv_a=(1.0, 1.0), uv_b=(1.0, 1.0, 2))
    with pytest.raises(ValueError, match=r"uv, the start, must be \(u, v\) \(got"):
        api.make_geodesic(b, "Face6", uv=(u, v, 1))


def test_filleted_box_shell_keeps_its_area_and_a_geodesic_over_a_fillet_its_length():
    shape = filleted_box()
    assert len(shape.Faces) == 26  # planes, cylinders and spheres, all trimmed
    surface = api.as_surface(shape)
    mesh = surface.tessellate(25.0)
    assert not mesh.boundary_loops() and mesh.n_components == 1
    print("filleted box at 25 mm: area / Face.Area - 1 = %.2e" % (mesh.total_area() / shape.Area - 1))  # pytest -s
    assert abs(mesh.total_area() - shape.Area) < 5e-3 * shape.Area
    # every vertex lies on its own face's surface
    F = mesh.faces
    bary = np.tile([1.0, 0.0, 0.0], (len(F), 1))
    assert np.abs(mesh.exact_positions(np.arange(len(F), dtype=np.int32), bary) - mesh.vertices[F[:, 0]]).max() < 1e-7
    # along +x from the middle of the top: 492 on the top, a quarter of a circle of radius 8 on
    # the fillet, then down the side: it ends at (1000, 300, 392 - rest)
    uv = surface.uv_of_point((500.0, 300.0, 400.0))
    top = surface.faces[uv[2]]
    length = 492.0 + 4.0 * math.pi + 200.0
    r = api.trace_on_face(shape, uv, angle_of(top, uv[:2], np.array([1.0, 0.0, 0.0])), length, mesh=mesh)
    assert np.linalg.norm(r.points[-1] - [1000.0, 300.0, 192.0]) < 0.1
    assert np.abs(r.points[:, 1] - 300.0).max() < 1e-6
    assert len(r.edge.Edges) == 3  # top, fillet, side
    # the edge on the exact fillet is longer than the mesh's chords by R (t - 2 sin(t / 2)) per
    # chord of t = 0.2 rad: 0.021 over the quarter circle (3e-5 of the length)
    assert abs(r.edge.Length - r.length) < 1e-4 * r.length
    assert on_shape(shape, r.edge.Edges) < 1e-5


def test_a_sewn_shell_of_one_surface_gives_the_geodesic_of_the_whole_face():
    roof, shell = sewn_roof_halves()
    mesh = api.mesh_from_face(shell, 500.0)
    assert mesh.n_charts == 2 and len(mesh.boundary_loops()) == 1
    assert abs(mesh.total_area() - roof.Area) < 5e-3 * roof.Area
    uv = (0.2, 0.5)
    whole = api.trace_on_face(roof, uv, 10.0, 30000.0, max_edge_length=500.0)
    on_shell = api.trace_on_face(
        shell, api.as_surface(shell).uv_of_point(tuple(roof.valueAt(*uv))), 10.0, 30000.0, mesh=mesh
    )
    gap = np.linalg.norm(whole.points[-1] - on_shell.points[-1])
    print("sewn roof: the 30 m geodesic ends %.2f mm from the single face's" % gap)  # pytest -s
    assert gap < 1e-3 * 30000.0
    assert len(on_shell.edge.Edges) == 2
    # the edges' length differs from the traced length as much as the single face's edge does
    # (the mesh's chords, 2e-5 at 500 mm): the junction adds nothing
    assert abs((on_shell.edge.Length - on_shell.length) - (whole.edge.Length - whole.length)) < 1e-5 * 30000.0


@pytest.mark.parametrize("method", api.PATTERN_METHODS)
def test_every_pattern_method_runs_across_the_shared_edge(method):
    _roof, shell = sewn_roof_halves()
    mesh = api.mesh_from_face(shell, 800.0)
    pat = api.pattern_on_face(shell, 2500.0, method=method, mesh=mesh, max_iterations=30)
    assert len(pat.edges) >= 5
    crossing = [c for c in pat.curves if len(set(mesh.chart_of(c.faces))) == 2]
    assert crossing, "no curve crosses from one face to the other"
    assert on_shape(shell, [e for shape in pat.edges for e in shape.Edges], 4) < 1e-4
    assert 0.7 * 2500.0 < pat.mean_spacing < 1.3 * 2500.0


@pytest.mark.parametrize("method", panels.PANEL_METHODS)
def test_both_panel_methods_run_on_a_shell(method):
    _roof, shell = sewn_roof_halves()
    res = panels.panels_on_face(shell, 3000.0, method=method, max_edge_length=800.0)
    assert len(res.faces) >= 4
    assert max(d.max for d in res.deviation) < 300.0  # strips of 3 m lie on the roof
    assert res.length_error < 1e-4  # developments keep their edges' lengths across the shared edge


def test_faces_that_share_no_edge_are_refused():
    b = box()
    with pytest.raises(ValueError, match="share no edge"):
        api.mesh_from_face([b.Faces[0], b.Faces[1]])  # two opposite sides


def mesh_file(name):
    path = os.path.join(DATA, name) if os.path.exists(os.path.join(DATA, name)) else os.path.join(MESHES, name)
    return Mesh.Mesh(path)


@pytest.mark.parametrize("name", ["cutty.off", "parabolic_cyclide.off", "sphere_r10.off", "meshes/bob_small.ply"])
def test_geodesics_on_mesh_files_are_polylines_on_the_mesh(name):
    m = mesh_file(name)
    surface = api.as_surface(m)
    mesh = surface.tessellate()
    assert mesh.n_faces == m.CountFacets
    r = api.trace_on_face(m, surface.default_uv(), 25.0, surface.diagonal, mesh=mesh)
    assert abs(r.edge.Length - r.length) < 1e-9 * r.length
    for v in r.edge.Vertexes[:: max(1, len(r.edge.Vertexes) // 40)]:
        f, b = mesh.closest_point((v.Point.x, v.Point.y, v.Point.z))
        assert np.linalg.norm(mesh.position(f, b) - np.array(v.Point)) < 1e-9 * surface.diagonal


def test_a_geodesic_on_a_sphere_mesh_is_a_great_circle():
    m = mesh_file("sphere_r10.off")
    surface = api.as_surface(m)
    r = api.trace_on_face(m, (0.0, 0.0), 30.0, math.pi * 10.0)
    # half a great circle: the end is opposite the start, every point at the radius
    assert np.linalg.norm(r.points[-1] + r.points[0]) < 0.05 * 10.0
    assert np.abs(np.linalg.norm(r.points, axis=1) - 10.0).max() < 0.05 * 10.0
    assert surface.kind == "mesh"


def test_an_stl_file_is_a_base_too(tmp_path):
    path = str(tmp_path / "cutty.stl")
    mesh_file("cutty.off").write(path)
    m = Mesh.Mesh(path)  # the STL's repeated corners are merged on reading
    mesh = api.mesh_from_mesh_object(m)
    assert mesh.n_faces == mesh_file("cutty.off").CountFacets and mesh.n_components == 1
    pat = api.pattern_on_face(m, 4.0)
    assert len(pat.edges) >= 5


@pytest.mark.parametrize(
    "name, message",
    [
        ("meshes/moebius.obj", "one-sided"),
        ("meshes/hourglass_ico.obj", "non-manifold"),
        ("meshes/triple_vierbein.obj", "more than two faces"),
    ],
)
def test_bad_meshes_are_refused_with_what_is_wrong(name, message):
    with pytest.raises(ValueError, match=message):
        api.as_surface(mesh_file(name))


def test_a_mesh_with_a_point_that_is_no_number_is_refused_saying_so():
    m = mesh_file("sphere_r10.off")
    points = [tuple(p.Vector) for p in m.Points]
    points[7] = (float("nan"), 0.0, 0.0)
    bad = Mesh.Mesh([tuple(points[i] for i in f.PointIndices) for f in m.Facets])
    with pytest.raises(ValueError, match=r"\d+ point\(s\) whose coordinates are not finite numbers"):
        api.as_surface(bad)


def test_a_one_triangle_mesh_has_its_default_start_on_it():
    """One triangle's centre has no spread: its principal axes were any, and its default start
    was "beside the mesh". The axes are now its plane's, u along its longest edge."""
    m = Mesh.Mesh([((0.0, 0.0, 0.0), (1000.0, 0.0, 0.0), (0.0, 800.0, 0.0))])
    surface = api.as_surface(m)
    e1, e2, e3 = surface.axes
    assert np.allclose(np.abs(e3), [0, 0, 1]) and abs(np.dot(e1, e3)) < 1e-12
    r = api.trace_on_face(m, surface.default_uv(), 30.0, 100.0)
    assert len(r.points) >= 2 and abs(r.points[0][2]) < 1e-9


def test_mesh_start_coordinates_round_trip_and_are_refused_beside_the_mesh():
    m = mesh_file("cutty.off")
    surface = api.as_surface(m)
    top = surface.point_at((3.0, 2.0))
    assert np.allclose(surface.point_at(surface.uv_of_point(top)), top, atol=1e-9)
    with pytest.raises(ValueError, match="beside the mesh"):
        surface.check_uv((1e6, 0.0), "start")


def test_every_command_object_works_on_a_mesh_object_and_a_shell_and_reopens(doc, tmp_path):
    scan = doc.addObject("Mesh::Feature", "Scan")
    scan.Mesh = mesh_file("cutty.off")
    b = doc.addObject("Part::Box", "Box")
    b.Length, b.Width, b.Height = 1000, 600, 400
    doc.recompute()
    p = np.array(scan.Mesh.Points[100].Vector)
    geo = api.make_geodesic(scan, point=tuple(p), angle=15.0)
    sg = api.make_shortest_geodesic(
        scan, point_a=tuple(scan.Mesh.Points[10].Vector), point_b=tuple(scan.Mesh.Points[900].Vector)
    )
    pat = api.make_pattern(scan, width=4.0)
    web = api.make_web(scan, width=5.0)
    pan = api.make_panels(pat)
    flat = api.make_flat_panels(pan)
    adm = api.make_admissibility(pan, "Timber", thickness=1.0)
    nest = api.make_nesting(flat, board_length=60.0, board_width=20.0, kerf=0.5)
    shell_geo = api.make_geodesic(b, ["Face6", "Face2"], point=(500.0, 300.0, 400.0), angle=0.0, length=1500.0)
    whole = api.make_pattern(b, None, width=150.0)
    doc.recompute()
    objs = [geo, sg, pat, web, pan, flat, adm, nest, shell_geo, whole]
    for o in objs:
        assert "Invalid" not in o.State and "Error" not in o.State, (o.Name, o.State)
    assert pan.Panels >= 5 and nest.Boards >= 1 and adm.MaxUtilisation > 0
    # the geodesic starts at the point given, its polyline on the mesh
    assert np.linalg.norm(np.array(geo.Shape.Vertexes[0].Point) - p) < 1e-6
    assert abs(geo.Shape.Length - geo.TracedLength.Value) < 1e-6 * geo.Shape.Length
    assert shell_geo.Face[1] == ("Face6", "Face2") or list(shell_geo.Face[1]) == ["Face6", "Face2"]
    assert len(shell_geo.Shape.Edges) == 2 and abs(shell_geo.Shape.Length - shell_geo.TracedLength.Value) < 1e-3
    path = str(tmp_path / "bases.FCStd")
    geo_name, traced = geo.Name, geo.TracedLength.Value
    doc.saveAs(path)
    name = doc.Name
    App.closeDocument(name)
    again = App.openDocument(path)
    try:
        again.recompute()
        for o in again.Objects:
            if hasattr(o, "Proxy"):
                assert "Invalid" not in o.State and "Error" not in o.State, (o.Name, o.State)
        assert abs(again.getObject(geo_name).TracedLength.Value - traced) < 1e-9
    finally:
        App.closeDocument(again.Name)


def test_a_point_off_the_new_base_moves_to_its_middle_when_the_face_is_relinked():
    """Relinking a pattern from a 1000 mm box face (u, v in [0, 1000]) to the roof (u, v in
    [0, 1]) would leave its source at (500, 250), off the roof: it moves to the roof's middle, the
    report says so, and the pattern recomputes there. A point that is on the new base stays."""
    doc = App.newDocument("Relink")
    try:
        box = doc.addObject("Part::Box", "Box")
        box.Length = box.Width = box.Height = 1000.0
        roof = api.make_example_roof(doc)
        doc.recompute()
        pat = api.make_pattern(box, "Face6", width=200.0, uv=(500.0, 250.0))
        doc.recompute()
        assert (pat.SourceU, pat.SourceV) == (500.0, 250.0) and pat.Curves > 2
        pat.Face = (roof, ["Face1"])
        u0, u1, v0, v1 = roof.Shape.Face1.ParameterRange
        assert u0 <= pat.SourceU <= u1 and v0 <= pat.SourceV <= v1
        assert (pat.SourceU, pat.SourceV) == pytest.approx(((u0 + u1) / 2, (v0 + v1) / 2), abs=0.05)
        pat.Width = 3000.0
        doc.recompute()
        assert "Invalid" not in pat.State and pat.Curves > 2
        # back onto the box: the roof's middle (about 0.5, 0.5) is on the box face too, so it stays
        kept = (pat.SourceU, pat.SourceV)
        pat.Face = (box, ["Face6"])
        assert (pat.SourceU, pat.SourceV) == kept
    finally:
        App.closeDocument(doc.Name)


@pytest.mark.parametrize("angle", [0.0, 30.0, 135.0, -60.0])
def test_the_direction_towards_a_clicked_point_is_the_angle_a_geodesic_starts_at(angle):
    """angle_towards inverts direction_at: a point a little along direction_at(uv, angle) gives
    back that angle, on the roof's exact face and on a mesh (the sphere of radius 10)."""
    from freecad.geodesic_patterns.compute.surfaces import as_surface

    for base in (examples.roof_face(), Mesh.Mesh(os.path.join(DATA, "sphere_r10.off"))):
        surface = as_surface(base)
        uv = surface.default_uv()
        p = np.asarray(surface.point_at(uv)) + 0.01 * surface.diagonal * np.asarray(surface.direction_at(uv, angle))
        got = surface.angle_towards(uv, p)
        assert math.isclose(math.remainder(got - angle, 360.0), 0.0, abs_tol=1e-6), (base, got, angle)
        with pytest.raises(ValueError, match="click further away"):
            surface.angle_towards(uv, surface.point_at(uv))


def test_the_source_geodesic_a_panel_previews_crosses_a_plane_face_straight_border_to_border():
    """On a 1000 x 600 plane face the source geodesic through (300, 200) at 30 degrees is the
    straight segment through it, from one side of the rectangle to another."""
    from freecad.geodesic_patterns.compute import patterns
    from freecad.geodesic_patterns.compute.surfaces import as_surface

    face = Part.makePlane(1000.0, 600.0)
    surface = as_surface(face)
    mesh = surface.tessellate(50.0)
    spec = patterns.PatternSpec(width=100.0, uv=(300.0, 200.0), source_angle=30.0)
    P = patterns.source_geodesic(surface, mesh, spec)
    d = np.array([math.cos(math.radians(30.0)), math.sin(math.radians(30.0)), 0.0])
    off_line = np.linalg.norm(np.cross(P - [300.0, 200.0, 0.0], d), axis=1)
    assert len(P) > 10 and off_line.max() < 1e-6
    for end in (P[0], P[-1]):  # on the border
        assert min(end[0], 1000.0 - end[0], end[1], 600.0 - end[1]) < 1e-6


def test_a_mesh_base_is_read_in_the_worker_and_a_bad_one_fails_the_recompute_naming_it(doc):
    """A feature's Mesh base is read (its triangles, 0.7 s at 256k) and built into the core's mesh
    at the feature's tessellation, off the main thread under the GUI; the recompute then fails with
    what is wrong and the document keeps the object."""
    from freecad.geodesic_patterns.compute.surfaces import MeshSurface
    from freecad.geodesic_patterns.features.links import linked_surface

    scan = doc.addObject("Mesh::Feature", "Scan")
    scan.Mesh = mesh_file("cutty.off")
    doc.recompute()
    lazy = linked_surface((scan, []))
    assert isinstance(lazy, MeshSurface) and lazy._source is not None and lazy._mesh is None  # not read yet
    assert lazy.tessellate().n_faces == scan.Mesh.CountFacets and lazy._source is None
    pat = api.make_pattern(scan, width=4.0)
    doc.recompute()
    assert pat.Curves > 3
    curves = pat.Curves
    scan.Mesh = mesh_file("meshes/moebius.obj")
    scan.touch()  # (assigning a Mesh property does not touch the feature)
    doc.recompute()
    assert "Invalid" in pat.State
    assert doc.getObject(pat.Name) is not None and pat.Curves == curves  # the previous result kept
    with pytest.raises(ValueError, match="one-sided"):
        linked_surface((scan, [])).tessellate()
