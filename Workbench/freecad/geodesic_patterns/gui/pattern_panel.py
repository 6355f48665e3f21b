"""Task panel of the GeodesicPattern object: method, width, source, with a live preview."""

from ..compute.patterns import LEVEL_SET_STARTS, PATTERN_METHODS
from .panel_base import EditPanel


class PatternTaskPanel(EditPanel):
    UI_FILE = "pattern.ui"

    def __init__(self, obj, created):
        super().__init__(obj, created)
        f = self.form
        f.method.addItems(list(PATTERN_METHODS))
        f.method.setCurrentIndex(list(PATTERN_METHODS).index(obj.Method))
        f.levelSetStart.addItems(list(LEVEL_SET_STARTS))
        f.levelSetStart.setCurrentIndex(list(LEVEL_SET_STARTS).index(obj.LevelSetStart))
        for w, v in (
            (f.patternWidth, obj.Width.Value),
            (f.angle, obj.Angle.Value),
            (f.sourceU, obj.SourceU),
            (f.sourceV, obj.SourceV),
            (f.sourceAngle, obj.SourceAngle.Value),
            (f.maxEdgeLength, obj.MaxEdgeLength.Value),
            (f.tolerance, 100 * obj.Tolerance),
            (f.alignment, obj.Alignment),
            (f.lambdaWeight, obj.Lambda),
            (f.nuWeight, obj.Nu),
            (f.maxIterations, obj.MaxIterations),
        ):
            w.setValue(v)
        f.autoSource.setChecked(obj.AutoSource)
        self.connect(
            (
                f.patternWidth,
                f.angle,
                f.sourceU,
                f.sourceV,
                f.sourceAngle,
                f.maxEdgeLength,
                f.tolerance,
                f.alignment,
                f.lambdaWeight,
                f.nuWeight,
                f.maxIterations,
            )
        )
        f.levelSetStart.currentIndexChanged.connect(self.update)
        f.method.currentIndexChanged.connect(self.update)
        f.autoSource.toggled.connect(self.update)
        self.show_result()

    def write(self, obj):
        f = self.form
        obj.Method = f.method.currentText()
        obj.Width = f.patternWidth.value()
        obj.Angle = f.angle.value()
        obj.SourceU, obj.SourceV = f.sourceU.value(), f.sourceV.value()
        obj.SourceAngle = f.sourceAngle.value()
        obj.MaxEdgeLength = f.maxEdgeLength.value()
        obj.AutoSource = f.autoSource.isChecked()
        obj.Tolerance = f.tolerance.value() / 100.0
        obj.Alignment = f.alignment.value()
        obj.LevelSetStart = f.levelSetStart.currentText()
        obj.Lambda, obj.Nu = f.lambdaWeight.value(), f.nuWeight.value()
        obj.MaxIterations = f.maxIterations.value()

    def result_text(self, o):
        text = "%d rows of %d pieces, spacing %.1f to %.1f mm (mean %.1f, variation %.1f %%), coverage %.0f %%." % (
            o.Curves,
            o.Pieces,
            o.MinSpacing.Value,
            o.MaxSpacing.Value,
            o.MeanSpacing.Value,
            100 * o.SpacingCV,
            100 * o.Coverage,
        )
        return text + (" Stopped: %s." % o.StopReason if o.StopReason else "")
