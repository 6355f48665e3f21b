"""TechDraw shop drawings as one parametric object. A ShopDrawings object owns its sheets: each flat
plank drawn at one scale with its ID, its overall length and width dimensioned, its ruling marks
and centreline, on the workbench's own templates (Resources/templates, A3 or A1, title block filled
in: project, material, sheet n of m, scale), and a schedule sheet. On every recompute it lays the planks out
again, adds and removes views, dimensions and sheets as planks appear and vanish, re-measures
every dimension from the current planks (and refuses to finish when a dimension reads other than
the model), and refills the title blocks and the schedule. PDF and SVG need the GUI
(TechDrawGui, gui/sheets.py).

The objects it owns are not linked to anything but their own plank shapes, so FreeCAD's recompute
reaches them only through the ShopDrawings object, which brings them up to date in order (plank
shapes, views, dimensions, sheets) and leaves none of them touched.
"""

import datetime
import math
import os
from dataclasses import dataclass

import FreeCAD as App

from .. import RESOURCES, __version__
from ..compute import gridshell, panels, sheets
from ..compute.nesting import joints_of, joints_text
from ..compute.outlines import OUTLINE_TOLERANCE, cut_across, flat_outline
from ..compute.workshop import SCHEDULE_HEADER, Workshop, dxf_paths, page_files
from . import kinds
from .base import Feature, add_enum, add_property
from .gridshell import lath_shape

TEMPLATE_DIR = os.path.join(RESOURCES, "templates")
TEMPLATES = sheets.SHEETS  # the sheet sizes offered
PX_PER_MM = 96 / 25.4  # spreadsheet cell sizes are in pixels at 96 dpi on a TechDraw page
GROUP, RESULT, OWNED = "Drawings", "Result", "Owned"
# a dimension may differ from the model by round-off of the projection only
DIMENSION_TOLERANCE = 1e-6  # relative; and at least 1e-3 mm
LABEL_SIZE = 5.0  # mm on the sheet: the planks' ID and joints
LABEL_LINE = 1.2  # a label's lines apart, in its text size


def _alive(o):
    """True for an object still in its document (not deleted by the user or by undo)."""
    try:
        return o is not None and o.Document.getObject(o.Name) == o
    except Exception:  # a deleted object's wrapper raises on every attribute
        return False


def plank_shape(flat, pid, joints=()):
    """A flat plank at the origin along +X, as it is drawn: outline, centreline, rulings and a
    line across it at each joint (mm from its start; its ID goes on the page as text: outline
    text would cost the hidden-line projection dearly). Returns (shape, overall length, overall
    width)."""
    import Part

    outlines, centres, rulings, _, _ = panels.flat_layout([flat], [pid], 0.0, texts=False)
    bb = outlines[0].BoundBox
    outline = flat_outline(flat, OUTLINE_TOLERANCE)
    cuts = []
    for x in joints:
        ends = cut_across(outline, outline[:, 0].min() + x)
        if ends is not None:
            X = float(outline[:, 0].min() + x)
            cuts.append(
                Part.LineSegment(
                    App.Vector(X, ends[0] + (bb.YMin - outline[:, 1].min()), 0),
                    App.Vector(X, ends[1] + (bb.YMin - outline[:, 1].min()), 0),
                ).toShape()
            )
    shape = Part.Compound(outlines + centres + rulings + cuts)
    shape.translate(App.Vector(-bb.XMin, -bb.YMin, 0))
    return shape, bb.XLength, bb.YLength


def plank_end_corners(flat):
    """The corners of a flat plank's two end cuts (where each meets the long edges), in the
    coordinates of plank_shape: ((left start, right start), (left end, right end)), (x, y) each.
    An end cut square to the plank has its two corners at one x; one along an oblique border is
    set back by their difference in x."""
    outline = flat_outline(flat, OUTLINE_TOLERANCE)
    x0, y0 = float(outline[:, 0].min()), float(outline[:, 1].min())

    def at(p):
        return (float(p[0]) - x0, float(p[1]) - y0)

    (sl, sr), (el, er) = flat.end_corners
    return (at(flat.left[sl]), at(flat.right[sr])), (at(flat.left[el]), at(flat.right[er]))


