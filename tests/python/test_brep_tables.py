"""The BREP string's curve and surface tables are checked before OpenCASCADE's reader builds a
shape from them (cpp_core/src/occ/brep_check.cpp).

- Every kind of record FreeCAD writes (2D and 3D curves of types 1-9, surfaces of types 1-11,
  records inside records) is read, counted and meshed as before.
- Tables that would crash the reader, or make it allocate past the text, are refused with a
  message that says what is wrong and where. Each runs in a process of its own, so that a crash
  shows as a crash and not as a lost test run."""

import json
import os
import re
import subprocess
import sys

import FreeCAD as App
import numpy as np
import Part
import pytest

import geopat

V = App.Vector
HERE = os.path.dirname(os.path.abspath(__file__))


def _wire_face(edges):
    return Part.Face(Part.Plane(), Part.Wire(edges))


def _closed_by_lines(curve):
    a, b = curve.value(curve.FirstParameter), curve.value(curve.LastParameter)
    return _wire_face([curve.toShape(), Part.LineSegment(b, a).toShape()])


def shapes():
    """Shapes whose BREP holds every record type: {name: shape}."""
    circle = Part.Circle(V(0, 0, 0), V(0, 0, 1), 5)
    spline = Part.BSplineCurve([V(0, 0, 0), V(5, 3, 0), V(10, 0, 0), V(15, 4, 0)])
    bez = Part.BezierCurve()
    bez.setPoles([V(0, 0, 0), V(4, 6, 0), V(9, -2, 0), V(12, 3, 0)])
    bsurf = Part.BSplineSurface()
    bsurf.interpolate([[V(i * 3, j * 3, ((i - 2) ** 2 - (j - 2) ** 2) * 0.3) for j in range(5)] for i in range(5)])
    zsurf = Part.BezierSurface()
    zsurf.increase(2, 2)
    sphere = Part.Sphere()
    sphere.Radius = 10
    parabola = Part.Parabola()
    parabola.Focal = 2
    hyperbola = Part.Hyperbola()
    hyperbola.MajorRadius, hyperbola.MinorRadius = 4, 2
    arc = Part.ArcOfCircle(circle, 0, 2)
    return {
        "box (plane, line)": Part.makeBox(10, 20, 30),
        "cylinder (circle)": Part.makeCylinder(5, 10),
        "cone": Part.makeCone(5, 2, 10),
        "sphere": Part.makeSphere(5),
        "torus": Part.makeTorus(10, 3),
        "ellipse": _wire_face([Part.Ellipse(V(0, 0, 0), 6, 3).toShape()]),
        "parabola (trimmed)": _closed_by_lines(Part.ArcOfParabola(parabola, -2, 2)),
        "hyperbola (trimmed)": _closed_by_lines(Part.ArcOfHyperbola(hyperbola, -1, 1)),
        "Bezier and B-spline curves": _closed_by_lines(bez).fuse(_closed_by_lines(spline)),
        "offset curve of a trimmed circle": _closed_by_lines(Part.OffsetCurve(arc, 1.0, V(0, 0, 1))),
        "2D offset curve": Part.Geom2d.OffsetCurve2d(
            Part.Geom2d.Line2dSegment(App.Base.Vector2d(0, 0), App.Base.Vector2d(1, 1)), 0.2
        ).toShape(Part.Cylinder()),
        "extrusion": Part.SurfaceOfExtrusion(spline, V(0, 0, 1)).toShape(0, 1, 0, 10),
        "revolution": Part.SurfaceOfRevolution(Part.Ellipse(V(10, 0, 0), 3, 1), V(0, 0, 0), V(0, 0, 1)).toShape(),
        "Bezier surface": zsurf.toShape(),
        "B-spline surface": bsurf.toShape(),
        "rectangular trimmed surface": Part.RectangularTrimmedSurface(Part.Cylinder(), 0, 2, 0, 5).toShape(),
        "offset surface": Part.OffsetSurface(sphere, 2.0).toShape(0, 1, 0, 1),
    }


def record_types(brep, table, end):
    """The types of the records of one table, as the numbers 1 to 11 that start a line in it: a
    record starts a line of its own, also inside another. (Some continuation lines start with a
    number too: a 3D offset curve's direction, on the line after its "9", is skipped; knots that
    are whole numbers may add a type that is there anyway, but never a missing one's absence.)"""
    lines = brep.split("\n" + table + " ", 1)[1].split("\n" + end, 1)[0].split("\n")[1:]
    types, skip = set(), False
    for line in lines:
        first = line.split()[0] if line and not line[0].isspace() else ""
        if first.isdigit() and 1 <= int(first) <= 11 and not skip:
            types.add(int(first))
        skip = table == "Curves" and first == "9"
    return types


@pytest.fixture(scope="module")
def breps():
    return {name: (s, s.exportBrepToString()) for name, s in shapes().items()}


def test_the_shapes_hold_every_record_type(breps):
    """The oracle covers the checker: every type of every table occurs, and records inside records."""
    texts = [b for _, b in breps.values()]
    assert set().union(*(record_types(b, "Curves", "Polygon3D") for b in texts)) == set(range(1, 10))
    assert set().union(*(record_types(b, "Surfaces", "Triangulations") for b in texts)) == set(range(1, 12))
    assert {8, 9} <= set().union(*(record_types(b, "Curve2ds", "Curves") for b in texts))


def test_every_record_type_is_read_and_counted_as_opencascade_does(breps):
    for name, (shape, brep) in breps.items():
        assert geopat.brep_face_count(brep) == len(shape.Faces), name


