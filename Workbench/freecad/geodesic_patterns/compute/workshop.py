"""The workshop's files: DXF (lines, arcs and polylines only, on layers CUT, MARK and TEXT, written
with ezdxf; every board and piece named), the CSV schedule, and the names of the files a set
writes (refused when they exist, unless asked to replace them).

Headless:
    from freecad.geodesic_patterns.compute import workshop
    workshop.write_dxf("out/panels.dxf", boards)             # or per_board=True: one file a board
    workshop.write_schedule_csv("out/schedule.csv", workshop.schedule_rows(...))
"""

import csv
import os
from dataclasses import dataclass

import numpy as np

from .nesting import joints_of, joints_text, material_yield
from .outlines import OUTLINE_TOLERANCE, flat_outline, polygon_area

LAYERS = {"CUT": 1, "MARK": 5, "TEXT": 3}  # AutoCAD colour indices: red, blue, green


def end_cut_text(setback):
    """The text at a plank's end cut: how far it is set back across the plank (mm)."""
    return "end cut %.0f" % setback


def joint_text(piece):
    """The text at a piece's joint end: where along its plank it starts."""
    return "joint %s at %.0f" % (piece.plank, piece.x0 - piece.plank_start)


def board_name(index):
    """The name of the board of index ``index`` (0: the first) in every output: B01, B02, ..."""
    return "B%02d" % (index + 1)


def board_text(board, material=""):
    """What a board's label says: its name, material, size, yield and the pieces on it."""
    size = "%.0f x %.0f mm" % (board.length, board.width)
    used = "yield %.1f %%" % (100.0 * board.used_area / (board.length * board.width))
    pieces = "pieces " + " ".join(p.label for p in board.pieces)
    return "  ".join(t for t in (board_name(board.index), material, size, used, pieces) if t)


def dxf_paths(path, boards, per_board=False):
    """The files write_dxf writes for ``boards``."""
    if per_board:
        stem = os.path.splitext(path)[0]
        return ["%s_board%d.dxf" % (stem, b.index + 1) for b in boards]
    return [path]


def page_files(n, folder, stem="sheets"):
    """The files gui/sheets.export_pages writes for ``n`` pages: one SVG a page, and one PDF (one
    a page without pdfunite)."""
    import shutil

    svgs = [os.path.join(folder, "%s_%d.svg" % (stem, i + 1)) for i in range(n)]
    if shutil.which("pdfunite") or n == 1:
        return svgs + [os.path.join(folder, stem + ".pdf")]
    return svgs + [os.path.join(folder, "%s_%d.pdf" % (stem, i + 1)) for i in range(n)]


def refuse_overwrite(paths, overwrite):
    """FileExistsError naming the files of ``paths`` that exist, unless ``overwrite``; nothing is
    written before this check."""
    there = [p for p in paths if os.path.exists(p)]
    if there and not overwrite:
        raise FileExistsError(
            "%d file(s) exist already: %s; pass overwrite=True to replace them, or choose another folder"
            % (len(there), ", ".join(there))
        )


def new_dxf():
    """An empty DXF document in mm with the layers CUT, MARK and TEXT."""
    import ezdxf

    d = ezdxf.new("R2010", setup=True)
    d.units = ezdxf.units.MM
    for name, colour in LAYERS.items():
        d.layers.add(name, color=colour)
    return d


