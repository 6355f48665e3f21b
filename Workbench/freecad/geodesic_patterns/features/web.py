"""The parametric GeodesicWeb object: two or three families of geodesics crossing at a given
angle (a gridshell's beams), each family in its own colour, and the nodes where they cross."""

from ..compute import patterns
from . import kinds
from .base import add_property, length_argument
from .links import add_uv_properties, linked_surface, new_face_feature, set_uv_property, uv_property
from .progress import computed
from .tessellations import MeshedFaceFeature, add_mesh_properties, mesh_settings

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
        add_property(obj, "App::PropertyInteger", "Families", GROUP, "Number of families (2 or 3)", 2)
        add_property(
            obj,
            "App::PropertyAngle",
            "CrossingAngle",
            GROUP,
            "Angle at which the families cross (0: 90 for two families, 60 for three)",
            0.0,
        )
        add_property(obj, "App::PropertyLength", "Width", GROUP, "Spacing of the curves of each family", 1000.0)
        add_uv_properties(obj, "Source", GROUP, "source point")
        add_property(
            obj,
            "App::PropertyAngle",
            "SourceAngle",
            GROUP,
            "Direction of the first family's source geodesic, from the face's u direction",
            0.0,
        )
        add_property(obj, "App::PropertyFloat", "AngleWeight", GROUP, "Weight of the crossing-angle term", 1.0)
        add_property(obj, "App::PropertyFloat", "Lambda", GROUP, "Weight of the regularity term F_Delta", 0.01)
        add_property(obj, "App::PropertyFloat", "Nu", GROUP, "Weight of the constant-width term F_w", 1.0)
        add_property(obj, "App::PropertyInteger", "MaxIterations", GROUP, "Most Gauss-Newton iterations", 100)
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
        settings = dict(
            families=obj.Families,
            angle=obj.CrossingAngle.Value or None,
            uv=uv_property(obj, "Source"),
            source_angle=obj.SourceAngle.Value,
            angle_weight=obj.AngleWeight,
            lambda_=obj.Lambda,
            nu=obj.Nu,
            max_iterations=obj.MaxIterations,
        )
        width = obj.Width.Value

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = self.mesh_at(face, meshing, progress)
            heat = self.solver(geopat.HeatDistanceSolver, mesh, progress)
            return mesh, patterns.web_on_face(face, width, mesh=mesh, progress=progress, heat=heat, **settings)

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


def create_web(
    base,
    sub_name="Face1",
    width=1000.0,
    families=2,
    angle=None,
    uv=None,
    source_angle=0.0,
    point=None,
    doc=None,
    name="GeodesicWeb",
):
    """See api.make_web."""
    if families not in (2, 3):
        raise ValueError("a geodesic web has 2 or 3 families (got %r)" % (families,))
    checked_width = length_argument(width, "the web width")
    obj, uv = new_face_feature(GeodesicWebFeature, base, sub_name, uv, doc, name, point)
    obj.Width = checked_width
    obj.Families = int(families)
    obj.CrossingAngle = float(angle or 0.0)
    set_uv_property(obj, "Source", uv)
    obj.SourceAngle = float(source_angle or 0.0)
    return obj

