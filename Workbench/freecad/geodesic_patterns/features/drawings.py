"""TechDraw shop drawings: the flat planks laid out on pages from FreeCAD's ISO 7200 templates
(A3 or A1, title block filled in: project, material, sheet n of m, scale), each plank with its
ID (page text), its overall length and width dimensioned and its ruling marks and centreline,
and a schedule page. The
views follow the panels when they change (per-plank source objects are parametric); when the
number of panels changes, make the drawings again. PDF and SVG need the GUI (TechDrawGui).
"""

import datetime
import os

import FreeCAD as App

from ..compute import export, panels
from .base import Feature, add_property

TEMPLATE_DIR = os.path.join(App.getResourceDir(), "Mod", "TechDraw", "Templates")
TEMPLATES = {"A3": ("A3_Landscape_ISO7200TD.svg", 420.0, 297.0), "A1": ("A1_Landscape_ISO7200TD.svg", 841.0, 594.0)}
STANDARD_SCALES = (1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000)
MARGIN, TITLE_BLOCK_HEIGHT, ROW_EXTRA = 20.0, 62.0, 16.0
PX_PER_MM = 96 / 25.4  # spreadsheet cell sizes are in pixels at 96 dpi on a TechDraw page


class FlatPanelPiece(Feature):
    """One flat plank of a FlatPanels object, at the origin along +X: the source of its view."""

    TYPE = "GeodesicPatterns::FlatPanelPiece"

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Source", "Plank", "The FlatPanels object")
        add_property(obj, "App::PropertyInteger", "Index", "Plank", "Which plank (0: the first)")
        add_property(obj, "App::PropertyString", "PanelID", "Plank", "Its ID", read_only=True)
        add_property(obj, "App::PropertyLength", "PlankLength", "Plank", "Overall length", read_only=True)
        add_property(obj, "App::PropertyLength", "PlankWidth", "Plank", "Overall width", read_only=True)

    def execute(self, obj):
        import Part

        src = obj.Source
        res = src.Source.Proxy.panels_result(src.Source)
        if not 0 <= obj.Index < len(res.flats):
            raise ValueError("plank %d does not exist any more: make the shop drawings again" % obj.Index)
        f, pid = res.flats[obj.Index], res.ids[obj.Index]
        # the ID goes on the page as text: outline text would cost the hidden-line projection dearly
        outlines, centres, rulings, _, _ = panels.flat_layout([f], [pid], 0.0, texts=False)
        shape = Part.Compound(outlines + centres + rulings)
        bb = outlines[0].BoundBox
        shape.translate(App.Vector(-bb.XMin, -bb.YMin, 0))
        obj.Shape = shape
        obj.PanelID = pid
        obj.PlankLength, obj.PlankWidth = bb.XLength, bb.YLength


def choose_scale(longest, usable):
    """The smallest standard scale denominator at which `longest` (mm) fits in `usable` (mm)."""
    for s in STANDARD_SCALES:
        if longest / s <= usable:
            return s
    return STANDARD_SCALES[-1]


def _view_vertices(view):
    pts, i = [], 0
    while True:
        try:
            pts.append(view.getVertexByIndex(i).Point)
        except Exception:
            return pts
        i += 1


def _dimension(doc, page, view, kind, a, b, name):
    d = doc.addObject("TechDraw::DrawViewDimension", name)
    d.Type = kind
    d.MeasureType = "Projected"
    d.References2D = [(view, "Vertex%d" % a), (view, "Vertex%d" % b)]
    d.FormatSpec = "%.0f"
    page.addView(d)
    return d


def _template(doc, page, size, texts):
    tpl = doc.addObject("TechDraw::DrawSVGTemplate", page.Name + "Template")
    tpl.Template = os.path.join(TEMPLATE_DIR, TEMPLATES[size][0])
    page.Template = tpl
    et = tpl.EditableTexts
    for k, v in texts.items():
        if k in et:
            et[k] = v
    tpl.EditableTexts = et
    return tpl