def write_dxf(path, boards, per_board=False, text_height=None, material="", overwrite=False):
    """DXF for cutting: per piece its outline (closed LWPOLYLINE) on CUT, its centreline
    (LWPOLYLINE) and ruling marks (LINE) on MARK, its label (TEXT) on TEXT, and each board's
    outline on MARK with its label below it on TEXT (board_text: name, ``material``, size, yield,
    its pieces); boards side by side in Y. ``per_board``: one file per board, named path's
    stem + "_board<N>" + ".dxf". Existing files are refused unless ``overwrite``. Returns the
    paths written."""
    paths = dxf_paths(path, boards, per_board)
    refuse_overwrite(paths, overwrite)

    def draw(msp, b, dy):
        msp.add_lwpolyline(
            [(0, dy), (b.length, dy), (b.length, dy + b.width), (0, dy + b.width)],
            close=True,
            dxfattribs={"layer": "MARK"},
        )
        for p in b.pieces:
            off = np.array([0.0, dy])
            msp.add_lwpolyline([tuple(q + off) for q in p.placed(p.outline)], close=True, dxfattribs={"layer": "CUT"})
            if p.centre:
                pts = [p.placed(p.centre[0][0]) + off] + [p.placed(s[1]) + off for s in p.centre]
                msp.add_lwpolyline([tuple(q) for q in pts], dxfattribs={"layer": "MARK"})
            for a, c in p.marks:
                msp.add_line(tuple(p.placed(a) + off), tuple(p.placed(c) + off), dxfattribs={"layer": "MARK"})
            h = text_height or 0.3 * p.width
            at = p.placed(p.outline.min(axis=0)) + off + [0.05 * p.length, 0.35 * p.width]
            msp.add_text(p.label, dxfattribs={"layer": "TEXT", "height": h, "insert": tuple(at)})
            for cut, at_x in ((p.start_cut, 0.02), (p.end_cut, 0.75)):  # a plank's end cut: its set-back
                if cut is not None:
                    at = p.placed(p.outline.min(axis=0) + [at_x * p.length, 0.65 * p.width]) + off
                    msp.add_text(
                        end_cut_text(cut), dxfattribs={"layer": "TEXT", "height": 0.5 * h, "insert": tuple(at)}
                    )
            if p.x0 > p.plank_start + 1e-9:  # a joint: where along its plank this piece starts
                at = p.placed(p.outline.min(axis=0)) + off + [0.05 * p.length, 0.1 * p.width]
                msp.add_text(joint_text(p), dxfattribs={"layer": "TEXT", "height": 0.5 * h, "insert": tuple(at)})
        h = text_height or 0.05 * b.width
        msp.add_text(board_text(b, material), dxfattribs={"layer": "TEXT", "height": h, "insert": (0.0, dy - 1.5 * h)})

    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    if per_board:
        for b, p in zip(boards, paths):
            d = new_dxf()
            draw(d.modelspace(), b, 0.0)
            d.saveas(p)
    else:
        d = new_dxf()
        dy = 0.0
        for b in boards:
            draw(d.modelspace(), b, dy)
            dy += b.width * 1.2
        d.saveas(path)
    return paths


@dataclass(frozen=True)
class Workshop:
    """What every workshop output (DXF, schedule, drawings) says of the planks besides their
    shapes: the material and thickness (from an admissibility check, or a text of the user's),
    each plank's utilisation (None: not checked) and the nested boards (empty: not nested)."""

    material: str = ""
    thickness: float = 0.0  # mm; 0: not known
    utilisation: tuple = None
    boards: tuple = ()

    @property
    def pieces(self):
        return [p for b in self.boards for p in b.pieces] if self.boards else None

    @property
    def material_text(self):
        """ "Timber 24 mm", or the material alone when the thickness is not known."""
        if self.material and self.thickness:
            return "%s %.0f mm" % (self.material, self.thickness)
        return self.material

    @property
    def board_yield(self):
        return material_yield(self.boards) if self.boards else None

    def schedule_rows(self, ids, flats):
        return schedule_rows(ids, flats, self.pieces, self.material, self.utilisation, self.thickness)


SCHEDULE_HEADER = [
    "Panel",
    "Length mm",
    "Min width mm",
    "Max width mm",
    "Area m2",
    "Material",
    "Thickness mm",
    "Utilisation",
    "Pieces",
    "Boards",
    "Joints mm",
]


def schedule_rows(ids, flats, pieces=None, material="", utilisation=None, thickness=None):
    """One row per panel: ID, length, smallest and largest width, area, material, thickness,
    utilisation, its pieces, the boards they are on (by board_name) and its joints (mm from its
    start, as joints_of gives them)."""
    rows = []
    joints = dict(joints_of(pieces or [], ids))
    for i, (pid, f) in enumerate(zip(ids, flats)):
        outline = flat_outline(f, OUTLINE_TOLERANCE)
        mine = [p for p in (pieces or []) if p.plank == pid]
        rows.append(
            [
                pid,
                "%.1f" % f.length,
                "%.1f" % f.min_width,
                "%.1f" % f.max_width,
                "%.4f" % (polygon_area(outline) / 1e6),
                material,
                "%.1f" % thickness if thickness else "",
                "%.3f" % utilisation[i] if utilisation is not None else "",
                str(len(mine)),
                " ".join(board_name(b) for b in sorted({p.board for p in mine})),
                joints_text(joints[pid]),
            ]
        )
    return rows


def write_schedule_csv(path, rows, overwrite=False):
    """The schedule as CSV (header first); an existing file is refused unless ``overwrite``."""
    refuse_overwrite([path], overwrite)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(SCHEDULE_HEADER)
        w.writerows(rows)
    return path
