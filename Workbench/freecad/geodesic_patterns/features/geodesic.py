"""The parametric Geodesic object: a straightest geodesic on a face, as a B-spline edge."""

from ..compute import geodesics
from . import kinds
from .base import add_property
from .links import add_uv_properties, linked_surface, uv_property
from .progress import computed
from .tessellations import MeshedFaceFeature, add_mesh_properties, mesh_settings

GROUP = "Geodesic"
RESULT = "Result"


class GeodesicFeature(MeshedFaceFeature):
    """Traces a straightest geodesic on the linked face; the shape is the edge on the surface."""

    TYPE = kinds.GEODESIC

    @staticmethod
    def setup(obj):
        add_property(
            obj,
            "App::PropertyLinkSubGlobal",
            "Face",
            GROUP,
            "The face to trace on (several faces of one shape: a shell; or a mesh)",
        )
        add_uv_properties(obj, "Start", GROUP, "start point")
        add_property(
            obj,
            "App::PropertyAngle",
            "Angle",
            GROUP,
            "Start direction, from the face's u direction about its normal",
            0.0,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "Length",
            GROUP,
            "Length to trace; the geodesic stops earlier at the face's boundary",
            1000.0,
        )
        add_property(
            obj,
            "App::PropertyBool",
            "BothWays",
            GROUP,
            "Trace backwards from the start too, and join the halves",
            False,
        )
        add_property(obj, "App::PropertyLength", "TracedLength", RESULT, "Length actually traced", read_only=True)
        add_property(
            obj,
            "App::PropertyString",
            "StopReason",
            RESULT,
            "Why the trace stopped: length, boundary or step_limit (backward/forward when both ways differ)",
            read_only=True,
        )
        add_property(
            obj, "App::PropertyInteger", "Crossings", RESULT, "Mesh edges and vertices crossed", read_only=True
        )
        add_mesh_properties(obj)

    def execute(self, obj):
        face, meshing = linked_surface(obj.Face), mesh_settings(obj)
        start, angle, length, both = uv_property(obj, "Start"), obj.Angle.Value, obj.Length.Value, obj.BothWays

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = self.mesh_at(face, meshing, progress)
            return mesh, geodesics.trace_on_face(face, start, angle, length, mesh=mesh, both_ways=both)

        mesh, result = computed("Geodesic", compute)
        obj.Shape = result.edge
        obj.TracedLength = result.length
        obj.StopReason = result.stop
        obj.Crossings = int(result.crossings)
        obj.MeshTriangles = mesh.n_faces
