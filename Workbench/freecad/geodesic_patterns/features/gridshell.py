"""The parametric GridshellLaths object: the laths of a geodesic web for a timber gridshell, flat,
with their nodes marked (compute/gridshell.py), laid out side by side in the XY plane."""

import FreeCAD as App

from ..compute import gridshell
from .base import Feature, add_property, length_argument, saved_view_providers

GROUP = "Laths"
RESULT = "Result"


class GridshellLathsFeature(Feature):
    TYPE = "GeodesicPatterns::GridshellLaths"
    RESULTS_IN_MEMORY = "shell"

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Source", GROUP, "The GeodesicWeb object whose curves the laths follow")
        add_property(obj, "App::PropertyLength", "LathWidth", GROUP, "Width of a lath", 60.0)
        add_property(obj, "App::PropertyInteger", "Laths", RESULT, "Number of laths", read_only=True)
        add_property(obj, "App::PropertyStringList", "LathIDs", RESULT, "Lath IDs, family by family", read_only=True)
        add_property(obj, "App::PropertyInteger", "Nodes", RESULT, "Number of nodes", read_only=True)
        add_property(obj, "App::PropertyLength", "TotalLength", RESULT, "Sum of the laths' lengths", read_only=True)
        add_property(obj, "App::PropertyLength", "LongestLath", RESULT, "Length of the longest lath", read_only=True)
        add_property(
            obj,
            "App::PropertyLength",
            "MaxBow",
            RESULT,
            "Largest bow of a lath's development: the lateral bending it needs (0 along a geodesic)",
            read_only=True,
        )

    def execute(self, obj):
        import Part

        web = obj.Source
        if web is None or not hasattr(web, "Families"):
            raise ValueError("GridshellLaths: link a GeodesicWeb object in the Source property")
        shell = gridshell.gridshell(web.Proxy.web_result(web), obj.LathWidth.Value)
        self.shell = shell
        V = App.Vector
        w = shell.lath_width
        shapes, y = [], 0.0
        for lath in shell.laths:  # one above the other, along +X from x = 0
            pts = [V(float(a), float(b) + y + 0.5 * w, 0) for a, b in gridshell.lath_outline(lath, w)]
            shapes.append(Part.makePolygon(pts + [pts[0]]))
            for n in lath.nodes:
                shapes.append(Part.LineSegment(V(n.s, y, 0), V(n.s, y + w, 0)).toShape())
            y += 3.0 * w
        obj.Shape = Part.Compound(shapes)
        obj.Laths = len(shell.laths)
        obj.LathIDs = [lath.id for lath in shell.laths]
        obj.Nodes = len(shell.nodes)
        obj.TotalLength = shell.total_length
        obj.LongestLath = max(lath.length for lath in shell.laths)
        obj.MaxBow = shell.max_bow

    def gridshell(self, obj):
        """The compute.gridshell.Gridshell of the last recompute."""
        return self.in_memory(obj, "shell")


def create_gridshell_laths(web, lath_width=60.0, doc=None, name="GridshellLaths"):
    """See api.make_gridshell_laths."""
    if web is None or not hasattr(web, "Families"):
        raise ValueError("the laths need a GeodesicWeb object")
    checked = length_argument(lath_width, "lath_width")
    obj = (doc or web.Document).addObject("Part::FeaturePython", name)
    GridshellLathsFeature(obj)
    obj.Source = web
    obj.LathWidth = checked
    return obj


__getattr__ = saved_view_providers(__name__, ())