class FlatPanelPiece(Feature):
    """One flat plank of a FlatPanels object, at the origin along +X: the source of its view in
    the shop drawings of documents saved before the ShopDrawings object (kept so that they open)."""

    TYPE = kinds.FLAT_PANEL_PIECE

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Source", "Plank", "The FlatPanels object")
        add_property(obj, "App::PropertyInteger", "Index", "Plank", "Which plank (0: the first)")
        add_property(obj, "App::PropertyString", "PanelID", "Plank", "Its ID", read_only=True)
        add_property(obj, "App::PropertyLength", "PlankLength", "Plank", "Overall length", read_only=True)
        add_property(obj, "App::PropertyLength", "PlankWidth", "Plank", "Overall width", read_only=True)

    def execute(self, obj):
        src = obj.Source
        res = src.Proxy.flat_result(src)
        if not 0 <= obj.Index < len(res.flats):
            raise ValueError("plank %d does not exist any more: make the shop drawings again" % obj.Index)
        obj.Shape, length, width = plank_shape(res.flats[obj.Index], res.ids[obj.Index])
        obj.PanelID = res.ids[obj.Index]
        obj.PlankLength, obj.PlankWidth = length, width


@dataclass(frozen=True)
class DrawnItems:
    """What a ShopDrawings object draws: the IDs, (shape, overall length, overall width) and
    label lines of each item, the schedule (header, rows), the workshop data (Workshop)
    and the words for them ("Plank", "Planks", "Panels")."""

    ids: tuple
    shapes: tuple
    ends: tuple  # per item: the corners of its two end cuts, as plank_end_corners gives them
    labels: tuple
    header: tuple
    rows: tuple
    shop: object
    noun: str
    plural: str
    count_noun: str


def drawn_items(obj):
    """The DrawnItems of a ShopDrawings object's Source: the flat planks of a FlatPanels object
    (with its Nesting's joints and boards, its Admissibility's material), or the laths of a
    GridshellLaths object (their nodes marked)."""
    src = obj.Source
    if kinds.is_a(src, kinds.GRIDSHELL_LATHS):
        if obj.Nesting is not None or obj.Admissibility is not None:
            raise ValueError(
                "ShopDrawings: gridshell laths are not nested nor checked here: unlink Nesting and Admissibility"
            )
        shell = src.Proxy.gridshell(src)
        if not shell.laths:
            raise ValueError("ShopDrawings: %s has no laths to draw" % src.Label)
        return DrawnItems(
            ids=tuple(lath.id for lath in shell.laths),
            shapes=tuple(lath_shape(lath, shell.lath_width) for lath in shell.laths),
            ends=tuple(
                (((0.0, shell.lath_width), (0.0, 0.0)), ((lath.length, shell.lath_width), (lath.length, 0.0)))
                for lath in shell.laths
            ),
            labels=tuple((lath.id, "%d nodes" % len(lath.nodes)) for lath in shell.laths),
            header=tuple(gridshell.LATH_HEADER),
            rows=tuple(shell.schedule_rows()),
            shop=Workshop(obj.Material),
            noun="Lath",
            plural="Laths",
            count_noun="Laths",
        )
    kinds.require(
        src, kinds.FLAT_PANELS, "ShopDrawings: link a FlatPanels or a GridshellLaths object in the Source property"
    )
    res = src.Proxy.flat_result(src)
    if not res.flats:
        raise ValueError("ShopDrawings: %s has no planks to draw" % src.Label)
    n = len(res.flats)
    shop = workshop_data(n, src, obj.Nesting, obj.Admissibility, obj.Material, "ShopDrawings")
    joints = dict(joints_of(shop.pieces or [], res.ids))
    return DrawnItems(
        ids=tuple(res.ids),
        shapes=tuple(plank_shape(f, pid, joints[pid]) for f, pid in zip(res.flats, res.ids)),
        ends=tuple(plank_end_corners(f) for f in res.flats),
        labels=tuple(
            (pid,) + (("joints " + joints_text(joints[pid]),) if joints[pid] else ()) for pid in res.ids
        ),
        header=tuple(SCHEDULE_HEADER),
        rows=tuple(shop.schedule_rows(res.ids, res.flats)),
        shop=shop,
        noun="Plank",
        plural="Planks",
        count_noun="Panels",
    )


