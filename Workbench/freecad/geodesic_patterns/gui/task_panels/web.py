"""Task panel of the GeodesicWeb object: families, crossing angle, width, source, with a live preview."""

from .. import QT_TRANSLATE_NOOP
from .base import PointRow, Row
from .source_preview import SourcePreviewPanel


class WebTaskPanel(SourcePreviewPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Geodesic web")
    ICON = "GeodesicWeb"
    ROWS = (
        Row("Families", QT_TRANSLATE_NOOP("GeodesicPatterns", "Families"), minimum=2, maximum=3),
        Row(
            "CrossingAngle",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Crossing angle (0: automatic)"),
            minimum=0.0,
            maximum=179.0,
        ),
        Row("Width", QT_TRANSLATE_NOOP("GeodesicPatterns", "Width"), minimum=1e-3, step=100.0),
        PointRow("Source", QT_TRANSLATE_NOOP("GeodesicPatterns", "Source point (u, v)")),
        Row("SourceAngle", QT_TRANSLATE_NOOP("GeodesicPatterns", "Source direction"), step=5.0, aim="Source"),
        Row("AngleWeight", QT_TRANSLATE_NOOP("GeodesicPatterns", "Angle weight"), minimum=0.0, maximum=1e6),
        Row("MaxIterations", QT_TRANSLATE_NOOP("GeodesicPatterns", "Iterations"), minimum=1, maximum=100000),
        Row("MaxEdgeLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh edge length (0: automatic)")),
    )

    def result_text(self, o):
        return "%s curves, %d nodes, crossing angle %.1f° (%.1f° to %.1f°), energy %.3g." % (
            " + ".join(str(n) for n in o.CurvesPerFamily),
            o.Nodes,
            o.MeanCrossingAngle.Value,
            o.MinCrossingAngle.Value,
            o.MaxCrossingAngle.Value,
            o.FinalEnergy,
        )
