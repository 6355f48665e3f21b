"""The CurvatureAnalysis object: the Gaussian curvature of the exact surface on the base's
triangles, against the sphere's 1/R^2 and against OpenCASCADE's own curvatures of the roof."""

import math

import FreeCAD as App
import numpy as np
import Part
import pytest

from freecad.geodesic_patterns import api


@pytest.fixture
def doc():
    d = App.newDocument("Curvature")
    yield d
    App.closeDocument(d.Name)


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