@pytest.mark.parametrize("name", ["extrusion", "revolution", "rectangular trimmed surface", "offset surface"])
def test_faces_on_surfaces_that_hold_another_are_meshed_with_their_area(breps, name):
    shape, brep = breps[name]
    mesh = geopat.SurfaceMesh.from_brep(brep, max_edge_length=0.5)
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
    assert area == pytest.approx(shape.Faces[0].Area, rel=0.01)  # BRepGProp's area


# ---- tables that crash the reader or make it allocate: each changes one part of a real BREP
OFFSET_2D = "2D offset curve"
OFFSET_3D = "offset curve of a trimmed circle"


def _record_line(brep, table, first):
    """The first line of the table `table` that starts with the number `first`."""
    body = brep.split("\n" + table + " ", 1)[1]
    return next(line for line in body.split("\n")[1:] if line.split()[:1] == [str(first)])


def mutations(breps):
    """{case: (BREP text, what the message must say)}."""
    o2 = breps[OFFSET_2D][1]
    o3 = breps[OFFSET_3D][1]
    osurf = breps["offset surface"][1]
    ext = breps["extrusion"][1]
    spline = breps["B-spline surface"][1]
    inner2 = _record_line(o2, "Curve2ds", 8)  # the trimmed line the offset curve is built on
    circle = _record_line(o3, "Curves", 2)  # the circle inside the offset curve's trimmed arc
    sphere = _record_line(osurf, "Surfaces", 4)  # the sphere inside the offset surface
    swept = _record_line(ext, "Surfaces", 6)
    bspl = _record_line(spline, "Surfaces", 9)
    words = bspl.split()
    words[7] = "1000000000"  # its number of u poles
    deep = "\n".join(["9 0.1"] * 5000)
    return {
        "an offset curve on a record of type 0 (found by fuzz_brep)": (
            o2.replace(inner2, "0 " + inner2[2:]),
            r"2D curve of type 0, which is none \(the types are 1 to 9\)",
        ),
        "a trimmed arc of a circle of negative radius, inside an offset curve": (
            o3.replace(circle, re.sub(r"\S+\s*$", "-5", circle)),
            r"curve of type 2 that OpenCASCADE cannot build",
        ),
        "an offset surface on a sphere of negative radius": (
            osurf.replace(sphere, re.sub(r"\S+\s*$", "-10", sphere)),
            r"surface of type 4 that OpenCASCADE cannot build",
        ),
        "an extrusion of a curve of type 42": (
            ext.replace(swept + "\n7 ", swept + "\n42 "),
            r"curve of type 42, which is none",
        ),
        "a B-spline surface of 10^9 poles": (
            spline.replace(bspl, " ".join(words)),
            r"surface of 7000000000 poles and 10 knots, which the \d+ words after them cannot hold",
        ),
        "offset curves 5,000 deep": (
            o2.replace("Curve2ds 1\n9 0.20000000000000001\n", "Curve2ds 1\n" + deep + "\n"),
            r"more than 32 deep",
        ),
        "a table of 10^9 curves": (
            o2.replace("Curve2ds 1\n", "Curve2ds 1000000000\n"),
            r"declares 1000000000 2D curves in its Curve2ds table",
        ),
        "a word of 300 characters": (o2.replace("Curve2ds", "C" * 300), r"word of 300 characters"),
        "two Curves tables": (o3.replace("Polygon3D 0", "Curves 0\nPolygon3D 0"), r"two Curves tables"),
    }


CHILD = """
import json, sys
sys.path[:0] = json.loads(sys.argv[1])
import geopat
cases = json.load(sys.stdin)
out = {}
for name, text in cases.items():
    try:
        geopat.SurfaceMesh.from_brep(text)
        out[name] = "read"
    except ValueError as e:
        out[name] = str(e)
print(json.dumps(out))
"""


def test_tables_that_would_crash_or_allocate_are_refused_saying_what_and_where(breps):
    cases = mutations(breps)
    for name, (text, _) in cases.items():
        assert text != breps[OFFSET_2D][1] and text not in [b for _, b in breps.values()], "not changed: " + name
    run = subprocess.run(
        [sys.executable, "-c", CHILD, json.dumps(sys.path)],
        input=json.dumps({n: t for n, (t, _) in cases.items()}),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, "the reading process ended with %d: %s" % (run.returncode, run.stderr[-2000:])
    got = json.loads(run.stdout)
    for name, (_, message) in cases.items():
        assert re.search(message, got[name]), "%s: %s" % (name, got[name])
        assert re.search(r"\(near line \d+\); pass the text of shape.exportBrepToString\(\)", got[name]), got[name]


def test_the_fuzz_finding_is_a_regression_input_now():
    path = os.path.join(HERE, "..", "fuzz", "regressions", "brep", "offset_curve_on_a_record_of_type_0")
    with open(path, "rb") as f:
        text = f.read()[1:].decode()  # the harness's first byte picks the face
    with pytest.raises(ValueError, match=r"2D curve of type 0"):
        geopat.SurfaceMesh.from_brep(text)


def test_a_mesh_keeps_to_max_vertices_when_remeshing_adds_to_the_estimate():
    """fuzz_brep found a cone face whose estimate kept to max_vertices = 5000 and whose remeshed
    tessellation had 6,296 vertices: the remeshing stops at the bound (and the mesh made is held
    to it as well)."""
    path = os.path.join(HERE, "..", "fuzz", "regressions", "brep", "remeshed_past_max_vertices")
    with open(path, "rb") as f:
        text = f.read()[1:].decode(errors="replace")
    with pytest.raises(ValueError, match=r"remeshing this face passed max_vertices = 5000 vertices: raise max_vertices"):
        geopat.SurfaceMesh.from_brep(text, max_vertices=5000)
    mesh = geopat.SurfaceMesh.from_brep(text, max_vertices=100000)
    assert 5000 < mesh.n_vertices <= 100000
