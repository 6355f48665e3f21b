"""The parametric CurvatureAnalysis object: the base's tessellation as a mesh, with the Gaussian
curvature of the exact surface at the centre of every triangle (the view colours it: saddles
blue, domes red). Where K < 0 the surface has asymptotic directions, near which planks' rulings
turn to the tangent; where |K| is large a plank of a given width bends most."""

import numpy

from ..compute import ply
from . import kinds
from .base import add_property
from .links import linked_surface
from .progress import computed
from .tessellations import MeshedFaceFeature, add_mesh_properties, mesh_settings

GROUP = "Curvature"
RESULT = "Result"
PER_M2 = 1e6  # 1/mm^2 to 1/m^2


def diverging_colours(t):
    """Blue (0) through white (1/2) to red (1), an (n, 3) array of (r, g, b) for an array t of n
    values, each clipped to [0, 1]."""
    t = numpy.clip(numpy.asarray(t, dtype=float), 0.0, 1.0)[:, None]
    blue = numpy.array([0.15, 0.25, 0.85]) + numpy.array([0.85, 0.75, 0.15]) * (t / 0.5)
    red = numpy.ones(3) - numpy.array([0.15, 0.8, 0.8]) * ((t - 0.5) / 0.5)
    return numpy.where(t < 0.5, blue, red)


def packed_colours(rgb):
    """(r, g, b) rows in [0, 1] as the packed 0xRRGGBB00 integers a colour-list property takes
    (opaque), in a Python list: 400k of them in 0.01 s where tuples took 0.15 s holding the GIL
    (the window stalls meanwhile)."""
    c = numpy.rint(numpy.clip(numpy.asarray(rgb, dtype=float), 0.0, 1.0) * 255).astype(numpy.uint32)
    return ((c[:, 0] << 24) | (c[:, 1] << 16) | (c[:, 2] << 8)).tolist()


def diverging_colour(t):
    """diverging_colours of one value t, as (r, g, b)."""
    return tuple(float(c) for c in diverging_colours([t])[0])


class CurvatureAnalysisFeature(MeshedFaceFeature):
    TYPE = kinds.CURVATURE_ANALYSIS
    UV_PREFIXES = ()

    @staticmethod
    def setup(obj):
        add_property(
            obj,
            "App::PropertyLinkSubGlobal",
            "Face",
            GROUP,
            "The face to analyse (several faces of one shape: a shell; or a mesh)",
        )
        add_property(
            obj,
            "App::PropertyFloatList",
            "FaceCurvature",
            RESULT,
            "Per triangle: the Gaussian curvature K of the surface at its centre, in 1/m2 (the colours)",
            read_only=True,
        )
        for name, doc in (
            ("MinCurvature", "Smallest Gaussian curvature, 1/m2 (negative: a saddle)"),
            ("MaxCurvature", "Largest Gaussian curvature, 1/m2"),
            ("MeanAbsCurvature", "Mean of |K| over the triangles, weighted by their area, 1/m2"),
        ):
            add_property(obj, "App::PropertyFloat", name, RESULT, doc, read_only=True)
        add_property(
            obj,
            "App::PropertyFloat",
            "SaddleFraction",
            RESULT,
            "Part of the area where K < 0 (asymptotic directions exist there)",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyColorList",
            "FaceColors",
            RESULT,
            "Per triangle: the colour of its curvature (blue -max |K|, white 0, red +max |K|), shown with Coloring",
        )
        obj.setEditorMode("FaceColors", 2)
        add_mesh_properties(obj)

    def execute(self, obj):
        import geopat

        face, meshing, label = linked_surface(obj.Face), mesh_settings(obj), obj.Face[0].Label

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = self.mesh_at(face, meshing, progress)
            V, F = numpy.asarray(mesh.vertices), numpy.asarray(mesh.faces)
            if len(F) == 0:
                raise ValueError("the tessellation of %s has no triangles" % label)
            centres = numpy.full((len(F), 3), 1.0 / 3.0)
            K = PER_M2 * numpy.asarray(geopat.gaussian_curvature_at(mesh, numpy.arange(len(F)), centres))
            if not numpy.all(numpy.isfinite(K)):
                raise ValueError("the Gaussian curvature of %s is not finite at some triangles" % label)
            top = float(numpy.max(numpy.abs(K))) or 1.0
            colours = packed_colours(diverging_colours(0.5 + 0.5 * K / top))
            a, b, c = (V[F[:, k]] for k in range(3))
            area = 0.5 * numpy.linalg.norm(numpy.cross(b - a, c - a), axis=1)
            stats = (
                float(K.min()),
                float(K.max()),
                float(numpy.sum(numpy.abs(K) * area) / numpy.sum(area)),
                float(numpy.sum(area[K < 0]) / numpy.sum(area)),
            )
            return ply.to_freecad(V, F), K.tolist(), colours, stats

        # (the main thread only sets the properties: its part stalls the window)
        shown, K, colours, stats = computed("Curvature analysis", compute)
        obj.Mesh = shown
        obj.FaceCurvature = K
        obj.FaceColors = colours
        obj.MinCurvature, obj.MaxCurvature, obj.MeanAbsCurvature, obj.SaddleFraction = stats
        obj.MeshTriangles = len(K)
