"""The parametric ShortestGeodesic object: the locally shortest geodesic between two points of a
face, as a B-spline edge on the exact surface."""

from ..compute import geodesics
from . import kinds
from .base import add_property
from .links import add_uv_properties, linked_surface, uv_property
from .progress import computed
from .tessellations import MeshedFaceFeature, add_mesh_properties, mesh_settings

GROUP = "Shortest geodesic"
RESULT = "Result"


class ShortestGeodesicFeature(MeshedFaceFeature):
    TYPE = kinds.SHORTEST_GEODESIC

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLinkSubGlobal", "Face", GROUP, "The face to run on")
        add_uv_properties(obj, "Start", GROUP, "start point")
        add_uv_properties(obj, "End", GROUP, "end point")
        add_property(
            obj, "App::PropertyLength", "GeodesicLength", RESULT, "Length of the shortest geodesic", read_only=True
        )
        add_property(
            obj, "App::PropertyInteger", "Iterations", RESULT, "Rerouting rounds the solver used", read_only=True
        )
        add_mesh_properties(obj)

    def execute(self, obj):
        import geopat

        face, meshing = linked_surface(obj.Face), mesh_settings(obj)
        start, end = uv_property(obj, "Start"), uv_property(obj, "End")

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = self.mesh_at(face, meshing, progress)
            solver = self.solver(geopat.ShortestPathSolver, mesh)
            return mesh, geodesics.shortest_on_face(face, start, end, mesh=mesh, solver=solver)

        mesh, res = computed("Shortest geodesic", compute)
        obj.Shape = res.edge
        obj.GeodesicLength = res.length
        obj.Iterations = int(res.iterations)
        obj.MeshTriangles = mesh.n_faces
