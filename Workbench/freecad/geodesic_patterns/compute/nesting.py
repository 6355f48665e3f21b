"""Planks cut into pieces of stock length with their joints staggered between neighbours, nested
onto boards or sheets (first-fit decreasing on shelves, each piece slid along its outline and
turned end for end where that saves length), and the board catalogue it chooses from.

Headless:
    from freecad.geodesic_patterns.compute import nesting
    pieces = nesting.plank_pieces(flats, ids, max_length=6000)
    boards = nesting.nest(pieces, board_length=6000, board_width=2000, kerf=5)
"""

import math
import os
from dataclasses import dataclass

import numpy as np

from .. import RESOURCES
from .outlines import (
    OUTLINE_TOLERANCE,
    along_plank,
    clip,
    clip_segment,
    clip_to_outline,
    drawn_rulings,
    flat_outline,
    on_plank,
    polygon_area,
    row_extents,
    shop_centreline,
)
from .resources import layered_entries, user_file

BOARDS_FILE = os.path.join(RESOURCES, "stock", "boards.json")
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
        self.plank, self.plank_start = label.rsplit("-", 1)[0], x0  # its plank's ID and start (set by plank_pieces)
        lo, hi = outline.min(axis=0), outline.max(axis=0)
        self.length, self.width = float(hi[0] - lo[0]), float(hi[1] - lo[1])
        self.area = polygon_area(outline)
        self.board = -1
        self.offset = np.zeros(2)  # placement: translation on its board
        self.turned = False  # placement: turned by 180 degrees about its bounding box's centre first
        self.start_cut = self.end_cut = None  # set-back of a plank end cut it carries (mm)
        self.middle = 0.5 * (lo + hi)
        self.placed_outline, self.box_end = None, 0.0  # where nest() put it, and its right end there
        self._oriented, self.probes, self.probes_placed = {}, {}, {}  # (caches of nest())

    def oriented(self, turned):
        """Its outline, ``turned`` end for end or not, moved so that its bounding box starts at
        (0, 0) (kept: it never changes)."""
        if turned not in self._oriented:
            pts = 2.0 * self.middle - self.outline if turned else np.asarray(self.outline, dtype=float)
            self._oriented[turned] = pts - pts.min(axis=0)
        return self._oriented[turned]

    def placed(self, pts):
        pts = np.asarray(pts, dtype=float)
        if self.turned:
            pts = 2.0 * self.middle - pts
        return pts + self.offset


def staggered_joints(flats, panels, pairs, max_length, stagger, ids=None):
    """Where each plank is cut into stock lengths (ascending flat abscissae of the joints), each
    joint at least ``stagger`` away, along the plank, from every joint of its neighbour before it
    (``pairs`` of neighbouring plank indices, each (i, j) with i < j; a joint of plank i is carried
    over to plank j as the nearest point of j's centreline). Plank by plank, each joint is the
    farthest from the last that keeps the piece within ``max_length`` and the stagger, so the
    planks keep the fewest pieces the stagger allows. ValueError when the stagger leaves no room
    (it must stay within a third of the stock length)."""
    if not (max_length > 0 and 0 <= stagger <= max_length / 3.0):
        raise ValueError(
            "the joint stagger must be >= 0 and at most a third of the stock length (got %r mm with a stock length "
            "of %r mm): lower the stagger or use a longer stock" % (stagger, max_length)
        )
    ids = ids or ["P%02d" % (i + 1) for i in range(len(flats))]
    before = {}
    for i, j in pairs:
        before.setdefault(max(i, j), []).append(min(i, j))
    joints = []
    for j, f in enumerate(flats):
        outline = flat_outline(f, OUTLINE_TOLERANCE)
        lo, hi = float(outline[:, 0].min()), float(outline[:, 0].max())
        forbidden = sorted(
            along_plank(f, panels[j], on_plank(flats[i], panels[i], x)) for i in before.get(j, ()) for x in joints[i]
        )
        cuts, last = [], lo
        while hi - last > max_length + 1e-9:
            top = last + max_length
            # the farthest point in [last + stagger, top] outside every (x - stagger, x + stagger)
            candidates = [top] + [x - stagger for x in forbidden if last + stagger <= x - stagger <= top]
            ok = [
                c
                for c in candidates
                if c >= last + stagger - 1e-9 and all(abs(c - x) >= stagger - 1e-9 for x in forbidden)
            ]
            if not ok:
                raise ValueError(
                    "plank %s cannot be cut within %.0f mm of stock with its joints %.0f mm from its neighbours': "
                    "lower the joint stagger" % (ids[j], max_length, stagger)
                )
            last = max(ok)
            cuts.append(last)
        joints.append(cuts)
    return joints


