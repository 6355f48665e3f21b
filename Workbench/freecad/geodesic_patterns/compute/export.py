"""What the workshop cuts from: planks split into pieces of stock length, nested onto boards or
sheets (first-fit decreasing on shelves), DXF files (lines, arcs and polylines only, on layers
CUT, MARK and TEXT) written with ezdxf, and a CSV schedule.

Headless:
    from freecad.geodesic_patterns import export
    pieces = export.plank_pieces(flats, ids, max_length=6000)
    boards = export.nest(pieces, board_length=6000, board_width=2000, kerf=5)
    export.write_dxf("out/panels.dxf", boards)             # or per_board=True: one file a board
    export.write_schedule_csv("out/schedule.csv", schedule_rows(...))
"""

import csv
import math
import os
from dataclasses import dataclass

import numpy as np

LAYERS = {"CUT": 1, "MARK": 5, "TEXT": 3}  # AutoCAD colour indices: red, blue, green
MIN_PIECE_AREA = 1.0  # mm^2: smaller pieces are not cut


class Piece:
    """A piece of a flat plank: its outline (N x 2, closed implicitly), centreline and ruling
    marks clipped to it, its label, its own length along the plank and its area."""

    def __init__(self, label, outline, centre, marks, x0):
        self.label = label
        self.outline = outline
        self.centre = centre
        self.marks = marks
        self.x0 = x0  # where it starts along its plank
        lo, hi = outline.min(axis=0), outline.max(axis=0)
        self.length, self.width = float(hi[0] - lo[0]), float(hi[1] - lo[1])
        self.area = polygon_area(outline)
        self.board = -1
        self.offset = np.zeros(2)  # placement: translation on its board

    def placed(self, pts):
        return np.asarray(pts) + self.offset


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _clip(poly, x, keep_above):
    """Sutherland-Hodgman against the half-plane X >= x (or X <= x)."""
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        ina = a[0] >= x if keep_above else a[0] <= x
        inb = b[0] >= x if keep_above else b[0] <= x
        if ina:
            out.append(a)
        if ina != inb:
            t = (x - a[0]) / (b[0] - a[0])
            out.append(a + t * (b - a))
    return np.asarray(out)


def _clip_segment(a, b, x0, x1):
    """The part of segment a-b with x0 <= X <= x1, or None."""
    (ax, _), (bx, _) = a, b
    if max(ax, bx) < x0 or min(ax, bx) > x1:
        return None
    ts = [0.0, 1.0]
    if bx != ax:
        for x in (x0, x1):
            t = (x - ax) / (bx - ax)
            if 0 < t < 1:
                ts.append(t)
    ts = sorted(ts)
    pts = [a + t * (b - a) for t in ts]
    inside = [p for p in pts if x0 - 1e-9 <= p[0] <= x1 + 1e-9]
    return (inside[0], inside[-1]) if len(inside) >= 2 else None


def flat_outline(flat):
    """The closed outline of a flat plank (a geopat.FlatPanel): its left edge, then its right edge
    backwards (N x 2)."""
    return np.vstack([flat.left, flat.right[::-1]])


def plank_pieces(flats, ids, max_length, equal=False):
    """Every flat plank (geopat.FlatPanel, centreline along +X from the origin) cut square to
    its centreline into the fewest pieces no longer than ``max_length``: full stock lengths and
    the rest (or, with ``equal``, pieces of equal length), labelled ID-1, ID-2, ..."""
    if not max_length > 0:
        raise ValueError("the stock length must be positive (got %r)" % (max_length,))
    pieces = []
    for f, pid in zip(flats, ids):
        outline = flat_outline(f)
        centre = f.centre
        lo, hi = outline[:, 0].min(), outline[:, 0].max()
        n = max(1, int(math.ceil((hi - lo) / max_length - 1e-9)))
        cuts = (
            ([lo + k * max_length for k in range(n)] + [hi])
            if not equal
            else [lo + k * (hi - lo) / n for k in range(n + 1)]
        )
        for k in range(n):
            x0, x1 = cuts[k], cuts[k + 1]
            poly = _clip(_clip(outline, x0, True), x1, False)
            if len(poly) < 3 or polygon_area(poly) < MIN_PIECE_AREA:
                continue  # nothing there (a plank end trimmed to a point)
            cl = [s for s in (_clip_segment(centre[i], centre[i + 1], x0, x1) for i in range(len(centre) - 1)) if s]
            marks = [
                s for s in (_clip_segment(np.asarray(l), np.asarray(r), x0, x1) for l, r in zip(f.left, f.right)) if s
            ]
            label = pid if n == 1 else "%s-%d" % (pid, k + 1)
            pc = Piece(
                label,
                poly - [x0, 0.0],
                [(a - [x0, 0.0], b - [x0, 0.0]) for a, b in cl],
                [(a - [x0, 0.0], b - [x0, 0.0]) for a, b in marks],
                x0,
            )
            pieces.append(pc)
    return pieces


