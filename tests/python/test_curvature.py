"""The CurvatureAnalysis object: the Gaussian curvature of the exact surface on the base's
triangles, against the sphere's 1/R^2 and against OpenCASCADE's own curvatures of the roof."""

import math

import FreeCAD as App
import numpy as np
import Part
import pytest

from freecad.geodesic_patterns import api


def centroids(obj):
    return np.array([[sum(p[k] for p in f.Points) / 3.0 for k in range(3)] for f in obj.Mesh.Facets])


def test_a_sphere_has_k_one_over_r_squared_everywhere(doc):
    R = 5000.0  # mm: K = 1 / (5 m)^2 = 0.04 / m2
    ball = doc.addObject("Part::Feature", "Ball")
    ball.Shape = Part.makeSphere(R)
    doc.recompute()
    obj = api.make_curvature_analysis(ball, "Face1", max_edge_length=800.0)
    doc.recompute()
    assert "Invalid" not in obj.State
    K = np.array(obj.FaceCurvature)
    assert len(K) == obj.Mesh.CountFacets == obj.MeshTriangles > 100
    assert np.max(np.abs(K - 0.04)) < 1e-9
    assert obj.SaddleFraction == 0.0 and obj.MinCurvature == pytest.approx(0.04, rel=1e-9)


def test_the_roof_matches_opencascades_curvatures_triangle_by_triangle(doc):
    roof = api.make_example_roof(doc)
    obj = api.make_curvature_analysis(roof, "Face1", max_edge_length=1500.0)
    doc.recompute()
    K = np.array(obj.FaceCurvature)
    face = roof.Shape.Face1
    C = centroids(obj)  # the mesh keeps the triangles' order: facet i is triangle i
    rng = np.random.default_rng(7)
    worst = 0.0
    for i in rng.choice(len(K), 40, replace=False):
        u, v = face.Surface.parameter(App.Vector(*C[i]))
        k1, k2 = face.curvatureAt(u, v)
        worst = max(worst, abs(K[i] - 1e6 * k1 * k2))
    scale = np.max(np.abs(K))
    assert worst < 1e-3 * scale, (worst, scale)
    # the roof's saddles (its left corners) and its domed middle
    assert obj.MinCurvature < 0 < obj.MaxCurvature and 0 < obj.SaddleFraction < 1
    assert math.isfinite(obj.MeanAbsCurvature) and obj.MeanAbsCurvature > 0


def test_the_shown_mesh_read_from_a_binary_ply_is_the_triangle_list_mesh(doc):
    # the analysis's Mesh is read from a binary PLY (the list constructor holds the GIL 7x as
    # long): the same facets in the same order, the same points, the same corners to single
    # precision
    import Mesh

    from freecad.geodesic_patterns.compute import ply

    roof = api.make_example_roof(doc)
    mesh = api.mesh_from_face(roof.Shape.Face1, max_edge_length=500.0)
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    tri = V[F]
    got, want = ply.to_freecad(V, F), Mesh.Mesh(tri.reshape(-1, 3).tolist())
    assert got.CountFacets == want.CountFacets == len(F) and got.CountPoints == want.CountPoints == len(V)
    a, b = (_rotated_to_lowest([[tuple(p) for p in f.Points] for f in m.Facets]) for m in (got, want))
    single = _rotated_to_lowest(tri.astype(np.float32))  # (the kernel keeps single precision)
    assert np.abs(a - b).max() == 0.0 and np.abs(a - single).max() < 1e-6 * np.abs(tri).max()
    assert got.Area == pytest.approx(want.Area, rel=1e-12)
    assert got.Topology[1] == [tuple(int(i) for i in f) for f in F]  # its own points, F's order
    with pytest.raises(ValueError, match="not one of the"):
        ply.to_freecad(V, F + len(V))


def test_the_colours_run_from_blue_through_white_to_red():
    from freecad.geodesic_patterns.features.curvature import diverging_colour, diverging_colours

    assert diverging_colour(0.0) == pytest.approx((0.15, 0.25, 0.85))
    assert diverging_colour(0.5) == pytest.approx((1.0, 1.0, 1.0))
    assert diverging_colour(1.0) == pytest.approx((0.85, 0.2, 0.2))
    assert diverging_colour(-3.0) == diverging_colour(0.0) and diverging_colour(7.0) == diverging_colour(1.0)
    t = np.linspace(-0.2, 1.2, 57)
    assert np.array_equal(diverging_colours(t), [diverging_colour(x) for x in t])


def test_the_analysis_colours_each_triangle_by_its_curvature(doc):
    from freecad.geodesic_patterns.features.curvature import diverging_colours

    roof = api.make_example_roof(doc)
    obj = api.make_curvature_analysis(roof, "Face1", max_edge_length=1500.0)
    doc.recompute()
    K = np.array(obj.FaceCurvature)
    got = np.array([c[:3] for c in obj.FaceColors])
    want = diverging_colours(0.5 + 0.5 * K / np.abs(K).max())
    assert len(got) == len(K) == obj.MeshTriangles and {c[3] for c in obj.FaceColors} == {0.0}  # opaque
    assert np.abs(got - want).max() <= 0.5 / 255 + 1e-7  # (8 bits a channel)
    saddle, dome = got[np.argmin(K)], got[np.argmax(K)]
    assert saddle[2] > saddle[0] and dome[0] > dome[2] + 0.5  # the deepest saddle blue, the top dome red


def _rotated_to_lowest(triangles):
    """Each triangle's corners from its lowest one (x, then y, then z) on, in their order (which
    keeps its orientation): the mesh kernel may start a facet at another corner."""
    c = np.asarray(triangles, dtype=float)
    order = np.lexsort((c[:, :, 2], c[:, :, 1], c[:, :, 0]), axis=-1)
    return np.array([np.roll(t, -k[0], axis=0) for t, k in zip(c, order)])