MAX_PIECES = 20000  # pieces the planks may be cut into: bounded before the cutting starts


def plank_pieces(flats, ids, max_length, equal=False, joints=None):
    """Every flat plank (geopat.FlatPanel, centreline along +X from the origin) cut square to
    its centreline into the fewest pieces no longer than ``max_length``: full stock lengths and
    the rest (or, with ``equal``, pieces of equal length; or at ``joints``, each plank's flat
    abscissae of its cuts, as staggered_joints gives them), labelled ID-1, ID-2, ..."""
    if not max_length > 0:
        raise ValueError("the stock length must be positive (got %r)" % (max_length,))
    outlines = [flat_outline(f, OUTLINE_TOLERANCE) for f in flats]
    spans = [float(o[:, 0].max() - o[:, 0].min()) for o in outlines]
    count = sum(max(1, math.ceil(s / max_length - 1e-9)) for s in spans) if joints is None else 0
    if count > MAX_PIECES:  # bounded before any piece is cut: 1 mm would cut the demo's 879 m into 879,003
        raise ValueError(
            "the stock length %.0f mm would cut the %d planks (%.0f m) into %d pieces, more than %d: give a "
            "stock length of at least %.0f mm (0: each board's length)"
            % (max_length, len(flats), sum(spans) / 1000, count, MAX_PIECES, math.ceil(sum(spans) / MAX_PIECES) + 1)
        )
    pieces = []
    for i, (f, pid) in enumerate(zip(flats, ids)):
        outline, centre = outlines[i], shop_centreline(f)
        left, right = np.asarray(f.left), np.asarray(f.right)  # (each read converts the whole array)
        rulings = [(left[r], right[r]) for r in drawn_rulings(f)]
        lo, hi = outline[:, 0].min(), outline[:, 0].max()
        n = max(1, int(math.ceil((hi - lo) / max_length - 1e-9)))
        if joints is not None:
            cuts = [lo] + list(joints[i]) + [hi]
            n = len(cuts) - 1
        elif equal:
            cuts = [lo + k * (hi - lo) / n for k in range(n + 1)]
        else:
            cuts = [lo + k * max_length for k in range(n)] + [hi]
        for k in range(n):
            x0, x1 = cuts[k], cuts[k + 1]
            poly = clip(clip(outline, x0, True), x1, False)
            if len(poly) < 3 or polygon_area(poly) < MIN_PIECE_AREA:
                continue  # nothing there (a plank end trimmed to a point)
            cl = clip_to_outline(centre, poly)
            marks = [s for s in (clip_segment(a, b, x0, x1) for a, b in rulings) if s]
            label = pid if n == 1 else "%s-%d" % (pid, k + 1)
            pc = Piece(
                label,
                poly - [x0, 0.0],
                [(a - [x0, 0.0], b - [x0, 0.0]) for a, b in cl],
                [(a - [x0, 0.0], b - [x0, 0.0]) for a, b in marks],
                x0,
            )
            pc.plank, pc.plank_start = pid, float(lo)
            # a plank's end cuts, on its first and last piece: how far each is set back along it
            (sl, sr), (el, er) = f.end_corners
            if k == 0:
                pc.start_cut = abs(float(f.left[sl][0] - f.right[sr][0]))
            if k == n - 1:
                pc.end_cut = abs(float(f.left[el][0] - f.right[er][0]))
            pieces.append(pc)
    return pieces


