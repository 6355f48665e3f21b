"""Task panel of the Geodesic object: edits its parameters with a live preview."""

from .. import QT_TRANSLATE_NOOP
from .base import EditPanel, PointRow, Row
from ..preferences import length


class GeodesicTaskPanel(EditPanel):
    """Edits a Geodesic object. Every change recomputes it (the preview); OK keeps the
    changes as one undo step, Cancel restores the object as it was (or removes a new one)."""

    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Geodesic")
    ICON = "Geodesic"
    ROWS = (
        Row("Angle", QT_TRANSLATE_NOOP("GeodesicPatterns", "Angle to u direction"), step=5.0, aim="Start"),
        Row("Length", QT_TRANSLATE_NOOP("GeodesicPatterns", "Length"), minimum=1e-3, step=100.0),
        PointRow("Start", QT_TRANSLATE_NOOP("GeodesicPatterns", "Start point (u, v)")),
        Row("MaxEdgeLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh edge length (0: automatic)")),
    )

    def result_text(self, o):
        return "Traced %s, %d crossings of %d triangles; stopped at the %s." % (
            length(o.TracedLength.Value, 3),
            o.Crossings,
            o.MeshTriangles,
            o.StopReason.replace("_", " "),
        )


class CurvatureTaskPanel(EditPanel):
    """The Gaussian-curvature analysis of a base: the tessellation it is measured on."""

    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Curvature analysis")
    ICON = "CurvatureAnalysis"
    ROWS = (Row("MaxEdgeLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh edge length (0: automatic)")),)

    def result_text(self, o):
        return "Gaussian curvature %.3g to %.3g 1/m² on %d triangles; saddles (K < 0) over %.0f %% of the area." % (
            o.MinCurvature,
            o.MaxCurvature,
            o.MeshTriangles,
            100 * o.SaddleFraction,
        )
