"""Triangle meshes in and out of FreeCAD's mesh kernel through binary PLY (compute.ply): the
same points and facets, in the same order, as the kernel's own Python interface gives them."""

import os

import FreeCAD as App
import Mesh
import numpy as np
import pytest

from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import ply
from freecad.geodesic_patterns.compute.surfaces import MeshSurface

DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data")


def _roof_mesh(doc, max_edge_length=500.0):
    roof = api.make_example_roof(doc)
    mesh = api.mesh_from_face(roof.Shape.Face1, max_edge_length=max_edge_length)
    return np.asarray(mesh.vertices), np.asarray(mesh.faces)


def test_a_mesh_read_through_ply_is_its_topology_with_its_placement(doc):
    V, F = _roof_mesh(doc)
    mesh = ply.to_freecad(V, F)
    mesh.Placement = App.Placement(App.Vector(1000.123, -2.5, 3.0), App.Rotation(App.Vector(1, 2, 3), 37.0))
    points, facets = mesh.Topology
    want = np.array([(p.x, p.y, p.z) for p in points])
    got_V, got_F = ply.from_freecad(mesh)
    assert got_F.tolist() == [list(f) for f in facets] == F.tolist()
    assert np.abs(got_V - want).max() < 1e-12 * np.abs(want).max()  # double precision, not the file's single
    # and the untransformed points are F's own to single precision
    plain_V, _ = ply.from_freecad(ply.to_freecad(V, F))
    assert np.abs(plain_V - V).max() <= 1e-7 * np.abs(V).max()
    assert np.array_equal(plain_V, V.astype(np.float32).astype(float))


@pytest.mark.parametrize("name", ["parabolic_cyclide.off", "meshes/bob_small.ply", "meshes/triple_vierbein.obj"])
def test_a_mesh_base_reads_a_file_mesh_as_its_topology(name):
    mesh = Mesh.Mesh(os.path.join(DATA, name))
    points, facets = mesh.Topology
    surface = MeshSurface(mesh, validate=False)
    assert len(facets) > 100
    assert np.array_equal(surface.V, np.array([(p.x, p.y, p.z) for p in points]))
    assert surface.F.tolist() == [list(f) for f in facets]


def test_files_it_does_not_read_are_refused_with_the_reason(tmp_path):
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=float)
    path = str(tmp_path / "ok.ply")
    ply.write(path, V, [[0, 1, 2], [1, 3, 2]])
    got_V, got_F = ply.read(path)
    assert np.array_equal(got_V, V) and got_F.tolist() == [[0, 1, 2], [1, 3, 2]]
    data = open(path, "rb").read()
    cases = {
        "ascii": (data.replace(b"binary_little_endian", b"ascii"), "only binary_little_endian"),
        "big": (data.replace(b"binary_little_endian", b"binary_big_endian"), "only binary_little_endian"),
        "short": (data[:-5], "shorter than its header"),
        "quad": (data.replace(b"\x03\x00\x00\x00\x00", b"\x04\x00\x00\x00\x00", 1), "not all triangles"),
        "noply": (b"solid x\n" + data[3:], "not a PLY"),
        "edges": (data.replace(b"end_header", b"element edge 0\nend_header"), "a vertex and a face"),
    }
    for name, (bad, reason) in cases.items():
        p = str(tmp_path / (name + ".ply"))
        with open(p, "wb") as f:
            f.write(bad)
        with pytest.raises(ValueError, match=reason):
            ply.read(p)
    with pytest.raises(ValueError, match="not one of the 4 points"):
        ply.write(path, V, [[0, 1, 4]])