def joints_text(joints):
    """A plank's joints as every output writes them: mm from its start, space-separated."""
    return " ".join("%.0f" % x for x in joints)


def joints_of(pieces, ids):
    """(ID, joints) of each plank: where along it (mm from its start, the outline's first point)
    its pieces meet, from the pieces plank_pieces cut."""
    starts = {}
    for p in pieces:
        if p.x0 > p.plank_start + 1e-9:
            starts.setdefault(p.plank, []).append(p.x0 - p.plank_start)
    return [(pid, sorted(starts.get(pid, []))) for pid in ids]


class Board:
    def __init__(self, index, length, width):
        self.index, self.length, self.width = index, length, width
        self.pieces = []
        self.shelves = []  # Shelf each

    @property
    def used_area(self):
        return sum(p.area for p in self.pieces)


class _Shelf:
    """A row of pieces along a board: its lower edge y and height, and the pieces on it."""

    def __init__(self, y, height):
        self.y, self.height, self.pieces = y, height, []
        # no piece can start left of this: the rightmost of the pieces' narrowest right extents
        self.free_from = 0.0
        self.box_end = 0.0  # the right end of the pieces' bounding boxes


def _slide_left(piece, turned, shelf, kerf):
    """The smallest x offset at which ``piece`` (``turned`` or not), lying on ``shelf``, keeps
    ``kerf`` from the board's left edge and from every piece on the shelf, measured on their
    outlines (not their bounding boxes: slanted ends slide past each other). Each point of the
    piece keeps ``kerf`` in x from every point of the others within ``kerf`` of its height, so
    the outlines stay at least ``kerf`` apart (Euclidean). The extents are piecewise linear: the
    horizontal lines through the vertices, and through the others' vertices shifted by
    +-``kerf``, are where the clearance needed can peak, so testing them is exact."""
    mine = piece.oriented(turned) + [0.0, shelf.y]
    x = kerf
    # the others from the rightmost: one whose bounding box ends before x - kerf cannot push further
    for other in sorted(shelf.pieces, key=lambda o: -o.box_end):
        if other.box_end + kerf <= x:
            break
        theirs = other.placed_outline
        y0 = max(mine[:, 1].min(), theirs[:, 1].min() - kerf)
        y1 = min(mine[:, 1].max(), theirs[:, 1].max() + kerf)
        if y1 < y0:
            continue
        tv = theirs[:, 1]
        ys = np.concatenate([mine[:, 1], tv, tv - kerf, tv + kerf, [y0, y1]])
        ys = np.unique(ys[(ys >= y0) & (ys <= y1)])
        left, _ = row_extents(mine, ys)
        # the others' rightmost x within kerf of each height: at the window's ends or at a vertex in it
        _, r_lo = row_extents(theirs, ys - kerf)
        _, r_hi = row_extents(theirs, ys + kerf)
        inside = np.abs(tv[None, :] - ys[:, None]) <= kerf
        r_v = np.where(inside, theirs[:, 0][None, :], -np.inf).max(axis=1)
        right = np.fmax(np.fmax(r_lo, r_hi), r_v)
        need = right + kerf - left
        need = need[np.isfinite(need)]
        if need.size:
            x = max(x, float(need.max()))
    return x


