"""Task panels of the Panels object (method, width, ruling limit, fitting tolerance) and of the
FlatPanels object (spacing), with a live preview."""

from ..compute import panels
from .panel_base import EditPanel


class PanelsTaskPanel(EditPanel):
    UI_FILE = "panels.ui"

    def __init__(self, obj, created):
        super().__init__(obj, created)
        f = self.form
        f.method.addItems(list(panels.PANEL_METHODS))
        f.method.setCurrentIndex(list(panels.PANEL_METHODS).index(obj.Method))
        for w, v in (
            (f.panelWidth, obj.PanelWidth.Value),
            (f.minRulingAngle, obj.MinRulingAngle.Value),
            (f.fitTolerance, obj.FitTolerance.Value),
        ):
            w.setValue(v)
        self.connect((f.panelWidth, f.minRulingAngle, f.fitTolerance))
        f.method.currentIndexChanged.connect(self.update)
        self.show_result()

    def write(self, obj):
        f = self.form
        obj.Method = f.method.currentText()
        obj.PanelWidth = f.panelWidth.value()
        obj.MinRulingAngle = f.minRulingAngle.value()
        obj.FitTolerance = f.fitTolerance.value()

    def result_text(self, o):
        return (
            "%d panels; largest gap %.1f mm, largest overlap %.1f mm; off the surface %.1f mm at most "
            "(mean %.1f); %d rulings left out where panels split."
            % (o.Panels, o.MaxGap.Value, o.MaxOverlap.Value, o.MaxDeviation.Value, o.MeanDeviation.Value, o.Splits)
        )


class UnrollTaskPanel(EditPanel):
    UI_FILE = "unroll.ui"

    def __init__(self, obj, created):
        super().__init__(obj, created)
        self.form.spacing.setValue(obj.Spacing.Value)
        self.connect((self.form.spacing,))
        self.show_result()

    def write(self, obj):
        obj.Spacing = self.form.spacing.value()

    def result_text(self, o):
        return (
            "%d flat panels, total length %.0f mm, area %.2f m²; lengths kept to %.1e, centrelines straight "
            "to %.1e of their length."
            % (o.Panels, o.TotalLength.Value, o.FlatArea.Value / 1e6, o.LengthError, o.Straightness)
        )
