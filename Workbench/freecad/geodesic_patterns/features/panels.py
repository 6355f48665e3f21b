"""The parametric Panels object (developable planks along a geodesic pattern, as B-spline ruled
faces, coloured by their distance to the surface) and FlatPanels (their developments laid out
side by side in the XY plane, with centrelines and ruling marks)."""

from dataclasses import replace

import FreeCAD as App

from ..compute import panels
from . import kinds
from .base import Feature, add_enum, add_property
from .links import linked_surface
from .progress import computed
from .tessellations import MeshedFaceFeature, mesh_settings
from .pattern import pattern_spec

# the properties' defaults: PanelsSpec's, a Panels object cutting its planks at the border and
# adding border rows (the headless panels_on_face does neither unless asked)
DEFAULTS = replace(panels.PanelsSpec(), trim=True, border_rows=True)
COVERAGE_WARNING = 0.9  # planks covering less of the surface are reported on the console

GROUP = "Panels"
RESULT = "Result"


class PanelsFeature(MeshedFaceFeature):
    TYPE = kinds.PANELS
    RESULTS_IN_MEMORY = "result"

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Pattern", GROUP, "The geodesic pattern the panels follow")
        add_enum(obj, "Method", GROUP, "How the developable strips are built", panels.PANEL_METHODS)
        add_property(
            obj,
            "App::PropertyLength",
            "PanelWidth",
            GROUP,
            "Binormal method: the plank width (0: the pattern's width)",
            DEFAULTS.panel_width or 0.0,
        )
        add_property(
            obj,
            "App::PropertyAngle",
            "MinRulingAngle",
            GROUP,
            "Rulings closer than this to the curve's tangent split the panel (binormal) or are dropped "
            "(tangent developable)",
            DEFAULTS.min_ruling_angle,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "FitTolerance",
            GROUP,
            "Tolerance of the B-spline faces fitted through the rulings",
            DEFAULTS.tolerance,
        )
        add_property(
            obj,
            "App::PropertyBool",
            "TrimToBoundary",
            GROUP,
            "Cut the planks where they leave the face over its border",
            DEFAULTS.trim,
        )
        add_property(
            obj,
            "App::PropertyBool",
            "BorderRows",
            GROUP,
            "Binormal method, planks cut at the border: rows of planks beyond the pattern's outermost curves where "
            "the face reaches further than half a width past them (kept where they fit the surface as well as the "
            "rows inside)",
            DEFAULTS.border_rows,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "MaxStandoff",
            GROUP,
            "Planks are cut where a ruling stands off the surface more than this (0: %g times the median of the "
            "planks' largest standoffs, which cuts the ends running near an asymptotic direction)"
            % panels.STANDOFF_FACTOR,
            DEFAULTS.max_standoff,
        )
        add_property(obj, "App::PropertyInteger", "Panels", RESULT, "Number of panels", read_only=True)
        add_property(
            obj,
            "App::PropertyLength",
            "StandoffBound",
            RESULT,
            "The standoff bound applied (MaxStandoff, or the automatic one)",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyInteger",
            "RulingsOffSurface",
            RESULT,
            "Rulings cut away because they stood off the surface more than the standoff bound",
            read_only=True,
        )
        add_property(
            obj, "App::PropertyInteger", "BorderPlanks", RESULT, "Planks of the border rows among them", read_only=True
        )
        add_property(
            obj,
            "App::PropertyInteger",
            "BorderPlanksLeftOut",
            RESULT,
            "Border-row planks left out: they would stand off the surface more than the rows inside",
            read_only=True,
        )
        add_property(obj, "App::PropertyStringList", "PanelIDs", RESULT, "Panel IDs, face by face", read_only=True)
        for name, doc in (
            ("MaxGap", "Largest gap between neighbouring panels"),
            ("MaxOverlap", "Largest overlap between neighbouring panels"),
            ("MaxDeviation", "Largest offset of a panel from the surface"),
            ("MeanDeviation", "Mean offset of the panels from the surface"),
        ):
            add_property(obj, "App::PropertyLength", name, RESULT, doc, read_only=True)
        add_property(obj, "App::PropertyVector", "MaxGapAt", RESULT, "Where the largest gap is", read_only=True)
        add_property(
            obj,
            "App::PropertyFloatList",
            "PanelDeviation",
            RESULT,
            "Largest offset from the surface, panel by panel (mm)",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "Coverage",
            RESULT,
            "Part of the surface the planks cover (their developments' area less the overlaps, over the surface's)",
            read_only=True,
        )
        add_property(obj, "App::PropertyArea", "GapArea", RESULT, "Total area of the gaps", read_only=True)
        add_property(obj, "App::PropertyArea", "OverlapArea", RESULT, "Total area of the overlaps", read_only=True)
        add_property(
            obj,
            "App::PropertyInteger",
            "Splits",
            RESULT,
            "Rulings left out where a panel was split (near-tangent rulings)",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyVectorList",
            "SplitPoints",
            RESULT,
            "Where the rulings left out are (on the pattern curves)",
            read_only=True,
        )
        add_property(obj, "App::PropertyStringList", "PairIDs", RESULT, "Neighbouring panel pairs", read_only=True)
        for name, doc in (
            ("PairMaxGap", "Largest gap, per pair (mm)"),
            ("PairMaxOverlap", "Largest overlap, per pair (mm)"),
            ("PairOverlapArea", "Overlap area, per pair (mm^2)"),
        ):
            add_property(obj, "App::PropertyFloatList", name, RESULT, doc, read_only=True)
        add_property(
            obj,
            "App::PropertyFloat",
            "MaxTwist",
            RESULT,
            "Largest non-planarity of a quad between rulings (relative; 0 for developable strips)",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "LengthError",
            RESULT,
            "Largest relative length change of an edge in the developments",
            read_only=True,
        )

    def execute(self, obj):
        import Part

        pat = obj.Pattern
        kinds.require(pat, kinds.PATTERN, "Panels: link a GeodesicPattern object in the Pattern property")
        face = linked_surface(pat.Face)
        # the binormal method follows the pattern's own curves; the tangent-developable method
        # needs the pattern at half its width, made here from the pattern's specification
        follow = pat.Proxy.in_memory(pat, "result") if obj.Method == "binormal" else None
        meshing, width = mesh_settings(pat), pat.Width.Value
        settings = dict(spec=panels_spec(obj), pattern=follow, pattern_spec=pattern_spec(pat))

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            mesh = follow.mesh if follow is not None else self.mesh_at(face, meshing, progress)
            return panels.panels_on_face(face, width, mesh=mesh, progress=progress, **settings)

        res = computed("Panels (%s)" % obj.Method, compute)
        self.result = res
        obj.Shape = Part.Compound(res.faces)
        obj.Panels = len(res.faces)
        obj.BorderPlanks = res.border.added if res.border else 0
        obj.BorderPlanksLeftOut = res.border.left_out if res.border else 0
        obj.PanelIDs = res.ids
        cut = res.standoff
        obj.StandoffBound, obj.RulingsOffSurface = cut.bound, cut.rulings
        if cut.rulings:
            App.Console.PrintWarning(
                "%s: %d rulings of %d plank%s stood off the surface by more than %.0f mm (up to %.0f mm) and were cut "
                "away%s: raise MaxStandoff to keep them, or choose another pattern method or source\n"
                % (
                    obj.Label,
                    cut.rulings,
                    cut.planks,
                    "" if cut.planks == 1 else "s",
                    cut.bound,
                    cut.largest,
                    ""
                    if obj.MaxStandoff.Value
                    else " (the bound is %g times the planks' median)" % panels.STANDOFF_FACTOR,
                )
            )
        obj.MaxGap, obj.MaxOverlap = res.max_gap, res.max_overlap
        obj.MaxGapAt = App.Vector(*res.max_gap_where) if res.max_gap_where else App.Vector()
        obj.GapArea, obj.OverlapArea = res.gap_area, res.overlap_area
        obj.MaxDeviation, obj.MeanDeviation = res.max_deviation, res.mean_deviation
        obj.PanelDeviation = [d.max for d in res.deviation]
        obj.Splits = len(res.splits)
        obj.SplitPoints = [App.Vector(*p) for p in res.splits]
        obj.PairIDs = ["%s-%s" % (a, b) for a, b in res.pair_ids]
        obj.PairMaxGap = [g.max_gap for g in res.gaps]
        obj.PairMaxOverlap = [g.max_overlap for g in res.gaps]
        obj.PairOverlapArea = [g.overlap_area for g in res.gaps]
        obj.MaxTwist = res.max_twist
        obj.LengthError = res.length_error
        obj.Coverage = coverage = res.coverage
        if coverage < COVERAGE_WARNING:
            why = (
                "; %d rulings were left out where they turned within %.0f deg of the curves (SplitPoints): lower "
                "MinRulingAngle, or choose another pattern method or source"
                % (len(res.splits), obj.MinRulingAngle.Value)
                if res.splits
                else ": widen the pattern's reach (its source, method or width)"
            )
            App.Console.PrintWarning(
                "%s: the planks cover %.0f %% of the surface (the pattern's curves %.0f %%)%s\n"
                % (obj.Label, 100 * coverage, 100 * pat.Coverage, why)
            )

    def panels_mesh(self, obj):
        """The tessellation the panels were computed on (the pattern's face and mesh settings)."""
        pat = obj.Pattern
        return self.face_mesh(linked_surface(pat.Face), pat)

    def panels_result(self, obj):
        """The last computed PanelsResult."""
        return self.in_memory(obj, "result")


