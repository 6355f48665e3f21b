"""Task panels of the Panels object (method, width, ruling limit, fitting tolerance, trimming) and
of the FlatPanels object (spacing), with a live preview."""

from .. import QT_TRANSLATE_NOOP
from .base import EditPanel, Row
from ..preferences import length


class PanelsTaskPanel(EditPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Panels")
    ICON = "Panels"
    BASE_LABEL = QT_TRANSLATE_NOOP("GeodesicPatterns", "Pattern")
    ROWS = (
        Row("Method", QT_TRANSLATE_NOOP("GeodesicPatterns", "Method")),
        Row(
            "PanelWidth",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Panel width (0: the pattern's)"),
            methods=("binormal",),
            step=100.0,
        ),
        Row(
            "MinRulingAngle",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Smallest ruling angle"),
            minimum=0.0,
            maximum=89.0,
        ),
        Row(
            "MaxStandoff",
            QT_TRANSLATE_NOOP("GeodesicPatterns", "Largest standoff (0: automatic)"),
            step=10.0,
        ),
        Row("FitTolerance", QT_TRANSLATE_NOOP("GeodesicPatterns", "Fitting tolerance"), minimum=1e-4, step=0.1),
        Row("TrimToBoundary", QT_TRANSLATE_NOOP("GeodesicPatterns", "Cut at the border")),
        Row("BorderRows", QT_TRANSLATE_NOOP("GeodesicPatterns", "Border rows"), methods=("binormal",)),
    )

    def result_text(self, o):
        return (
            (
                "%d panels; largest gap %s, largest overlap %s; off the surface %s at most "
                "(mean %s); %d rulings left out where panels split."
                % (
                    o.Panels,
                    length(o.MaxGap.Value),
                    length(o.MaxOverlap.Value),
                    length(o.MaxDeviation.Value),
                    length(o.MeanDeviation.Value),
                    o.Splits,
                )
            )
            + (" Coverage %.1f %%." % (100 * o.Coverage) if hasattr(o, "Coverage") else "")
            + (
                " %d rulings cut away, standing off more than %s."
                % (o.RulingsOffSurface, length(o.StandoffBound.Value))
                if getattr(o, "RulingsOffSurface", 0)
                else ""
            )
        )


class UnrollTaskPanel(EditPanel):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns", "Unroll")
    ICON = "FlatPanels"
    BASE_LABEL = QT_TRANSLATE_NOOP("GeodesicPatterns", "Panels")
    ROWS = (Row("Spacing", QT_TRANSLATE_NOOP("GeodesicPatterns", "Spacing (0: a quarter of the widest)"), step=50.0),)

    def result_text(self, o):
        return (
            "%d flat panels, total length %s, area %.2f m²; lengths kept to %.1e, centrelines straight "
            "to %.1e of their length."
            % (o.Panels, length(o.TotalLength.Value, 0), o.FlatArea.Value / 1e6, o.LengthError, o.Straightness)
        )