def nest(pieces, board_length=6000.0, board_width=2000.0, kerf=5.0, turn=True, slide=True):
    """First-fit decreasing on shelves: pieces by decreasing length, each onto the first shelf of
    the first board where it fits (a new shelf on that board, or a new board, otherwise). Every
    piece lies along its board's length, ``kerf`` apart and from the edges. On a shelf each piece
    slides left until its outline comes within ``kerf`` of the pieces there, and, with ``turn``,
    is turned end for end when that takes less length (a slanted end then pairs with its
    neighbour's); without ``slide``, pieces stand at their bounding boxes (faster, for ranking
    boards). Returns the boards."""
    if not (board_length > 0 and board_width > 0 and kerf >= 0):
        raise ValueError("the board length and width must be positive and the kerf not negative")
    boards = []
    for p in sorted(pieces, key=lambda q: (-q.length, -q.width)):
        if p.length + 2 * kerf > board_length + 1e-9 or p.width + 2 * kerf > board_width + 1e-9:
            raise ValueError(
                "piece %s (%.0f x %.0f mm) does not fit on a %.0f x %.0f mm board: use larger boards "
                "or a shorter stock length" % (p.label, p.length, p.width, board_length, board_width)
            )
        placed = False
        for b in boards:
            for sh in b.shelves:
                if p.width <= sh.height + 1e-9 and _place_on(p, b, sh, kerf, turn, slide):
                    placed = True
                    break
            if placed:
                break
            top = b.shelves[-1].y + b.shelves[-1].height + kerf if b.shelves else kerf
            if top + p.width + kerf <= board_width + 1e-9:
                sh = _Shelf(top, p.width)
                b.shelves.append(sh)
                placed = _place_on(p, b, sh, kerf, turn, slide)
                break
        if not placed:
            b = Board(len(boards), board_length, board_width)
            boards.append(b)
            sh = _Shelf(kerf, p.width)
            b.shelves.append(sh)
            _place_on(p, b, sh, kerf, turn, slide)
    return boards


PROBE_STEP = 50.0  # mm: the heights _cannot_fit probes at are multiples of it (so they repeat)