def panels_spec(obj):
    """The PanelsSpec a Panels object's properties say (the one place they are read)."""
    return panels.PanelsSpec(
        method=obj.Method,
        panel_width=obj.PanelWidth.Value or None,
        min_ruling_angle=obj.MinRulingAngle.Value,
        tolerance=obj.FitTolerance.Value,
        trim=obj.TrimToBoundary,
        border_rows=obj.BorderRows,
        max_standoff=obj.MaxStandoff.Value,
    )


class FlatPanelsFeature(Feature):
    TYPE = kinds.FLAT_PANELS
    RESULTS_IN_MEMORY = "laid_out"

    def flat_result(self, obj):
        """The PanelsResult whose developments it laid out (its ids and flats in layout order): what
        the nesting, the drawings and the exports read, one link away."""
        return self.in_memory(obj, "laid_out")

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Source", GROUP, "The Panels object to unroll")
        add_property(
            obj,
            "App::PropertyLength",
            "Spacing",
            GROUP,
            "Space between the flat panels (0: a quarter of the widest)",
            0.0,
        )
        add_property(obj, "App::PropertyInteger", "Panels", RESULT, "Number of flat panels", read_only=True)
        add_property(obj, "App::PropertyStringList", "PanelIDs", RESULT, "Panel IDs, in layout order", read_only=True)
        add_property(
            obj, "App::PropertyVectorList", "LabelPositions", RESULT, "Where each panel's ID goes", read_only=True
        )
        add_property(obj, "App::PropertyLength", "TotalLength", RESULT, "Sum of the panels' lengths", read_only=True)
        add_property(obj, "App::PropertyArea", "FlatArea", RESULT, "Area of the flat panels", read_only=True)
        add_property(
            obj,
            "App::PropertyFloat",
            "LengthError",
            RESULT,
            "Largest relative length change of an edge against the 3D panel",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "Straightness",
            RESULT,
            "Largest distance of a centreline from its chord, relative to its length",
            read_only=True,
        )

    def execute(self, obj):
        import Part

        src = obj.Source
        kinds.require(src, kinds.PANELS, "FlatPanels: link a Panels object in the Source property")
        res = src.Proxy.panels_result(src)
        widest = max((f.max_width for f in res.flats), default=0.0)
        spacing = obj.Spacing.Value or 0.25 * widest
        outlines, centres, rulings, labels, texts = panels.flat_layout(res.flats, res.ids, spacing)
        obj.Shape = Part.Compound(outlines + centres + rulings + texts)
        obj.Panels = len(outlines)
        obj.PanelIDs = res.ids
        obj.LabelPositions = labels
        obj.TotalLength = sum(f.length for f in res.flats)
        obj.FlatArea = sum(Part.Face(w).Area for w in outlines)
        obj.LengthError = res.length_error
        obj.Straightness = res.straightness
        self.laid_out = res
