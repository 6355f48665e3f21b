"""The parametric GeodesicPattern object: a family of geodesics at nearly constant spacing on a
face, as B-spline edges on the exact surface, with its spacing statistics."""

from ..compute import patterns
from . import kinds
from .base import add_enum, add_property
from .links import add_uv_properties, linked_surface, uv_property
from .progress import computed
from .tessellations import MeshedFaceFeature, add_mesh_properties, mesh_settings

# the properties' defaults: PatternSpec's (one source for them)
DEFAULTS = patterns.PatternSpec(width=1000.0)
GROUP = "Pattern"
RESULT = "Result"


class GeodesicPatternFeature(MeshedFaceFeature):
    TYPE = kinds.PATTERN
    RESULTS_IN_MEMORY = "result"

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLinkSubGlobal", "Face", GROUP, "The face to cover")
        add_enum(obj, "Method", GROUP, "How the curves are found", patterns.PATTERN_METHODS)
        add_property(
            obj, "App::PropertyLength", "Width", GROUP, "Spacing of the curves (the plank width)", DEFAULTS.width
        )
        add_property(
            obj,
            "App::PropertyAngle",
            "Angle",
            GROUP,
            "Parallel transport method: angle of the curves to the source geodesic",
            DEFAULTS.angle,
        )
        add_uv_properties(obj, "Source", GROUP, "source point")
        add_property(
            obj,
            "App::PropertyAngle",
            "SourceAngle",
            GROUP,
            "Direction of the source geodesic, from the face's u direction",
            0.0,
        )
        add_property(
            obj,
            "App::PropertyLinkSubGlobal",
            "SourceEdge",
            GROUP,
            "Optional: an edge drawn on the face; the source is the geodesic nearest to it",
        )
        add_property(
            obj,
            "App::PropertyBool",
            "AutoSource",
            GROUP,
            "Orient the source geodesic along the face's longest extent (ignores SourceAngle)",
            False,
        )
        add_property(
            obj,
            "App::PropertyInteger",
            "MaxCurves",
            GROUP,
            "Evolution methods: most rows to each side",
            DEFAULTS.max_curves,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "Tolerance",
            GROUP,
            "Piecewise evolution: largest deviation from the width, as a fraction of it",
            DEFAULTS.tolerance,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "MinPieceLength",
            GROUP,
            "Piecewise evolution: shortest piece aimed at (0: three widths)",
            DEFAULTS.min_piece_length,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "Alignment",
            GROUP,
            "Piecewise evolution: how far (in widths) a breakpoint moves to line up with the row before",
            DEFAULTS.alignment,
        )
        add_enum(obj, "LevelSetStart", GROUP, "Level-set method: the initial field", patterns.LEVEL_SET_STARTS)
        add_property(
            obj,
            "App::PropertyFloat",
            "Lambda",
            GROUP,
            "Level-set methods: weight of the regularity term F_Delta",
            DEFAULTS.lambda_,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "Nu",
            GROUP,
            "Level-set methods: weight of the constant-width term F_w",
            DEFAULTS.nu,
        )
        add_property(
            obj,
            "App::PropertyInteger",
            "MaxIterations",
            GROUP,
            "Level-set methods: most Gauss-Newton iterations",
            DEFAULTS.max_iterations,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "FinalEnergy",
            RESULT,
            "Level-set method: the energy F after the optimisation",
            read_only=True,
        )
        add_property(obj, "App::PropertyInteger", "Pieces", RESULT, "Number of pieces (edges)", read_only=True)
        for name, doc in (
            ("MinSpacing", "Smallest spacing between neighbours"),
            ("MaxSpacing", "Largest spacing between neighbours"),
            ("MeanSpacing", "Mean spacing between neighbours"),
        ):
            add_property(obj, "App::PropertyLength", name, RESULT, doc, read_only=True)
        add_property(
            obj,
            "App::PropertyFloat",
            "SpacingCV",
            RESULT,
            "Mean coefficient of variation of the spacing (standard deviation / mean)",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "Coverage",
            RESULT,
            "Fraction of the face's area inside the strips between curves",
            read_only=True,
        )
        add_property(obj, "App::PropertyInteger", "Curves", RESULT, "Number of curves", read_only=True)
        add_property(obj, "App::PropertyString", "StopReason", RESULT, "Why the evolution stopped", read_only=True)
        add_property(
            obj,
            "App::PropertyFloatList",
            "EdgeDeviation",
            RESULT,
            "Per edge: deviation of its spacing from the width, as a fraction of it (the colours)",
            read_only=True,
        )
        add_mesh_properties(obj)

    def execute(self, obj):
        import Part

        import geopat

        face = linked_surface(obj.Face)
        spec, level_set = pattern_spec(obj), obj.Method == "level set"
        meshing = mesh_settings(obj)

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = self.mesh_at(face, meshing, progress)
            heat = self.solver(geopat.HeatDistanceSolver, mesh, progress) if level_set else None
            coarse = None
            if spec.method == "segmented level set":  # (a mesh base's is decimated: 4 s at 100k, kept)
                coarse = self.derived("coarse start", mesh, lambda: patterns.coarse_start_mesh(face, mesh, progress))
            return mesh, patterns.pattern_on_face(
                face, spec=spec, mesh=mesh, progress=progress, heat=heat, coarse=coarse
            )

        mesh, res = computed("Geodesic pattern (%s)" % obj.Method, compute)
        if not res.edges:
            raise ValueError("the pattern has no curves: check the source point and the width")
        obj.Shape = Part.Compound(res.edges)
        obj.MinSpacing = res.min_spacing if res.min_spacing == res.min_spacing else 0.0
        obj.MaxSpacing = res.max_spacing if res.max_spacing == res.max_spacing else 0.0
        obj.MeanSpacing = res.mean_spacing if res.mean_spacing == res.mean_spacing else 0.0
        obj.SpacingCV = res.mean_cv if res.mean_cv == res.mean_cv else 0.0
        obj.Coverage = res.coverage
        obj.Curves = res.curve_count
        obj.Pieces = len(res.edges)
        obj.StopReason = res.stop_reason
        self.result = res  # the api.PatternResult (curves, spacing profiles), for scripts
        obj.FinalEnergy = res.final_energy or 0.0
        obj.MeshTriangles = mesh.n_faces
        # per edge, for the colours: the larger deviation of the spacing from the width on either
        # side of its row
        rowdev = [abs(sp.mean - obj.Width.Value) / obj.Width.Value if sp.hits else 0.0 for sp in res.spacing]
        obj.EdgeDeviation = [
            max([rowdev[j] for j in (r - 1, r) if 0 <= j < len(rowdev)] or [0.0]) for r in res.edge_rows
        ]


def pattern_spec(obj):
    """The PatternSpec a GeodesicPattern object's properties say (the one place they are read)."""
    return patterns.PatternSpec(
        width=obj.Width.Value,
        method=obj.Method,
        uv=uv_property(obj, "Source"),
        source_angle=None if obj.AutoSource else obj.SourceAngle.Value,
        angle=obj.Angle.Value,
        max_curves=obj.MaxCurves,
        tolerance=obj.Tolerance,
        min_piece_length=obj.MinPieceLength.Value,
        alignment=obj.Alignment,
        source_edge=source_edge(obj),
        level_set_start=obj.LevelSetStart,
        lambda_=obj.Lambda,
        nu=obj.Nu,
        max_iterations=obj.MaxIterations,
    )


def source_edge(obj):
    """The edge named by the SourceEdge link, or None."""
    link = obj.SourceEdge
    if not link or link[0] is None or not link[1]:
        return None
    sub = link[1][0]
    if not sub.startswith("Edge"):
        raise ValueError("SourceEdge must name an edge (got %r)" % sub)
    return link[0].Shape.getElement(sub)
