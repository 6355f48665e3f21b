"""The parametric GridshellLaths object: the laths of a geodesic web for a timber gridshell, flat,
with their nodes marked (compute/gridshell.py), laid out side by side in the XY plane."""

import FreeCAD as App

from ..compute import gridshell
from . import kinds
from .base import Feature, add_property

GROUP = "Laths"
RESULT = "Result"


def lath_shape(lath, width):
    """A flat gridshell lath as it is drawn: its outline (a strip of its length by ``width``, from
    the origin along +X) and a line across it at each node. Returns (shape, length, width)."""
    import Part

    V = App.Vector
    pts = [V(0, 0, 0), V(lath.length, 0, 0), V(lath.length, width, 0), V(0, width, 0)]
    edges = [Part.makePolygon(pts + [pts[0]])]
    edges += [Part.LineSegment(V(nd.s, 0, 0), V(nd.s, width, 0)).toShape() for nd in lath.nodes]
    return Part.Compound(edges), lath.length, width


class GridshellLathsFeature(Feature):
    TYPE = kinds.GRIDSHELL_LATHS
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
        add_property(
            obj,
            "App::PropertyInteger",
            "BorderNodes",
            RESULT,
            "Nodes of the web left out: a curve through them is a sliver at the border, too short for a lath",
            read_only=True,
        )

    def execute(self, obj):
        import Part

        web = obj.Source
        kinds.require(web, kinds.WEB, "GridshellLaths: link a GeodesicWeb object in the Source property")
        shell = gridshell.gridshell(web.Proxy.web_result(web), obj.LathWidth.Value)
        self.shell = shell
        shapes = []
        for k, lath in enumerate(shell.laths):  # one above the other, along +X from x = 0
            shape = lath_shape(lath, shell.lath_width)[0]
            shape.translate(App.Vector(0, 3.0 * k * shell.lath_width, 0))
            shapes.append(shape)
        obj.Shape = Part.Compound(shapes)
        obj.Laths = len(shell.laths)
        obj.LathIDs = [lath.id for lath in shell.laths]
        obj.Nodes = len(shell.nodes)
        obj.TotalLength = shell.total_length
        obj.LongestLath = max(lath.length for lath in shell.laths)
        obj.MaxBow = shell.max_bow
        obj.BorderNodes = shell.border_nodes
        if shell.border_nodes:
            App.Console.PrintMessage(
                "%s: %d of the web's %d nodes lie on slivers of curves at the border (no lath there) and are "
                "left out\n" % (obj.Label, shell.border_nodes, shell.border_nodes + len(shell.nodes))
            )

    def gridshell(self, obj):
        """The compute.gridshell.Gridshell of the last recompute."""
        return self.in_memory(obj, "shell")
