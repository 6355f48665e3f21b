"""Task panel of the GeodesicWeb object: families, crossing angle, width, source, with a live preview."""

from .panel_base import EditPanel


class WebTaskPanel(EditPanel):
    UI_FILE = "web.ui"

    def __init__(self, obj, created):
        super().__init__(obj, created)
        f = self.form
        f.families.setValue(obj.Families)
        for w, v in (
            (f.crossingAngle, obj.CrossingAngle.Value),
            (f.webWidth, obj.Width.Value),
            (f.sourceU, obj.SourceU),
            (f.sourceV, obj.SourceV),
            (f.sourceAngle, obj.SourceAngle.Value),
            (f.angleWeight, obj.AngleWeight),
            (f.maxIterations, obj.MaxIterations),
            (f.maxEdgeLength, obj.MaxEdgeLength.Value),
        ):
            w.setValue(v)
        self.connect(
            (
                f.families,
                f.crossingAngle,
                f.webWidth,
                f.sourceU,
                f.sourceV,
                f.sourceAngle,
                f.angleWeight,
                f.maxIterations,
                f.maxEdgeLength,
            )
        )
        self.show_result()

    def write(self, obj):
        f = self.form
        obj.Families = f.families.value()
        obj.CrossingAngle = f.crossingAngle.value()
        obj.Width = f.webWidth.value()
        obj.SourceU, obj.SourceV = f.sourceU.value(), f.sourceV.value()
        obj.SourceAngle = f.sourceAngle.value()
        obj.AngleWeight = f.angleWeight.value()
        obj.MaxIterations = f.maxIterations.value()
        obj.MaxEdgeLength = f.maxEdgeLength.value()

    def result_text(self, o):
        return "%s curves, %d nodes, crossing angle %.1f° (%.1f° to %.1f°), energy %.3g." % (
            " + ".join(str(n) for n in o.CurvesPerFamily),
            o.Nodes,
            o.MeanCrossingAngle.Value,
            o.MinCrossingAngle.Value,
            o.MaxCrossingAngle.Value,
            o.FinalEnergy,
        )
