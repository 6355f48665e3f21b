"""The parametric GeodesicWeb object: two or three families of geodesics crossing at a given
angle (a gridshell's beams), each family in its own colour, and the nodes where they cross."""

from ..compute import patterns
from . import kinds
from .base import add_property
from .links import add_uv_properties, linked_surface, uv_property
from .progress import computed
from .tessellations import MeshedFaceFeature, add_mesh_properties, mesh_settings

# the properties' defaults: WebSpec's (one source for them)
DEFAULTS = patterns.WebSpec(width=1000.0)
GROUP = "Web"
RESULT = "Result"


class GeodesicWebFeature(MeshedFaceFeature):
    TYPE = kinds.WEB
    RESULTS_IN_MEMORY = "result"

    def web_result(self, obj):
        """The patterns.WebResult of the last recompute."""
        return self.in_memory(obj, "result")

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLinkSubGlobal", "Face", GROUP, "The face to cover")
        add_property(obj, "App::PropertyInteger", "Families", GROUP, "Number of families (2 or 3)", DEFAULTS.families)
        add_property(
            obj,
            "App::PropertyAngle",
            "CrossingAngle",
            GROUP,
            "Angle at which the families cross (0: 90 for two families, 60 for three)",
            0.0,
        )
        add_property(obj, "App::PropertyLength", "Width", GROUP, "Spacing of the curves of each family", DEFAULTS.width)
        add_uv_properties(obj, "Source", GROUP, "source point")
        add_property(
            obj,
            "App::PropertyAngle",
            "SourceAngle",
            GROUP,
            "Direction of the first family's source geodesic, from the face's u direction",
            0.0,
        )
        add_property(
            obj, "App::PropertyFloat", "AngleWeight", GROUP, "Weight of the crossing-angle term", DEFAULTS.angle_weight
        )
        add_property(
            obj, "App::PropertyFloat", "Lambda", GROUP, "Weight of the regularity term F_Delta", DEFAULTS.lambda_
        )
        add_property(obj, "App::PropertyFloat", "Nu", GROUP, "Weight of the constant-width term F_w", DEFAULTS.nu)
        add_property(
            obj, "App::PropertyInteger", "MaxIterations", GROUP, "Most Gauss-Newton iterations", DEFAULTS.max_iterations
        )
        add_property(obj, "App::PropertyInteger", "Nodes", RESULT, "Number of nodes (curve crossings)", read_only=True)
        add_property(
            obj, "App::PropertyIntegerList", "CurvesPerFamily", RESULT, "Curves of each family", read_only=True
        )
        for name, doc in (
            ("MeanCrossingAngle", "Mean crossing angle at the nodes"),
            ("MinCrossingAngle", "Smallest crossing angle at a node"),
            ("MaxCrossingAngle", "Largest crossing angle at a node"),
        ):
            add_property(obj, "App::PropertyAngle", name, RESULT, doc, read_only=True)
        add_property(
            obj, "App::PropertyFloat", "FinalEnergy", RESULT, "The energy after the optimisation", read_only=True
        )
        add_property(
            obj,
            "App::PropertyIntegerList",
            "EdgeFamily",
            RESULT,
            "Per edge: the family it belongs to (0, 1, 2; the colours)",
            read_only=True,
        )
        add_mesh_properties(obj)

    def execute(self, obj):
        import Part

        import geopat

        face = linked_surface(obj.Face)
        meshing = mesh_settings(obj)
        spec = web_spec(obj)

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = self.mesh_at(face, meshing, progress)
            heat = self.solver(geopat.HeatDistanceSolver, mesh, progress)
            return mesh, patterns.web_on_face(face, mesh=mesh, progress=progress, heat=heat, spec=spec)

        mesh, res = computed("Geodesic web", compute)
        self.result = res  # the patterns.WebResult (levels, nodes), for the gridshell's laths
        edges = [e for fam in res.family_edges for e in fam]
        if not edges:
            raise ValueError("the web has no curves: check the source point and the width")
        obj.Shape = Part.Compound(edges + [Part.Vertex(p) for p in res.nodes])
        obj.Nodes = len(res.nodes)
        obj.CurvesPerFamily = [len(f) for f in res.family_edges]
        obj.MeanCrossingAngle, obj.MinCrossingAngle, obj.MaxCrossingAngle = (
            res.mean_angle,
            res.min_angle,
            res.max_angle,
        )
        obj.FinalEnergy = res.final_energy
        obj.MeshTriangles = mesh.n_faces
        obj.EdgeFamily = [i for i, fam in enumerate(res.family_edges) for _ in fam]


def web_spec(obj):
    """The WebSpec a GeodesicWeb object's properties say (the one place they are read)."""
    return patterns.WebSpec(
        width=obj.Width.Value,
        families=obj.Families,
        angle=obj.CrossingAngle.Value or None,
        uv=uv_property(obj, "Source"),
        source_angle=obj.SourceAngle.Value,
        angle_weight=obj.AngleWeight,
        lambda_=obj.Lambda,
        nu=obj.Nu,
        max_iterations=obj.MaxIterations,
    )
