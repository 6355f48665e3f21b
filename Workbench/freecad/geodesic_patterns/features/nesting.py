"""The parametric Nesting object: the flat planks cut into stock-length pieces and placed onto
boards or sheets (first-fit decreasing on shelves), with the material yield."""

import FreeCAD as App

from ..compute import export
from .base import Feature, add_property, length_argument, saved_view_providers

GROUP = "Nesting"
RESULT = "Result"


class NestingFeature(Feature):
    TYPE = "GeodesicPatterns::Nesting"
    RESULTS_IN_MEMORY = "boards"

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Source", GROUP, "The FlatPanels object to nest")
        add_property(obj, "App::PropertyLength", "BoardLength", GROUP, "Length of a stock board or sheet", 6000.0)
        add_property(obj, "App::PropertyLength", "BoardWidth", GROUP, "Width of a stock board or sheet", 2000.0)
        add_property(obj, "App::PropertyLength", "Kerf", GROUP, "Space between pieces and from the edges", 5.0)
        add_property(
            obj,
            "App::PropertyLength",
            "StockLength",
            GROUP,
            "Longest piece a plank is cut into (0: the board length less two kerfs)",
            0.0,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "JointStagger",
            GROUP,
            "Least distance along a plank between its joints and its neighbours' (0: joints where they fall)",
            0.0,  # (documents saved before it keep their pieces; new objects get create_nesting's default)
        )
        add_property(obj, "App::PropertyInteger", "Boards", RESULT, "Boards used", read_only=True)
        add_property(
            obj,
            "App::PropertyStringList",
            "Joints",
            RESULT,
            "Each plank's joints: mm along the plank from its start",
            read_only=True,
        )
        add_property(obj, "App::PropertyInteger", "Pieces", RESULT, "Pieces cut", read_only=True)
        add_property(
            obj, "App::PropertyFloat", "Yield", RESULT, "Area of the pieces / area of the boards used", read_only=True
        )
        add_property(
            obj, "App::PropertyStringList", "PieceLabels", RESULT, "Piece labels, board by board", read_only=True
        )

    def execute(self, obj):
        import Part

        src = obj.Source
        if src is None or not hasattr(src, "LabelPositions"):
            raise ValueError("Nesting: link a FlatPanels object in the Source property")
        res = src.Source.Proxy.panels_result(src.Source)
        kerf = obj.Kerf.Value
        stock = obj.StockLength.Value or obj.BoardLength.Value - 2 * kerf
        joints = None
        if obj.JointStagger.Value > 0:
            joints = export.staggered_joints(res.flats, res.panels, res.pairs, stock, obj.JointStagger.Value, res.ids)
        pieces = export.plank_pieces(res.flats, res.ids, stock, joints=joints)
        boards = export.nest(pieces, obj.BoardLength.Value, obj.BoardWidth.Value, kerf)
        self.boards = boards
        # boards side by side in Y, below the flat panels (negative Y)
        shapes = []
        for b in boards:
            dy = -(b.index + 1) * b.width * 1.2
            V = App.Vector
            shapes.append(
                Part.makePolygon(
                    [V(0, dy, 0), V(b.length, dy, 0), V(b.length, dy + b.width, 0), V(0, dy + b.width, 0), V(0, dy, 0)]
                )
            )
            for p in b.pieces:
                pts = [V(float(x), float(y) + dy, 0) for x, y in p.placed(p.outline)]
                shapes.append(Part.makePolygon(pts + [pts[0]]))
        obj.Shape = Part.Compound(shapes)
        obj.Boards = len(boards)
        obj.Pieces = len(pieces)
        obj.Yield = export.material_yield(boards)
        obj.PieceLabels = [p.label for b in boards for p in b.pieces]
        obj.Joints = [
            "%s: %s" % (pid, " ".join("%.0f" % x for x in xs)) for pid, xs in export.joints_of(pieces, res.ids)
        ]

    def nested_boards(self, obj):
        """The boards of the last recompute."""
        return self.in_memory(obj, "boards")


def create_nesting(
    flat_obj,
    board_length=6000.0,
    board_width=2000.0,
    kerf=5.0,
    stock_length=0.0,
    joint_stagger=1000.0,
    doc=None,
    name="Nesting",
):
    """See api.make_nesting."""
    if flat_obj is None or not hasattr(flat_obj, "LabelPositions"):
        raise ValueError("flat panels must be a FlatPanels object")
    checked_boardlength = length_argument(board_length, "board_length")
    checked_boardwidth = length_argument(board_width, "board_width")
    checked_kerf = length_argument(kerf, "kerf", "no kerf")
    checked_stocklength = length_argument(stock_length or 0.0, "stock_length", "the board length less two kerfs")
    checked_stagger = length_argument(joint_stagger or 0.0, "joint_stagger", "joints where they fall")
    obj = (doc or flat_obj.Document).addObject("Part::FeaturePython", name)
    NestingFeature(obj)
    obj.Source = flat_obj
    obj.BoardLength = checked_boardlength
    obj.BoardWidth = checked_boardwidth
    obj.Kerf = checked_kerf
    obj.StockLength = checked_stocklength
    obj.JointStagger = checked_stagger
    return obj


__getattr__ = saved_view_providers(__name__, ("ViewProviderNesting",))
