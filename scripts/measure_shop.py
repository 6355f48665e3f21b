"""Figures of the shop outputs on the bundled roof, printed as a table: how close the planks come
to the roof's edge (and how exactly their end cuts follow it), how far apart neighbouring joints are with and without a stagger, how many
shelves the pieces' lengths fill, and the laths of a geodesic web (their bow). The numbers the
README and the issue notes quote.

    make install && freecadcmd scripts/measure_shop.py
"""

import math

import FreeCAD as App
import numpy as np
import Part

from freecad.geodesic_patterns import api
from freecad.geodesic_patterns.compute import nesting, outlines
from freecad.geodesic_patterns.compute import panels


def border_distances(roof, pan, step=250.0):
    """Distances (mm) from points every ``step`` along the roof's outer edge to the nearest plank."""
    planks = Part.Compound(list(pan.Shape.Faces))
    pts = []
    for e in roof.Shape.Face1.OuterWire.Edges:
        pts += e.discretize(max(2, int(e.Length / step)))
    return np.array([planks.distToShape(Part.Vertex(p))[0] for p in pts])


def cut_offsets(roof, pan):
    """How far inside the roof's edge (mm; negative: hanging over it, in the tangent plane) the
    planks' outline points lie: those where a border cut made them, and the others."""
    cut, rest = [], []
    for p in pan.Proxy.panels_result(pan).panels:
        c, k = panels.cut_points(p)
        cut, rest = cut + c, rest + k
    face = roof.Shape.Face1
    return panels.border_offsets(face, cut), panels.border_offsets(face, rest)


def neighbour_joint_offsets(pan, nest):
    """For every two neighbouring planks, the offsets along the plank between a joint of one and
    a joint of the other (3D points on the centrelines, measured along the tangent)."""
    res = pan.Proxy.panels_result(pan)
    pieces = [p for b in nest.Proxy.nested_boards(nest) for p in b.pieces]
    joints = dict(nesting.joints_of(pieces, res.ids))
    pts = []
    for f, panel, pid in zip(res.flats, res.panels, res.ids):
        lo, fx, c = outlines.flat_outline(f)[:, 0].min(), f.centre[:, 0], np.asarray(panel.centre)
        here = []
        for x in joints[pid]:
            k = int(np.clip(np.searchsorted(fx, lo + x) - 1, 0, len(fx) - 2))
            t = (lo + x - fx[k]) / (fx[k + 1] - fx[k])
            here.append((c[k] + t * (c[k + 1] - c[k]), (c[k + 1] - c[k]) / np.linalg.norm(c[k + 1] - c[k])))
        pts.append(here)
    out = []
    for i, j in res.pairs:
        for a, _ in pts[i]:
            for b, t in pts[j]:
                if np.linalg.norm(a - b) < 3 * res.flats[j].max_width:
                    out.append(abs(float(np.dot(a - b, t))))
    return np.array(out)


def main():
    doc = App.newDocument("Measure")
    roof = api.make_example_roof(doc)
    print("shop outputs on the example roof (pattern width 1500 mm)")
    for method in ("parallel transport", "level set"):
        pat = api.make_pattern(roof, "Face1", width=1500.0, method=method, source_angle=0.0)
        pan = api.make_panels(pat)
        doc.recompute()
        d = border_distances(roof, pan)
        print(
            "  %-19s roof edge to the nearest plank: median %4.0f mm, 95th percentile %4.0f mm, max %4.0f mm "
            "(%d planks covering %.3f of it; the pattern's curves %.3f)"
            % (method, np.median(d), np.percentile(d, 95), d.max(), pan.Panels, pan.Coverage, pat.Coverage)
        )
        res = pan.Proxy.panels_result(pan)
        if res.border is not None:
            sizes = [
                "%.1f x %.2f m" % (np.ptp(o[:, 0]) / 1000, np.ptp(o[:, 1]) / 1000)
                for p, f in zip(res.panels, res.flats)
                if p.curve < 0 or p.curve >= len(res.pattern.curves)
                for o in [outlines.flat_outline(f)]
            ]
            inside = max(d.max for d in res.deviation)
            print(
                "  %-19s border rows: %d planks (%s), %d left out in part (a ruling %.0f mm off the roof; the planks "
                "%.0f mm at most)"
                % (
                    "",
                    res.border.added,
                    ", ".join(sizes) or "none",
                    res.border.left_out,
                    res.border.largest_offset_left_out,
                    inside,
                )
            )
        on_cut, other = cut_offsets(roof, pan)
        print(
            "  %-19s border cuts: %d outline points within %.1e mm of the roof's edge; of all %d outline points none "
            "hangs over it by more than %.1e mm"
            % (
                "",
                len(on_cut),
                np.abs(on_cut).max(),
                len(on_cut) + len(other),
                max(0.0, -min(on_cut.min(), other.min())),
            )
        )
        if method == "parallel transport":
            flat = api.make_flat_panels(pan)
            nest = api.make_nesting(flat, board_length=6000.0, board_width=2000.0, kerf=5.0)
            for stagger in (0.0, 1000.0):
                nest.JointStagger = stagger
                doc.recompute()
                o = neighbour_joint_offsets(pan, nest)
                print(
                    "  joints staggered by %4.0f mm: %3d pieces on %3d boards of 6 x 2 m; neighbouring joint pairs "
                    "within 500 mm: %3d, closest %4.0f mm"
                    % (stagger, nest.Pieces, nest.Boards, (o < 500).sum(), o.min())
                )
            nest.Board, nest.JointStagger = "Large-format panel 6000 x 3100", 1000.0
            doc.recompute()
            pieces = [p for b in nest.Proxy.nested_boards(nest) for p in b.pieces]
            shelves = sum(p.length + 5.0 for p in pieces) / (6000.0 - 5.0)
            print(
                "  on 6 x 3.1 m boards: %d pieces on %d boards, yield %.3f (area bound %.3f on %d); their lengths "
                "fill %.1f shelves, %d boards of two"
                % (
                    nest.Pieces,
                    nest.Boards,
                    nest.Yield,
                    nest.MaxYield,
                    nest.BoardsLowerBound,
                    shelves,
                    math.ceil(shelves / 2),
                )
            )
    web = api.make_web(roof, "Face1", width=2500.0)
    web.MaxEdgeLength = 1200.0
    laths = api.make_gridshell_laths(web, lath_width=60.0)
    doc.recompute()
    shell = laths.Proxy.gridshell(laths)
    longest = max(shell.laths, key=lambda lath: lath.bow)
    print(
        "  gridshell laths of a web at 2500 mm (mesh 1200 mm): %d laths, %d nodes, %.0f m in all; largest bow %.0f mm "
        "(lath %s, %.0f m long)"
        % (laths.Laths, laths.Nodes, laths.TotalLength.Value / 1000, shell.max_bow, longest.id, longest.length / 1000)
    )
    App.closeDocument(doc.Name)


main()
