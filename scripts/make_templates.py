"""Writes the shop drawings' own TechDraw templates, Resources/templates/<size>_Landscape_GeodesicPatterns.svg
(A3 and A1), from one title block, so that the drawings depend on no template FreeCAD bundles (FreeCAD
1.0 dropped the ISO 7200 ones that 0.20 had). Run it after changing the title block:

    python3 scripts/make_templates.py

The frame leaves 20 mm at the left (filing margin) and 10 mm elsewhere, as ISO 5457 does; the title
block is 180 x 60 mm in the bottom right corner. Each field the drawings fill is a text element with
freecad:editable="<name>" in absolute page coordinates (TechDraw allows no transform on them); the
names are compute.sheets.TITLE_FIELDS. A test checks that the committed files are what this writes."""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Workbench"))

from freecad.geodesic_patterns.compute import sheets  # noqa: E402

FONT = "DejaVu Sans"
BLOCK_W, BLOCK_H, ROW = 180.0, 60.0, 12.0
# the title block's cells: (row, x from the block's left, width, label, field)
CELLS = (
    (0, 0, 110, "Project", "project"),
    (0, 110, 70, "Drawing number", "drawing_number"),
    (1, 0, 180, "Title", "title"),
    (2, 0, 110, "Material", "material"),
    (2, 110, 20, "Size", "size"),
    (2, 130, 25, "Sheet", "sheet"),
    (2, 155, 25, "Scale", "scale"),
    (3, 0, 110, "Pieces", "count"),
    (3, 110, 70, "Date", "date"),
    (4, 0, 70, "Boards", "boards"),
    (4, 70, 40, "Utilisation", "utilisation"),
    (4, 110, 70, "Made by", "author"),
)


def template(size):
    """The SVG text of the template of sheet ``size`` ("A3" or "A1")."""
    w, h = sheets.SHEETS[size][1:]
    x0, y0 = w - 10.0 - BLOCK_W, h - 10.0 - BLOCK_H
    lines = [
        '<?xml version="1.0" encoding="UTF-8" standalone="no"?>',
        "<!-- Geodesic Patterns shop drawing template, %s landscape; written by scripts/make_templates.py -->" % size,
        '<svg xmlns="http://www.w3.org/2000/svg" version="1.1"',
        '  xmlns:freecad="http://www.freecadweb.org/wiki/index.php?title=Svg_Namespace"',
        '  width="%gmm" height="%gmm" viewBox="0 0 %g %g">' % (w, h, w, h),
        '  <g id="frame" style="fill:none;stroke:#000000;stroke-width:0.5">',
        '    <rect x="20" y="10" width="%g" height="%g"/>' % (w - 30.0, h - 20.0),
        '    <rect x="%g" y="%g" width="%g" height="%g"/>' % (x0, y0, BLOCK_W, BLOCK_H),
        "  </g>",
        '  <g id="cells" style="fill:none;stroke:#000000;stroke-width:0.25">',
    ]
    for r in range(1, int(BLOCK_H / ROW)):
        lines.append('    <path d="M %g,%g h %g"/>' % (x0, y0 + r * ROW, BLOCK_W))
    for row, x, _width, _label, _field in CELLS:
        if x > 0:
            lines.append('    <path d="M %g,%g v %g"/>' % (x0 + x, y0 + row * ROW, ROW))
    lines += [
        "  </g>",
        '  <g id="labels" style="font-size:2.5px;font-family:%s;fill:#000000">' % FONT,
    ]
    for row, x, _width, label, _field in CELLS:
        lines.append('    <text x="%g" y="%g">%s</text>' % (x0 + x + 1.5, y0 + row * ROW + 3.5, label))
    lines += [
        "  </g>",
        "  <!-- freecad:editable fields use absolute coordinates: TechDraw allows no transform on them -->",
        '  <g id="fields" style="font-size:4.5px;font-family:%s;fill:#000000">' % FONT,
    ]
    for row, x, _width, _label, field in CELLS:
        lines.append(
            '    <text freecad:editable="%s" x="%g" y="%g"><tspan> </tspan></text>'
            % (field, x0 + x + 1.5, y0 + row * ROW + 9.5)
        )
    lines += ["  </g>", "</svg>", ""]
    assert sorted(c[4] for c in CELLS) == sorted(sheets.TITLE_FIELDS)
    return "\n".join(lines)


def main():
    folder = os.path.join(HERE, "..", "Resources", "templates")
    os.makedirs(folder, exist_ok=True)
    for size in sheets.SHEETS:
        path = os.path.join(folder, sheets.SHEETS[size][0])
        with open(path, "w") as f:
            f.write(template(size))
        print(path)


if __name__ == "__main__":
    main()
