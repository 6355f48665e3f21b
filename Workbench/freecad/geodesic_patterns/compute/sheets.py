"""Where the flat planks go on the shop drawings' sheets: the scale, the planks of each sheet and
each plank's place on it. Headless and pure (numbers in, numbers out); the document objects that
draw it are in features/drawings.py."""

import math
from dataclasses import dataclass

# the landscape sheets of the workbench's own TechDraw templates (Resources/templates, written by
# scripts/make_templates.py): file, width and height in mm
SHEETS = {
    "A3": ("A3_Landscape_GeodesicPatterns.svg", 420.0, 297.0),
    "A1": ("A1_Landscape_GeodesicPatterns.svg", 841.0, 594.0),
}
# the fields of their title block (freecad:editable names), every one filled on every sheet
TITLE_FIELDS = (
    "project",
    "drawing_number",
    "title",
    "material",
    "size",
    "sheet",
    "scale",
    "count",
    "date",
    "boards",
    "utilisation",
    "author",
)
STANDARD_SCALES = (1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000)
MARGIN, TITLE_BLOCK_HEIGHT, ROW_EXTRA = 20.0, 62.0, 16.0
# left of each plank: room for its ID; right of it: its width's dimension
LEFT_ROOM, RIGHT_ROOM = 5.0, 10.0


def choose_scale(longest, usable, widest=0.0, usable_height=math.inf):
    """The smallest standard scale denominator at which `longest` (mm) fits in `usable` (mm) and a
    row of `widest` (mm, with its dimension's room) in `usable_height`; ValueError when not even
    1:2000 does."""
    for s in STANDARD_SCALES:
        if longest / s <= usable and widest / s + ROW_EXTRA <= usable_height:
            return s
    raise ValueError(
        "a plank of %.0f x %.0f mm does not fit on the sheet at 1:%d (%.0f x %.0f mm of room): choose a larger "
        "sheet size" % (longest, widest, STANDARD_SCALES[-1], usable, usable_height)
    )


@dataclass(frozen=True)
class PlankPlace:
    """One plank on a sheet: the sheet (0: the first), and the centre of its view in page mm."""

    sheet: int
    x: float
    y: float


@dataclass(frozen=True)
class SheetLayout:
    """The planks' sheets: size, scale denominator, planks a sheet, and each plank's place.
    ``sheets`` counts the plank sheets; the schedule has a sheet of its own after them."""

    size: str
    width: float
    height: float
    scale: int
    rows_per_sheet: int
    places: tuple

    @property
    def sheets(self):
        return (len(self.places) + self.rows_per_sheet - 1) // self.rows_per_sheet

    @property
    def template(self):
        return SHEETS[self.size][0]


def layout(lengths, widths, size="A3", scale=0, label_height=0.0):
    """The sheets for planks of overall ``lengths`` and ``widths`` (mm, in order): one scale for
    all (``scale``, the denominator, or 0: the smallest standard one at which the longest plank
    fits the sheet's width), as many rows a sheet as fit above the title block. A row is as tall
    as the widest plank at that scale, or as its label (``label_height``, page mm) where that is
    taller, and the dimensions' room above and below."""
    if size not in SHEETS:
        raise ValueError("unknown sheet size %r: use one of %s" % (size, ", ".join(SHEETS)))
    lengths, widths = [float(v) for v in lengths], [float(v) for v in widths]
    if not lengths or len(lengths) != len(widths):
        raise ValueError(
            "the layout needs one length and one width for each plank (got %d and %d)" % (len(lengths), len(widths))
        )
    if not all(math.isfinite(v) and v > 0 for v in lengths + widths):
        raise ValueError("plank sizes must be positive and finite (a plank has no length or width)")
    _, w, h = SHEETS[size]
    room = h - MARGIN - TITLE_BLOCK_HEIGHT
    usable = w - 2 * MARGIN - LEFT_ROOM - RIGHT_ROOM
    fits = choose_scale(max(lengths), usable, max(widths), room)
    if not (isinstance(scale, int) and scale >= 0):
        raise ValueError("the drawing scale must be a whole denominator >= 0 (0: automatic; got %r)" % (scale,))
    if scale and scale < fits:
        raise ValueError(
            "at 1:%d the longest plank (%.0f mm) does not fit on the %s sheet (%.0f mm of room): use 1:%d or more, "
            "0 (automatic) or a larger sheet size" % (scale, max(lengths), size, usable, fits)
        )
    scale = scale or fits
    row = max(max(widths) / scale, float(label_height)) + ROW_EXTRA
    rows = int(room // row)
    places = tuple(
        PlankPlace(i // rows, MARGIN + LEFT_ROOM + 0.5 * length / scale, h - MARGIN - (i % rows + 0.5) * row)
        for i, length in enumerate(lengths)
    )
    return SheetLayout(size, w, h, scale, rows, places)