class Board:
    def __init__(self, index, length, width):
        self.index, self.length, self.width = index, length, width
        self.pieces = []
        self.shelves = []  # [y, height, used length]

    @property
    def used_area(self):
        return sum(p.area for p in self.pieces)


def nest(pieces, board_length=6000.0, board_width=2000.0, kerf=5.0):
    """First-fit decreasing on shelves: pieces by decreasing length, each onto the first shelf of
    the first board where it fits (a new shelf on that board, or a new board, otherwise). Every
    piece lies along its board's length, ``kerf`` apart and from the edges. Returns the boards."""
    if not (board_length > 0 and board_width > 0 and kerf >= 0):
        raise ValueError("the board length and width must be positive and the kerf not negative")
    boards = []
    for p in sorted(pieces, key=lambda q: (-q.length, -q.width)):
        if p.length + 2 * kerf > board_length + 1e-9 or p.width + 2 * kerf > board_width + 1e-9:
            raise ValueError(
                "piece %s (%.0f x %.0f mm) does not fit on a %.0f x %.0f mm board: use larger boards "
                "or a shorter stock length" % (p.label, p.length, p.width, board_length, board_width)
            )
        done = False
        for b in boards:
            for sh in b.shelves:
                if p.width <= sh[1] + 1e-9 and sh[2] + p.length + kerf <= board_length + 1e-9:
                    _place(p, b, sh, kerf)
                    done = True
                    break
            if done:
                break
            top = b.shelves[-1][0] + b.shelves[-1][1] + kerf if b.shelves else kerf
            if top + p.width + kerf <= board_width + 1e-9:
                sh = [top, p.width, kerf]
                b.shelves.append(sh)
                _place(p, b, sh, kerf)
                done = True
                break
        if not done:
            b = Board(len(boards), board_length, board_width)
            boards.append(b)
            sh = [kerf, p.width, kerf]
            b.shelves.append(sh)
            _place(p, b, sh, kerf)
    return boards


def _place(p, b, shelf, kerf):
    """Puts piece p at the free end of the shelf (x, y of its lower left corner)."""
    lo = p.outline.min(axis=0)
    p.offset = np.array([shelf[2], shelf[0]]) - lo
    p.board = b.index
    shelf[2] += p.length + kerf
    b.pieces.append(p)


def material_yield(boards):
    """Area of the pieces over the area of the boards used."""
    total = sum(b.length * b.width for b in boards)
    return sum(b.used_area for b in boards) / total if total else 0.0


def board_name(board):
    """A board's name in every output: B01, B02, ..."""
    return "B%02d" % (board.index + 1)


def board_text(board, material=""):
    """What a board's label says: its name, material, size, yield and the pieces on it."""
    size = "%.0f x %.0f mm" % (board.length, board.width)
    used = "yield %.1f %%" % (100.0 * board.used_area / (board.length * board.width))
    pieces = "pieces " + " ".join(p.label for p in board.pieces)
    return "  ".join(t for t in (board_name(board), material, size, used, pieces) if t)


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


def write_dxf(path, boards, per_board=False, text_height=None, material="", overwrite=False):
    """DXF for cutting: per piece its outline (closed LWPOLYLINE) on CUT, its centreline
    (LWPOLYLINE) and ruling marks (LINE) on MARK, its label (TEXT) on TEXT, and each board's
    outline on MARK with its label below it on TEXT (board_text: name, ``material``, size, yield,
    its pieces); boards side by side in Y. ``per_board``: one file per board, named path's
    stem + "_board<N>" + ".dxf". Existing files are refused unless ``overwrite``. Returns the
    paths written."""
    import ezdxf

    paths = dxf_paths(path, boards, per_board)
    refuse_overwrite(paths, overwrite)

    def new_doc():
        d = ezdxf.new("R2010", setup=True)
        d.units = ezdxf.units.MM
        for name, colour in LAYERS.items():
            d.layers.add(name, color=colour)
        return d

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
        h = text_height or 0.05 * b.width
        msp.add_text(board_text(b, material), dxfattribs={"layer": "TEXT", "height": h, "insert": (0.0, dy - 1.5 * h)})

    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    if per_board:
        for b, p in zip(boards, paths):
            d = new_doc()
            draw(d.modelspace(), b, 0.0)
            d.saveas(p)
    else:
        d = new_doc()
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
]


def schedule_rows(ids, flats, pieces=None, material="", utilisation=None, thickness=None):
    """One row per panel: ID, length, smallest and largest width, area, material, thickness,
    utilisation, its pieces and the boards they are on (by board_name)."""
    rows = []
    for i, (pid, f) in enumerate(zip(ids, flats)):
        outline = flat_outline(f)
        mine = [p for p in (pieces or []) if p.label == pid or p.label.startswith(pid + "-")]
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
                " ".join("B%02d" % (b + 1) for b in sorted({p.board for p in mine})),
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