def _cannot_fit(p, turned, shelf, b, kerf):
    """True when ``p`` (``turned`` or not) surely does not fit on the shelf's free length: the
    clearance it needs from the rightmost piece at one height within both bounds the slide from
    below. A cheap test before the exact slide; the extents at each height are kept."""
    other = max(shelf.pieces, key=lambda o: o.box_end)
    h = PROBE_STEP * max(1, int(0.5 * min(p.width, other.width) // PROBE_STEP))
    if h >= min(p.width, other.width):
        return False
    if (turned, h) not in p.probes:
        p.probes[(turned, h)] = row_extents(p.oriented(turned), [h])[0][0]
    if h not in other.probes_placed:
        other.probes_placed[h] = row_extents(other.placed_outline, [shelf.y + h])[1][0]
    left, right = p.probes[(turned, h)], other.probes_placed[h]
    if not (np.isfinite(left) and np.isfinite(right)):
        return False
    return right + kerf - left + p.length > b.length - kerf + 1e-9


def _place_on(p, b, shelf, kerf, turn, slide=True):
    """Puts piece p on the shelf, as far left as its outline allows (turned end for end when that
    is shorter); False, and p left unplaced, when it does not fit within the board's length."""
    if shelf.free_from + kerf + p.length > b.length - kerf + 1e-9:
        return False  # (a bound: at the height of p's leftmost point the shelf reaches free_from at least)
    best = None
    for turned in (False, True) if turn and slide else (False,):
        if slide and shelf.pieces and _cannot_fit(p, turned, shelf, b, kerf):
            continue
        if slide:
            x = _slide_left(p, turned, shelf, kerf)
        else:
            x = shelf.box_end + kerf if shelf.pieces else kerf
        end = x + p.length
        if end <= b.length - kerf + 1e-9 and (best is None or end < best[0] - 1e-9):
            best = (end, turned, x)
    if best is None:
        return False
    _, turned, x = best
    # turned or not, the placed outline's bounding box starts where the outline's does
    p.turned = turned
    p.offset = np.array([x, shelf.y]) - p.outline.min(axis=0)
    p.board = b.index
    shelf.pieces.append(p)
    b.pieces.append(p)
    placed = p.placed(p.outline)
    p.placed_outline, p.box_end, p.probes_placed = placed, float(placed[:, 0].max()), {}
    shelf.box_end = max(shelf.box_end, p.box_end)
    if slide:
        _, right = row_extents(placed, np.unique(placed[:, 1]))
        shelf.free_from = max(shelf.free_from, float(np.nanmin(right)))
    else:
        shelf.free_from = shelf.box_end
    return True


@dataclass(frozen=True)
class StockBoard:
    """A stock board or sheet of the catalogue (mm)."""

    name: str
    length: float
    width: float


def user_boards_file():
    """Where a user's own board catalogue is looked for (the format of Resources/stock)."""
    return user_file("boards.json")


def load_boards(path=None):
    """The board catalogue: the bundled one, updated by the user's file and by ``path`` when
    given (same names replace bundled ones): a dict from name to StockBoard."""
    table = {}
    for p, name, b in layered_entries(BOARDS_FILE, user_boards_file(), path, "boards", "board catalogue"):
        try:
            length, width = float(b["length"]), float(b["width"])
        except (KeyError, TypeError, ValueError):
            raise ValueError("board %r in %r needs a length and a width in mm" % (name, p))
        if not (math.isfinite(length) and math.isfinite(width) and length > 0 and width > 0):
            raise ValueError("board %r in %r: length and width must be positive (mm)" % (name, p))
        table[name] = StockBoard(name, length, width)
    return table


BOARD_CHOICES = ("auto", "custom")  # before the catalogue's boards: the best of it, or a size given


@dataclass(frozen=True)
class NestingSpec:
    """How flat planks are cut and nested, with the defaults: the one source of them for the
    Nesting object's properties and api.make_nesting (lengths in mm). ``board``: "auto" (the
    catalogue's board with the best yield), "custom" (``board_length`` x ``board_width``) or a
    name of the catalogue; ``kerf`` between pieces and from the edges; pieces at most
    ``stock_length`` long (0: the board's length less two kerfs); each joint at least
    ``joint_stagger`` along the plank from its neighbours' (0: joints where they fall); pieces
    nested on their ``outlines`` (slid and turned end for end), else on their bounding boxes."""

    board: str = "auto"
    board_length: float = 6000.0
    board_width: float = 2000.0
    kerf: float = 5.0
    stock_length: float = 0.0
    joint_stagger: float = 1000.0
    outlines: bool = True

    def stagger_for_custom(self, board_length):
        """A new custom board's stagger: joint_stagger, or a quarter of the board's length when
        that is less (small boards)."""
        return min(self.joint_stagger, 0.25 * board_length)


NESTING_DEFAULTS = NestingSpec()


def board_choices(path=None):
    """What a Board choice offers: auto, custom and the catalogue's boards (with ``path``'s; the
    bundled catalogue alone when that file is unreadable, the recompute then saying why)."""
    try:
        names = sorted(load_boards(path))
    except ValueError:
        names = sorted(load_boards())
    return list(BOARD_CHOICES) + names


@dataclass(frozen=True)
class NestingResult:
    """The planks cut and nested onto one kind of board: the board, the pieces, the boards used
    (Board, with the pieces placed), and the other boards tried with their yields."""

    board: StockBoard
    pieces: tuple
    boards: tuple
    tried: tuple = ()  # (board name, yield or the reason it was left out)

    @property
    def material_yield(self):
        return material_yield(self.boards)

    @property
    def lower_bound(self):
        """The fewest boards the pieces' area allows."""
        area = sum(p.area for p in self.pieces)
        return max(1, int(math.ceil(area / (self.board.length * self.board.width) - 1e-9)))

    @property
    def max_yield(self):
        """The yield on lower_bound boards: no nesting can do better."""
        return sum(p.area for p in self.pieces) / (self.lower_bound * self.board.length * self.board.width)


NESTED_CANDIDATES = 3  # boards of the catalogue nested in full, the best estimated first


def _estimated_yield(pieces, board, kerf):
    """The yield ``board`` would give if its shelves were filled end to end: the pieces' lengths
    (with a kerf each) over the shelves' lengths, as many shelves a board as the median piece's
    width allows, and no fewer boards than their bounding boxes' area needs. A ranking, not a
    result: only nest() says what fits."""
    rows = max(1, int((board.width - kerf + 1e-9) // (float(np.median([p.width for p in pieces])) + kerf)))
    shelves = sum(p.length + kerf for p in pieces) / (board.length - kerf)
    boxes = sum((p.length + kerf) * (p.width + kerf) for p in pieces) / ((board.length - kerf) * (board.width - kerf))
    n = max(1, math.ceil(max(shelves / rows, boxes) - 1e-9))
    return sum(p.area for p in pieces) / (n * board.length * board.width)


def nest_planks(
    flats, ids, choices, kerf=5.0, stock_length=0.0, stagger=0.0, panels=None, pairs=(), outlines=True, progress=None
):
    """The planks cut into stock lengths (``stock_length``, 0: each board's length less two kerfs;
    joints staggered by ``stagger`` between the neighbours ``pairs`` of ``panels``) and nested on
    the board of ``choices`` (StockBoard each) that gives the best yield (the fewest boards on a
    tie), on the pieces' ``outlines`` (else on their bounding boxes). Boards the widest plank does
    not fit on are left out; ValueError when none is left. ``progress`` (fraction -> bool, or None)
    is told after each board tried and each nesting; geopat.Cancelled when it returns False."""
    from .progress import Told

    told, steps = Told(progress, "nesting"), [0, len(choices) + min(NESTED_CANDIDATES, len(choices)) + 1]

    def step():
        steps[0] += 1
        told(steps[0] / steps[1])

    widest = max((float(np.ptp(flat_outline(f, OUTLINE_TOLERANCE)[:, 1])) for f in flats), default=0.0)
    tried, ranked = [], []

    def attempt(board, fn):
        """fn() for one board of the catalogue, or None when the board cannot take the planks (why
        goes to ``tried``); a progress step either way. The only board's refusal is raised."""
        try:
            return fn()
        except ValueError as e:
            if len(choices) == 1:
                raise
            tried.append((board.name, str(e)))
            return None
        finally:
            step()

    for board in choices:
        if widest + 2 * kerf > board.width + 1e-9:
            tried.append((board.name, "narrower than the widest plank"))
            continue
        stock = stock_length or board.length - 2 * kerf

        def cut(stock=stock):
            joints = staggered_joints(flats, panels, pairs, stock, stagger, ids) if stagger > 0 else None
            return plank_pieces(flats, ids, stock, joints=joints)

        pieces = attempt(board, cut)
        if pieces is not None:
            ranked.append((_estimated_yield(pieces, board, kerf), board, pieces))
    # the boards most likely to do best (by the shelves their pieces' lengths fill) are nested
    ranked.sort(key=lambda r: -r[0])
    best = None
    alone = len(choices) == 1 and outlines  # one board: nested on outlines at once
    for _, board, pieces in ranked[:NESTED_CANDIDATES]:
        boards = attempt(board, lambda: nest(pieces, board.length, board.width, kerf, turn=alone, slide=alone))
        if boards is None:
            continue
        y = material_yield(boards)
        tried.append((board.name, y))
        if best is None or (y, -len(boards)) > (best[0], -len(best[3])):
            best = (y, board, pieces, boards)
    for estimate, board, _ in ranked[NESTED_CANDIDATES:]:
        tried.append((board.name, "not nested: about %.0f %% by the shelves it would fill" % (100 * estimate)))
    if best is None:
        others = sorted({why for _name, why in tried if isinstance(why, str) and why != "narrower than the widest plank"})
        if others:  # a board wide enough refused for another reason (a stock length it cannot take)
            raise ValueError("no board takes these planks: " + "; ".join(others))
        raise ValueError(
            "no board takes the widest plank (%.0f mm, %.0f mm with the kerfs): the widest of %d is %.0f mm; add a "
            "wider board to the catalogue (Resources/stock/boards.json, or a file of your own) or give the board's "
            "size (Board = custom)"
            % (widest, widest + 2 * kerf, len(choices), max((b.width for b in choices), default=0))
        )
    _, board, pieces, boards = best
    if outlines and not alone:  # ranked on bounding boxes: the one kept is nested again on its outlines
        slid = nest(pieces, board.length, board.width, kerf, turn=True, slide=True)
        boards = slid if len(slid) <= len(boards) else nest(pieces, board.length, board.width, kerf, slide=False)
    return NestingResult(board, tuple(pieces), tuple(boards), tuple(tried))


def material_yield(boards):
    """Area of the pieces over the area of the boards used."""
    total = sum(b.length * b.width for b in boards)
    return sum(b.used_area for b in boards) / total if total else 0.0
