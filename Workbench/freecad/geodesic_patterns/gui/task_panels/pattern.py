"""Task panel of the GeodesicPattern object: method, width, source, with a live preview; only the
rows of the chosen method are shown."""

from .. import QT_TRANSLATE_NOOP
from .base import PointRow, Row
from ..preferences import length
from .source_preview import SourcePreviewPanel

C = "GeodesicPatterns"
LEVEL_SETS = ("level set", "segmented level set")


class PatternTaskPanel(SourcePreviewPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Geodesic pattern")
    ICON = "GeodesicPattern"
    ROWS = (
        Row("Method", QT_TRANSLATE_NOOP("GeodesicPatterns", "Method")),
        Row("Width", QT_TRANSLATE_NOOP("GeodesicPatterns", "Width"), minimum=1e-3, step=100.0),
        Row(
            "Angle",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Angle to the source"),
            methods=("parallel transport",),
            minimum=1.0,
            maximum=179.0,
        ),
        PointRow("Source", QT_TRANSLATE_NOOP("GeodesicPatterns", "Source point (u, v)")),
        Row("SourceAngle", QT_TRANSLATE_NOOP("GeodesicPatterns", "Source direction"), step=5.0, aim="Source"),
        Row("AutoSource", QT_TRANSLATE_NOOP("GeodesicPatterns", "Along the longest extent")),
        Row(
            "Tolerance",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Tolerance"),
            methods=("piecewise evolution", "segmented level set"),
            scale=100.0,
            suffix=" %",
            minimum=0.1,
            maximum=50.0,
            decimals=1,
        ),
        Row(
            "Alignment",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Breakpoint alignment"),
            methods=("piecewise evolution",),
            suffix=" W",
            minimum=0.0,
            maximum=20.0,
            decimals=2,
        ),
        Row("LevelSetStart", QT_TRANSLATE_NOOP("GeodesicPatterns", "Level-set start"), methods=("level set",)),
        Row(
            "Lambda",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Regularity weight"),
            methods=LEVEL_SETS,
            minimum=0.0,
            maximum=100.0,
            step=0.01,
        ),
        Row(
            "Nu",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Width weight"),
            methods=LEVEL_SETS,
            minimum=0.0,
            maximum=1000.0,
            decimals=3,
        ),
        Row(
            "MaxIterations",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Iterations"),
            methods=LEVEL_SETS,
            minimum=1,
            maximum=100000,
        ),
        Row("MaxEdgeLength", QT_TRANSLATE_NOOP("GeodesicPatterns", "Mesh edge length (0: automatic)")),
    )

    def result_text(self, o):
        text = "%d rows of %d pieces, spacing %s to %s (mean %s, variation %.1f %%), coverage %.0f %%." % (
            o.Curves,
            o.Pieces,
            length(o.MinSpacing.Value),
            length(o.MaxSpacing.Value),
            length(o.MeanSpacing.Value),
            100 * o.SpacingCV,
            100 * o.Coverage,
        )
        return text + (" Stopped: %s." % o.StopReason if o.StopReason else "")
