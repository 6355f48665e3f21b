"""The parametric Nesting object: the flat planks cut into stock-length pieces and placed onto
boards or sheets (first-fit decreasing on shelves), with the material yield."""

import FreeCAD as App

from ..compute.nesting import (
    NESTING_DEFAULTS,
    NestingSpec,
    StockBoard,
    board_choices,
    joints_of,
    joints_text,
    load_boards,
    nest_planks,
)
from . import kinds
from .base import Feature, add_enum, add_property
from .progress import computed

GROUP = "Nesting"
# the properties' defaults: NestingSpec's
DEFAULTS = NESTING_DEFAULTS
RESULT = "Result"


class NestingFeature(Feature):
    TYPE = kinds.NESTING
    RESULTS_IN_MEMORY = "result"

    @staticmethod
    def setup(obj):
        saved_before_catalogue = "BoardLength" in obj.PropertiesList and "Board" not in obj.PropertiesList
        add_property(obj, "App::PropertyLink", "Source", GROUP, "The FlatPanels object to nest")
        add_property(
            obj,
            "App::PropertyFile",
            "BoardsFile",
            GROUP,
            "Optional: a board catalogue of your own (JSON, the format of Resources/stock/boards.json)",
        )
        add_enum(
            obj,
            "Board",
            GROUP,
            "The stock board: auto (the catalogue's board with the best yield), custom (BoardLength x BoardWidth), "
            "or one of the catalogue",
            board_choices(obj.BoardsFile or None),
        )
        add_property(
            obj,
            "App::PropertyBool",
            "NestOnOutlines",
            GROUP,
            "Pieces slide along their outlines and turn end for end (else they stand at their bounding boxes)",
            DEFAULTS.outlines,
        )
        if saved_before_catalogue:  # a document saved before the catalogue keeps its boards and its nesting
            obj.Board = "custom"
            obj.NestOnOutlines = False
        add_property(
            obj,
            "App::PropertyLength",
            "BoardLength",
            GROUP,
            "Length of a stock board or sheet (Board = custom)",
            DEFAULTS.board_length,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "BoardWidth",
            GROUP,
            "Width of a stock board or sheet (Board = custom)",
            DEFAULTS.board_width,
        )
        add_property(
            obj, "App::PropertyLength", "Kerf", GROUP, "Space between pieces and from the edges", DEFAULTS.kerf
        )
        add_property(
            obj,
            "App::PropertyLength",
            "StockLength",
            GROUP,
            "Longest piece a plank is cut into (0: the board length less two kerfs)",
            DEFAULTS.stock_length,
        )
        add_property(
            obj,
            "App::PropertyLength",
            "JointStagger",
            GROUP,
            "Least distance along a plank between its joints and its neighbours' (0: joints where they fall)",
            0.0,  # (documents saved before it keep their pieces; new objects get DEFAULTS.joint_stagger)
        )
        add_property(obj, "App::PropertyInteger", "Boards", RESULT, "Boards used", read_only=True)
        add_property(
            obj, "App::PropertyString", "BoardUsed", RESULT, "The board the planks are cut from", read_only=True
        )
        add_property(
            obj,
            "App::PropertyInteger",
            "BoardsLowerBound",
            RESULT,
            "The fewest boards the pieces' area allows",
            read_only=True,
        )
        add_property(
            obj,
            "App::PropertyFloat",
            "MaxYield",
            RESULT,
            "The yield on BoardsLowerBound boards: no nesting can do better",
            read_only=True,
        )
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
        kinds.require(src, kinds.FLAT_PANELS, "Nesting: link a FlatPanels object in the Source property")
        res = src.Proxy.flat_result(src)
        spec = nesting_spec(obj)
        if spec.board == "custom":
            choices = [StockBoard("custom", spec.board_length, spec.board_width)]
        else:
            catalogue = load_boards(obj.BoardsFile or None)
            if spec.board != "auto" and spec.board not in catalogue:
                raise ValueError(
                    "Nesting: board %r is not in the catalogue any more: choose another Board" % spec.board
                )
            choices = list(catalogue.values()) if spec.board == "auto" else [catalogue[spec.board]]

        def compute(progress):  # off the main thread under the GUI: no document objects in here
            return nest_planks(
                res.flats,
                res.ids,
                choices,
                spec.kerf,
                spec.stock_length,
                spec.joint_stagger,
                res.panels,
                res.pairs,
                spec.outlines,
                progress,
            )

        result = computed("Nesting", compute)
        self.result = result  # the NestingResult: the board, the pieces, the boards
        pieces, boards = result.pieces, result.boards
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
        obj.Yield = result.material_yield
        obj.BoardUsed = "%s (%.0f x %.0f mm)" % (result.board.name, result.board.length, result.board.width)
        obj.BoardsLowerBound = result.lower_bound
        obj.MaxYield = result.max_yield
        obj.PieceLabels = [p.label for b in boards for p in b.pieces]
        obj.Joints = ["%s: %s" % (pid, joints_text(xs)) for pid, xs in joints_of(pieces, res.ids)]

    def nested_boards(self, obj):
        """The boards of the last recompute."""
        return list(self.in_memory(obj, "result").boards)


def nesting_spec(obj):
    """The NestingSpec a Nesting object's properties say (the one place they are read)."""
    return NestingSpec(
        board=obj.Board,
        board_length=obj.BoardLength.Value,
        board_width=obj.BoardWidth.Value,
        kerf=obj.Kerf.Value,
        stock_length=obj.StockLength.Value,
        joint_stagger=obj.JointStagger.Value,
        outlines=obj.NestOnOutlines,
    )