def _view_vertices(view):
    pts, i = [], 0
    while True:
        try:
            pts.append(view.getVertexByIndex(i).Point)
        except Exception:
            return pts
        i += 1


def _measure(d, view, kind, a, b, label, want, scale):
    """Makes ``d`` the ``kind`` dimension between vertices a and b of ``view`` and returns what it
    reads; ValueError when that differs from ``want`` (mm, the model's) by more than the
    projection's round-off (DIMENSION_TOLERANCE of ``scale``, at least 1e-3 mm). The sheet shows
    what it reads in whole millimetres, written by the workbench (an arbitrary text): TechDraw
    formats a dimension in the user's unit schema, and 1.1's Internal schema gives 30352 mm as
    "30.352 m", which the "%.0f" the drawings ask for turned into "30" (measured in the demo's
    sheets.pdf); a workshop must never read that."""
    d.Type = kind
    d.MeasureType = "Projected"
    d.References2D = [(view, "Vertex%d" % a), (view, "Vertex%d" % b)]
    d.Arbitrary = False
    d.FormatSpec = "%.0f"
    d.Label = label
    d.recompute()
    got = d.getRawValue()
    if not abs(got - want) <= max(DIMENSION_TOLERANCE * scale, 1e-3):
        raise ValueError(
            "ShopDrawings: the %s reads %.3f mm on the drawing but is %.3f mm in the model (TechDraw's projection "
            "is not done or is of an earlier plank): the drawing is not written; recompute it again"
            % (label.lower(), got, want)
        )
    d.Arbitrary = True
    d.FormatSpec = "%.0f" % got
    d.recompute()
    return got


def projects_on_a_thread():
    """True where TechDraw projects a view's exact hidden lines on a thread of its own (FreeCAD 0.21
    on): right after recompute() such a view still shows its last projection, or none (and headless
    1.0.0 never delivers it), so the plank views use the polygon algorithm there, which projects
    inside recompute(). A flat plank is straight segments, so both are exact. FreeCAD 0.20 projects
    the exact lines inside recompute(), and its polygon algorithm (OCCT 7.6) projects no edge that
    bounds no face, so there the views keep the exact one."""
    return tuple(int(x) for x in App.Version()[:2]) >= (0, 21)


def _nearest_vertex(pts, corner, length, width, pid):
    """The index of the view vertex at a corner of the drawn shape (shape coordinates; a view's
    vertices are about the centre of the shape's bounding box, in model mm)."""
    x, y = corner[0] - 0.5 * length, corner[1] - 0.5 * width
    k = min(range(len(pts)), key=lambda i: (pts[i].x - x) ** 2 + (pts[i].y - y) ** 2)
    if math.hypot(pts[k].x - x, pts[k].y - y) > 1e-6 * length + 1e-3:
        raise ValueError("ShopDrawings: the view of %s has no vertex at an end cut's corner" % pid)
    return k


def _extreme_vertices(pts):
    """(left, right, bottom, top): indices of a view's vertices ``pts`` that the overall length
    (the leftmost and rightmost) and width (the lowest, nearest below the highest, and the
    highest) are measured between; None when the view has no geometry."""
    if len(pts) < 3:
        return None
    xs, ys = [q.x for q in pts], [q.y for q in pts]
    a, b = xs.index(min(xs)), xs.index(max(xs))
    top = ys.index(max(ys))
    bottom = min(range(len(pts)), key=lambda i: (round(ys[i] - min(ys), 6), abs(xs[i] - xs[top])))
    return a, b, bottom, top


def _fill_template(tpl, texts):
    """Fills every field of a sheet's title block; a template that lacks one of them is not the
    workbench's (a sheet would go out with a blank where the workshop reads its number)."""
    et = tpl.EditableTexts
    missing = sorted(set(sheets.TITLE_FIELDS) - set(et))
    if missing or set(texts) != set(sheets.TITLE_FIELDS):
        raise ValueError(
            "ShopDrawings: the template %s has no field %s: it is not the workbench's own template"
            % (tpl.Template, ", ".join(missing) or "(the drawings fill other fields)")
        )
    for k, v in texts.items():
        et[k] = v or " "  # an empty text would leave the template's own
    tpl.EditableTexts = et