def make_shop_drawings(flat_obj, project="Geodesic Patterns", size="A3", material="", schedule_rows=None, doc=None):
    """Pages of the flat planks of a FlatPanels object and a schedule page. Returns (pages,
    schedule_sheet). ``schedule_rows``: rows as export.schedule_rows gives them (default: made
    from the panels alone)."""
    import Part  # noqa: F401  (TechDraw needs Part loaded)
    import TechDraw  # noqa: F401

    if size not in TEMPLATES:
        raise ValueError("unknown sheet size %r: use one of %s" % (size, ", ".join(TEMPLATES)))
    if flat_obj is None or not hasattr(flat_obj, "LabelPositions"):
        raise ValueError("shop drawings need a FlatPanels object")
    doc = doc or flat_obj.Document
    res = flat_obj.Source.Proxy.panels_result(flat_obj.Source)
    _, page_w, page_h = TEMPLATES[size]
    group = doc.addObject("App::DocumentObjectGroup", "ShopDrawingPlanks")
    pieces = []
    for i in range(len(res.flats)):
        p = doc.addObject("Part::FeaturePython", "Plank_%s" % res.ids[i])
        FlatPanelPiece(p)
        p.Source, p.Index = flat_obj, i
        if App.GuiUp:
            p.ViewObject.Visibility = False
        group.addObject(p)
        pieces.append(p)
    doc.recompute()
    longest = max(p.PlankLength.Value for p in pieces)
    widest = max(p.PlankWidth.Value for p in pieces)
    scale = choose_scale(longest, page_w - 2 * MARGIN - 10.0)
    row = widest / scale + ROW_EXTRA
    rows_per_page = max(1, int((page_h - MARGIN - TITLE_BLOCK_HEIGHT) // row))
    n_pages = (len(pieces) + rows_per_page - 1) // rows_per_page + 1  # + the schedule
    today = datetime.date.today().strftime("%d/%m/%Y")
    common = {
        "AUTHOR_NAME": "Geodesic Patterns",
        "FreeCAD_DRAWING": project,
        "PN": project,
        "FC-DATE": today,
        "SI-1": ("Material: %s" % material) if material else "",
        "SI-2": "Panels: %d" % len(pieces),
        "FC-SI": size,
    }
    pages = []
    for k in range(0, len(pieces), rows_per_page):
        chunk = pieces[k : k + rows_per_page]
        page = doc.addObject("TechDraw::DrawPage", "Sheet%d" % (len(pages) + 1))
        texts = dict(
            common,
            DRAWING_TITLE="Planks %s to %s" % (chunk[0].PanelID, chunk[-1].PanelID),
            **{
                "FC-SH": "%d / %d" % (len(pages) + 1, n_pages),
                "FC-SC": "1:%d" % scale,
                "DN": "GP-%02d" % (len(pages) + 1),
            },
        )
        _template(doc, page, size, texts)
        views = []
        for j, p in enumerate(chunk):
            v = doc.addObject("TechDraw::DrawViewPart", "View_%s" % p.PanelID)
            page.addView(v)
            v.Source = [p]
            v.Direction = App.Vector(0, 0, 1)
            v.XDirection = App.Vector(1, 0, 0)
            v.ScaleType = "Custom"
            v.Scale = 1.0 / scale
            v.X = MARGIN + 5.0 + 0.5 * p.PlankLength.Value / scale
            v.Y = page_h - MARGIN - (j + 0.5) * row
            views.append((v, p))
        doc.recompute()
        for v, p in views:  # overall length and width, between the outline's extreme vertices
            pts = _view_vertices(v)
            if len(pts) < 3:
                continue
            xs = [q.x for q in pts]
            ys = [q.y for q in pts]
            a, b = xs.index(min(xs)), xs.index(max(xs))
            top = ys.index(max(ys))
            bottom = min(range(len(pts)), key=lambda i: (round(ys[i] - min(ys), 6), abs(xs[i] - xs[top])))
            # the length's text below the plank, the width's beyond its right end (page mm, from the view's centre)
            d = _dimension(doc, page, v, "DistanceX", a, b, "Length_%s" % p.PanelID)
            d.X, d.Y = 0.0, -(0.5 * p.PlankWidth.Value / scale + 5.0)
            d = _dimension(doc, page, v, "DistanceY", bottom, top, "Width_%s" % p.PanelID)
            d.X, d.Y = 0.5 * p.PlankLength.Value / scale + 8.0, 0.0
            label = doc.addObject("TechDraw::DrawViewAnnotation", "Label_%s" % p.PanelID)
            label.Text = [p.PanelID]
            label.TextSize = 5.0
            page.addView(label)
            label.X = float(v.X) - 0.5 * p.PlankLength.Value / scale + 14.0  # inside its start
            label.Y = float(v.Y)
        pages.append(page)
    # the schedule
    sheet = doc.addObject("Spreadsheet::Sheet", "Schedule")
    rows = [export.SCHEDULE_HEADER] + (schedule_rows or export.schedule_rows(res.ids, res.flats, material=material))
    row_h, text = (7.0, 10.0) if size == "A3" else (12.0, 17.0)  # TextSize renders at about a third
    col_w = (page_w - 2 * MARGIN - 20.0) / len(export.SCHEDULE_HEADER)
    for i, r in enumerate(rows):
        sheet.setRowHeight(str(i + 1), int(round(row_h * PX_PER_MM)))
        for j, value in enumerate(r):
            sheet.set("%s%d" % (chr(ord("A") + j), i + 1), "'" + str(value))
    for j in range(len(export.SCHEDULE_HEADER)):
        sheet.setColumnWidth(chr(ord("A") + j), int(round(col_w * PX_PER_MM)))
    sheet.recompute()
    page = doc.addObject("TechDraw::DrawPage", "Sheet%d" % (len(pages) + 1))
    _template(
        doc,
        page,
        size,
        dict(
            common,
            DRAWING_TITLE="Schedule of planks",
            **{"FC-SH": "%d / %d" % (n_pages, n_pages), "FC-SC": "-", "DN": "GP-%02d" % n_pages},
        ),
    )
    table = doc.addObject("TechDraw::DrawViewSpreadsheet", "ScheduleTable")
    table.Source = sheet
    table.CellStart = "A1"
    table.CellEnd = "%s%d" % (chr(ord("A") + len(export.SCHEDULE_HEADER) - 1), len(rows))
    table.TextSize = text
    page.addView(table)
    # fit the table above the title block
    height = len(rows) * row_h
    room = page_h - MARGIN - TITLE_BLOCK_HEIGHT - 5.0
    table.Scale = min(1.0, room / height)
    table.X, table.Y = page_w / 2, page_h - MARGIN - 0.5 * height * table.Scale
    pages.append(page)
    doc.recompute()
    return pages, sheet