def workshop_data(n, flat, nesting=None, admissibility=None, material="", who="export"):
    """The Workshop of ``n`` flat planks of the FlatPanels ``flat``: material, thickness
    and utilisation from an Admissibility object of the same planks (else ``material``, a text),
    the boards of a Nesting object of them. Links to other planks are refused with a message
    naming them (``who``: what is asking)."""
    util, thickness, boards = None, 0.0, ()
    if admissibility is not None:
        check = admissibility.Proxy.in_memory(admissibility, "result")
        if admissibility.Panels != getattr(flat, "Source", None) or len(check.rows) != n:
            raise ValueError(
                "%s: %s checks %d planks of %s, not the %d planks drawn from %s: link the Admissibility object "
                "of the same Panels"
                % (
                    who,
                    admissibility.Label,
                    len(check.rows),
                    admissibility.Panels.Label if admissibility.Panels else "nothing",
                    n,
                    flat.Label,
                )
            )
        material, thickness = admissibility.Material, check.thickness
        util = tuple(r.utilisation for r in check.rows)
    if nesting is not None:
        if nesting.Source != flat:
            raise ValueError(
                "%s: %s nests %s, not %s: link the Nesting object of the same flat planks"
                % (who, nesting.Label, nesting.Source.Label if nesting.Source else "nothing", flat.Label)
            )
        boards = tuple(nesting.Proxy.nested_boards(nesting))
    return Workshop(material, thickness, util, boards)


def workshop_files(nesting, folder, drawings=None, per_board=False):
    """The files export_workshop writes into ``folder`` (to ask before overwriting them)."""
    boards = nesting.Proxy.nested_boards(nesting)
    files = dxf_paths(os.path.join(folder, "panels.dxf"), boards, per_board)
    files.append(os.path.join(folder, "schedule.csv"))
    if drawings is not None:
        files += page_files(len(drawings.Pages), os.path.join(folder, "sheets"), "sheets")
    return files


class _RemovalAfterRecompute:
    """Removes the objects a ShopDrawings object dropped during a recompute as soon as that
    recompute ends. FreeCAD defers the removal of an object that is part of the recompute under
    way, and in 0.20 carries it out only when the next recompute ends: the pages the objects were
    on, and the ShopDrawings object, would then be left touched. Removing the objects once the
    recompute is over, from objects already taken off every page and list, leaves them as the
    recompute did; anything the removal touches is purged again."""

    def __init__(self):
        self.pending = {}  # document name -> names of the objects to remove
        self.registered = False

    def add(self, obj):
        if not self.registered:
            App.addDocumentObserver(self)
            self.registered = True
        self.pending.setdefault(obj.Document.Name, []).append(obj.Name)

    def slotRecomputedDocument(self, doc):
        names = self.pending.pop(doc.Name, None)
        if not names:
            return
        before = {o.Name for o in doc.Objects if "Touched" in o.State}
        for name in names:
            if doc.getObject(name) is not None:
                doc.removeObject(name)
        for o in doc.Objects:
            if o.Name not in before and "Touched" in o.State:
                o.purgeTouched()

    def slotDeletedDocument(self, doc):
        self.pending.pop(doc.Name, None)


REMOVE_AFTER_RECOMPUTE = _RemovalAfterRecompute()


class ShopDrawingsFeature(Feature):
    """The shop drawings of a FlatPanels object (see the module's docstring)."""

    TYPE = kinds.SHOP_DRAWINGS

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Source", GROUP, "The FlatPanels (or GridshellLaths) object drawn")
        add_property(
            obj,
            "App::PropertyLink",
            "Nesting",
            GROUP,
            "Optional: a Nesting object of the same planks (its pieces and boards go into the schedule)",
        )
        add_property(
            obj,
            "App::PropertyLink",
            "Admissibility",
            GROUP,
            "Optional: an Admissibility object of the same planks (material, thickness and utilisation)",
        )
        add_property(obj, "App::PropertyString", "Project", GROUP, "Project name in the title blocks")
        add_property(
            obj,
            "App::PropertyString",
            "Material",
            GROUP,
            "Material in the title blocks when no Admissibility is linked",
        )
        add_enum(obj, "SheetSize", GROUP, "ISO 7200 landscape sheet", list(TEMPLATES))
        add_property(
            obj,
            "App::PropertyInteger",
            "DrawingScale",
            GROUP,
            "Scale denominator of the planks (0: the smallest standard scale at which the longest fits)",
            0,
        )
        add_property(obj, "App::PropertyInteger", "Scale", RESULT, "Scale denominator of the planks", read_only=True)
        add_property(obj, "App::PropertyInteger", "Planks", RESULT, "Planks drawn", read_only=True)
        add_property(
            obj,
            "App::PropertyStringList",
            "Dimensions",
            RESULT,
            "Each plank's ID, overall length and width and its end cuts' set-backs (mm), as its dimensions read them",
            read_only=True,
        )
        for name, kind, doc in (
            ("Pages", "App::PropertyLinkListHidden", "Its sheets: the planks', then the schedule's"),
            ("PlankShapes", "App::PropertyLinkListHidden", "The planks' shapes its views project"),
            ("PlankViews", "App::PropertyLinkListHidden", "The planks' views"),
            ("LengthDimensions", "App::PropertyLinkListHidden", "The planks' overall lengths"),
            ("WidthDimensions", "App::PropertyLinkListHidden", "The planks' overall widths"),
            ("PlankLabels", "App::PropertyLinkListHidden", "The planks' IDs"),
            ("StartCutDimensions", "App::PropertyLinkListHidden", "How far the planks' start cuts are set back"),
            ("EndCutDimensions", "App::PropertyLinkListHidden", "How far the planks' end cuts are set back"),
            ("ScheduleSheet", "App::PropertyLinkHidden", "The schedule's spreadsheet"),
            ("ScheduleView", "App::PropertyLinkHidden", "The schedule's view"),
        ):
            add_property(obj, kind, name, OWNED, doc)
            obj.setEditorMode(name, 2)

    def owned(self, obj):
        """Every object this one made (sheets, templates, views, dimensions, labels, shapes,
        the schedule)."""
        out = []
        for name in (
            "LengthDimensions",
            "WidthDimensions",
            "StartCutDimensions",
            "EndCutDimensions",
            "PlankLabels",
            "PlankViews",
            "PlankShapes",
        ):
            out += [o for o in getattr(obj, name) if _alive(o)]
        for name in ("ScheduleView", "ScheduleSheet"):
            o = getattr(obj, name)
            if _alive(o):
                out.append(o)
        for page in obj.Pages:
            if _alive(page):
                out.append(page)
                tpl = page.Template
                if _alive(tpl):
                    out.append(tpl)
        return out

    def execute(self, obj):
        import Part  # noqa: F401  (TechDraw needs Part loaded)
        import TechDraw  # noqa: F401

        what = drawn_items(obj)
        ids, drawn, n = what.ids, what.shapes, len(what.ids)
        label_height = LABEL_LINE * LABEL_SIZE * max(len(t) for t in what.labels)
        lay = sheets.layout(
            [d[1] for d in drawn], [d[2] for d in drawn], obj.SheetSize, obj.DrawingScale, label_height=label_height
        )
        doc = obj.Document
        pages = self._pages(obj, doc, lay.sheets + 1, lay.template)
        shapes = self._slots(obj, doc, "PlankShapes", n, "Part::Feature", "PlankShape")
        views = self._slots(obj, doc, "PlankViews", n, "TechDraw::DrawViewPart", "PlankView")
        lengths = self._slots(obj, doc, "LengthDimensions", n, "TechDraw::DrawViewDimension", "PlankLength")
        widths = self._slots(obj, doc, "WidthDimensions", n, "TechDraw::DrawViewDimension", "PlankWidth")
        labels = self._slots(obj, doc, "PlankLabels", n, "TechDraw::DrawViewAnnotation", "PlankID")
        starts = self._slots(obj, doc, "StartCutDimensions", n, "TechDraw::DrawViewDimension", "StartCut")
        finishes = self._slots(obj, doc, "EndCutDimensions", n, "TechDraw::DrawViewDimension", "EndCut")
        coarse = projects_on_a_thread()  # (the polygon projection where the exact one is threaded)
        # the planks' shapes and views, each on its sheet
        for i, ((shape, length, width), pid, place) in enumerate(zip(drawn, ids, lay.places)):
            s, v = shapes[i], views[i]
            s.Shape = shape
            s.Label = "%s %s" % (what.noun, pid)
            if App.GuiUp and s.ViewObject is not None:
                s.ViewObject.Visibility = False
            s.recompute()
            page = pages[place.sheet]
            for item in (v, lengths[i], widths[i], labels[i], starts[i], finishes[i]):
                _put_on(item, page, pages)
            if list(v.Source) != [s]:
                v.Source = [s]
            v.Direction, v.XDirection = App.Vector(0, 0, 1), App.Vector(1, 0, 0)
            if bool(v.CoarseView) != coarse:
                v.CoarseView = coarse
            v.ScaleType = "Custom"
            v.Scale = 1.0 / lay.scale
            v.X, v.Y = place.x, place.y
            v.Label = "View %s" % pid
            v.recompute()
        # the dimensions, between vertices of each view as it is now
        read, read_cuts = [], []
        for i, ((_, length, width), pid, place) in enumerate(zip(drawn, ids, lay.places)):
            view = views[i]
            pts = _view_vertices(view)
            ends = _extreme_vertices(pts)
            if ends is None:
                raise ValueError("ShopDrawings: the view of plank %s has no geometry to dimension" % pid)
            a, b, bottom, top = ends
            read.append(_measure(lengths[i], view, "DistanceX", a, b, "Length %s" % pid, length, length))
            read.append(_measure(widths[i], view, "DistanceY", bottom, top, "Width %s" % pid, width, width))
            # the label's lines stand about its middle: on a plank narrower on the sheet than they
            # are tall the dimensions go above and below them, not over them
            clear = max(0.5 * width / lay.scale, 0.5 * LABEL_LINE * LABEL_SIZE * len(what.labels[i]))
            # the end cuts: how far each is set back across the plank, between its two corners
            for d, (p, q), side, label in zip(
                (starts[i], finishes[i]), what.ends[i], (-1.0, 1.0), ("Start cut %s" % pid, "End cut %s" % pid)
            ):
                a, b = (_nearest_vertex(pts, c, length, width, pid) for c in (p, q))
                read_cuts.append(_measure(d, view, "DistanceX", a, b, label, abs(p[0] - q[0]), length))
                d.X, d.Y = side * (0.5 * length / lay.scale - 12.0), clear + 4.0
            # the length's text below the plank, the width's beyond its right end (page mm, from the view's centre)
            lengths[i].X, lengths[i].Y = 0.0, -(clear + 5.0)
            widths[i].X, widths[i].Y = 0.5 * length / lay.scale + 8.0, 0.0
            lab = labels[i]
            lab.Text = list(what.labels[i])
            lab.TextSize = LABEL_SIZE
            lab.Label = "ID %s" % pid
            # inside its start: an annotation is placed by its middle, its text about 0.6 of its size a character wide
            half = 0.5 * 0.6 * lab.TextSize.Value * max(len(t) for t in lab.Text)
            lab.X, lab.Y = place.x - 0.5 * length / lay.scale + 4.0 + half, place.y
            lab.recompute()
        # the schedule
        self._schedule(obj, doc, pages[-1], what.header, what.rows, lay)
        shop = what.shop
        # the title blocks
        common = {
            "author": "Geodesic Patterns %s" % __version__,
            "project": obj.Project or doc.Label,
            "date": datetime.date.today().isoformat(),
            "material": shop.material_text or "-",
            "count": "%s: %d" % (what.count_noun, n),
            "boards": "%d, yield %.1f %%" % (len(shop.boards), 100 * shop.board_yield) if shop.boards else "-",
            "utilisation": "max %.2f" % max(shop.utilisation) if shop.utilisation else "-",
            "size": lay.size,
        }
        for k, page in enumerate(pages):
            chunk = [pid for pid, p in zip(ids, lay.places) if p.sheet == k]
            last = k == len(pages) - 1
            _fill_template(
                page.Template,
                dict(
                    common,
                    title="Schedule of %s" % what.plural.lower()
                    if last
                    else "%s %s to %s" % (what.plural, chunk[0], chunk[-1]),
                    sheet="%d / %d" % (k + 1, len(pages)),
                    scale="-" if last else "1:%d" % lay.scale,
                    drawing_number="GP-%02d" % (k + 1),
                ),
            )
            page.Label = "Schedule" if last else "Sheet %d" % (k + 1)
            page.Template.recompute()
            page.recompute()
        obj.Scale = lay.scale
        obj.Planks = n
        obj.Dimensions = [
            "%s %.1f x %.1f, end cuts %.1f and %.1f"
            % (pid, read[2 * i], read[2 * i + 1], read_cuts[2 * i], read_cuts[2 * i + 1])
            for i, pid in enumerate(ids)
        ]
        for o in self.owned(obj):  # brought up to date here: nothing left for FreeCAD to recompute
            o.purgeTouched()

    # --- what execute keeps in step with the planks

    @staticmethod
    def _slots(obj, doc, prop, count, kind, name):
        """The first ``count`` objects of list property ``prop``, made where missing; the surplus
        (planks that vanished) removed from their sheets and from the document."""
        have = [o for o in getattr(obj, prop) if _alive(o)]
        while len(have) < count:
            have.append(doc.addObject(kind, name))
        for o in have[count:]:
            for page in obj.Pages:
                if _alive(page) and o in page.Views:
                    page.removeView(o)
            REMOVE_AFTER_RECOMPUTE.add(o)
        have = have[:count]
        if list(getattr(obj, prop)) != have:
            setattr(obj, prop, have)
        return have

    @staticmethod
    def _pages(obj, doc, count, template):
        """``count`` sheets with their templates (the last is the schedule's)."""
        pages = [p for p in obj.Pages if _alive(p)]
        while len(pages) < count:
            page = doc.addObject("TechDraw::DrawPage", "ShopSheet")
            tpl = doc.addObject("TechDraw::DrawSVGTemplate", "ShopSheetTemplate")
            page.Template = tpl
            pages.append(page)
        for page in pages[count:]:
            tpl = page.Template
            for v in list(page.Views):
                page.removeView(v)
            REMOVE_AFTER_RECOMPUTE.add(page)
            if _alive(tpl):
                REMOVE_AFTER_RECOMPUTE.add(tpl)
        pages = pages[:count]
        path = os.path.join(TEMPLATE_DIR, template)
        for page in pages:
            if page.Template.Template != path:
                page.Template.Template = path
        if list(obj.Pages) != pages:
            obj.Pages = pages
        return pages

    @staticmethod
    def _schedule(obj, doc, page, header, rows, lay):
        """The schedule's spreadsheet, filled afresh, and its view fitted above the title block."""
        sheet = obj.ScheduleSheet if _alive(obj.ScheduleSheet) else doc.addObject("Spreadsheet::Sheet", "Schedule")
        obj.ScheduleSheet = sheet
        sheet.clearAll()
        rows = [list(header)] + [list(r) for r in rows]
        row_h, text = (7.0, 10.0) if lay.size == "A3" else (12.0, 17.0)  # TextSize renders at about a third
        ncol = len(header)
        col_w = (lay.width - 2 * sheets.MARGIN - 20.0) / ncol
        for i, r in enumerate(rows):
            sheet.setRowHeight(str(i + 1), int(round(row_h * PX_PER_MM)))
            for j, value in enumerate(r):
                sheet.set("%s%d" % (chr(ord("A") + j), i + 1), "'" + str(value))
        for j in range(ncol):
            sheet.setColumnWidth(chr(ord("A") + j), int(round(col_w * PX_PER_MM)))
        sheet.recompute()
        table = obj.ScheduleView
        if not _alive(table):
            table = doc.addObject("TechDraw::DrawViewSpreadsheet", "ScheduleTable")
            obj.ScheduleView = table
        _put_on(table, page, obj.Pages)
        table.Source = sheet
        table.CellStart = "A1"
        table.CellEnd = "%s%d" % (chr(ord("A") + ncol - 1), len(rows))
        table.TextSize = text
        height = len(rows) * row_h
        room = lay.height - sheets.MARGIN - sheets.TITLE_BLOCK_HEIGHT - 5.0
        table.Scale = min(1.0, room / height)
        table.X, table.Y = lay.width / 2, lay.height - sheets.MARGIN - 0.5 * height * table.Scale
        table.recompute()


def _put_on(view, page, pages):
    """Puts a view on ``page``, taking it off any other of ``pages``."""
    for other in pages:
        if other is not page and _alive(other) and view in other.Views:
            other.removeView(view)
    if view not in page.Views:
        page.addView(view)
