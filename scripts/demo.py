"""The main job on the bundled example (run by `make demo` under freecadcmd).

Builds the example roof (a doubly curved B-spline surface, 40 m x 30 m), tessellates it in the
core, traces a fan of straightest geodesics through its centre as parametric Geodesic objects
(B-spline edges on the exact surface), computes a geodesic pattern by each method (parallel transport,
evolution, piecewise evolution, level set, segmented level set) with its spacing statistics and a
two-family geodesic web with its nodes, developable panels along the parallel transport pattern
by the binormal and the tangent-developable method with their developments (gaps, overlaps,
offsets from the surface, isometry), checks the planks' admissibility in timber, nests them onto
stock boards, makes the TechDraw shop drawings, and writes out/demo/panels.dxf,
out/demo/schedule.csv, out/demo/report.json and out/demo/demo.FCStd and out/demo/report.txt.
"""

import json
import math
import os
import time

# FreeCAD, Part and the workbench's api are imported by run(), where a failure to import them is
# reported as any stage's is
App = Part = api = None

OUT = os.environ.get("GEOPAT_DEMO_OUT", os.path.join(os.getcwd(), "out", "demo"))
EDGE = 400.0  # mm, mesh edge length on the 40 m roof
ANGLES = [15.0 * k for k in range(12)]
PATTERN_WIDTH = 1500.0  # mm, the plank width
WEB_WIDTH = 2500.0  # mm, the beam spacing of the web
MATERIAL, THICKNESS = "Timber", 24.0  # the planks
KERF, STAGGER = 5.0, 1000.0  # the saw's kerf and the least offset between neighbouring joints (mm)


def main():
    t_start = time.perf_counter()
    os.makedirs(OUT, exist_ok=True)
    lines = []

    def say(text):
        print(text, flush=True)
        lines.append(text)

    doc = App.newDocument("GeodesicDemo")
    roof = api.make_example_roof(doc)
    face = roof.Shape.Face1
    say(
        "Geodesic Patterns demo: example roof %.0f m x %.0f m, area %.1f m2"
        % (face.BoundBox.XLength / 1000, face.BoundBox.YLength / 1000, face.Area / 1e6)
    )

    t0 = time.perf_counter()
    mesh = api.mesh_from_face(face, max_edge_length=EDGE)
    t_mesh = time.perf_counter() - t0
    angles = mesh.corner_angles().min(axis=1)
    good = float((angles >= math.radians(20)).mean())
    curv = mesh.curvature()
    say(
        "[1/9] tessellation: %d vertices, %d triangles, mean edge %.0f mm, %.2f%% of triangles with all "
        "angles >= 20 deg, smallest angle %.1f deg (%.3f s)"
        % (mesh.n_vertices, mesh.n_faces, mesh.mean_edge_length(), 100 * good, math.degrees(angles.min()), t_mesh)
    )
    say(
        "      Gaussian curvature from %.3g to %.3g 1/m2 (a dome and a saddle)"
        % (curv.gaussian.min() * 1e6, curv.gaussian.max() * 1e6)
    )

    t0 = time.perf_counter()
    geos = []
    for a in ANGLES:
        g = api.make_geodesic(
            roof, "Face1", uv=(0.5, 0.5), angle=a, length=100000.0, both_ways=True, name="Geodesic%03d" % int(a)
        )
        g.MaxEdgeLength = EDGE
        geos.append(g)
    for g in geos:  # object by object: the document's recompute prints a progress bar here
        g.recompute()
    t_geo = time.perf_counter() - t0
    say(
        "[2/9] fan of %d geodesics through the centre, both ways to the boundary (%.3f s with edges)"
        % (len(geos), t_geo)
    )
    say("      %-12s %8s %12s %10s %10s %14s" % ("object", "angle", "length mm", "stop", "crossings", "off surface mm"))
    for g in geos:
        edge = g.Shape.Edges[0]
        a, b = edge.FirstParameter, edge.LastParameter
        off = max(face.distToShape(Part.Vertex(edge.valueAt(a + (b - a) * k / 40.0)))[0] for k in range(41))
        say(
            "      %-12s %8.1f %12.1f %10s %10d %14.2e"
            % (g.Name, g.Angle.Value, g.TracedLength.Value, g.StopReason, g.Crossings, off)
        )

    t0 = time.perf_counter()
    say("[3/9] geodesic patterns at a width of %.0f mm, source through the centre along u" % PATTERN_WIDTH)
    say(
        "      %-20s %5s %7s %9s %9s %9s %8s %9s %8s  %s"
        % ("method", "rows", "pieces", "min mm", "max mm", "mean mm", "cv", "coverage", "seconds", "stop")
    )
    for method in api.PATTERN_METHODS:
        t1 = time.perf_counter()
        p = api.make_pattern(
            roof, "Face1", width=PATTERN_WIDTH, method=method, name="Pattern_" + method.replace(" ", "_")
        )
        p.MaxEdgeLength = EDGE
        p.recompute()
        say(
            "      %-20s %5d %7d %9.1f %9.1f %9.1f %8.4f %9.3f %8.3f  %s"
            % (
                method,
                p.Curves,
                p.Pieces,
                p.MinSpacing.Value,
                p.MaxSpacing.Value,
                p.MeanSpacing.Value,
                p.SpacingCV,
                p.Coverage,
                time.perf_counter() - t1,
                p.StopReason or "-",
            )
        )
    t1 = time.perf_counter()
    web = api.make_web(roof, "Face1", width=WEB_WIDTH, uv=(0.5, 0.5), source_angle=0.0, name="Web")
    web.MaxEdgeLength = EDGE
    web.recompute()
    say(
        "[4/9] two-family geodesic web at %.0f mm: %s curves, %d nodes, crossing angle %.2f deg (%.2f..%.2f), "
        "F = %.4g (%.3f s)"
        % (
            WEB_WIDTH,
            " + ".join(str(n) for n in web.CurvesPerFamily),
            web.Nodes,
            web.MeanCrossingAngle.Value,
            web.MinCrossingAngle.Value,
            web.MaxCrossingAngle.Value,
            web.FinalEnergy,
            time.perf_counter() - t1,
        )
    )
    say("[5/9] panels along the parallel transport pattern (1.5 m), and their developments")
    say(
        "      %-20s %6s %9s %11s %10s %10s %9s %7s %10s %11s %8s"
        % (
            "method",
            "panels",
            "gap mm",
            "overlap mm",
            "off mm",
            "mean mm",
            "twist",
            "splits",
            "len. err.",
            "straightness",
            "seconds",
        )
    )
    base = doc.getObject("Pattern_parallel_transport")
    for method in ("binormal", "tangent developable"):
        t1 = time.perf_counter()
        pan = api.make_panels(base, method=method, name="Panels_" + method.replace(" ", "_"))
        flat = api.make_flat_panels(pan, name="Flat_" + method.replace(" ", "_"))
        pan.recompute()
        flat.recompute()
        say(
            "      %-20s %6d %9.1f %11.1f %10.1f %10.2f %9.1e %7d %10.1e %11.1e %8.3f"
            % (
                method,
                pan.Panels,
                pan.MaxGap.Value,
                pan.MaxOverlap.Value,
                pan.MaxDeviation.Value,
                pan.MeanDeviation.Value,
                pan.MaxTwist,
                pan.Splits,
                flat.LengthError,
                flat.Straightness,
                time.perf_counter() - t1,
            )
        )
        g = pan.MaxGapAt
        say(
            "      %-20s largest gap at (%.0f, %.0f, %.0f) mm; flat: %d panels, %.1f m of planks, %.2f m2"
            % ("", g.x, g.y, g.z, flat.Panels, flat.TotalLength.Value / 1000, flat.FlatArea.Value / 1e6)
        )
    report = {
        "roof": {"x_m": face.BoundBox.XLength / 1000, "y_m": face.BoundBox.YLength / 1000, "area_m2": face.Area / 1e6},
        "patterns": [],
        "panels": [],
    }
    for method in api.PATTERN_METHODS:
        p = doc.getObject("Pattern_" + method.replace(" ", "_"))
        report["patterns"].append(
            {
                "method": method,
                "rows": p.Curves,
                "min": p.MinSpacing.Value,
                "max": p.MaxSpacing.Value,
                "mean": p.MeanSpacing.Value,
                "cv": p.SpacingCV,
                "coverage": p.Coverage,
            }
        )
    for method in ("binormal", "tangent developable"):
        pan = doc.getObject("Panels_" + method.replace(" ", "_"))
        report["panels"].append(
            {
                "method": method,
                "panels": pan.Panels,
                "max_gap": pan.MaxGap.Value,
                "max_overlap": pan.MaxOverlap.Value,
                "max_dev": pan.MaxDeviation.Value,
                "mean_dev": pan.MeanDeviation.Value,
                "splits": pan.Splits,
            }
        )
    # spacing along some curves of the parallel transport pattern the panels follow, for the report
    lsp = doc.getObject("Pattern_parallel_transport").Proxy.result
    report["spacing_profiles"] = [
        {"s": [float(x) for x in sp.s], "width": [float(x) for x in sp.width]} for sp in lsp.spacing[::4]
    ]

    t1 = time.perf_counter()
    pan = doc.getObject("Panels_binormal")
    flat = doc.getObject("Flat_binormal")
    adm = api.make_admissibility(pan, MATERIAL, thickness=THICKNESS)
    adm.recompute()
    adm.Table.recompute()
    rows = adm.Proxy.result.rows
    say(
        "[6/9] admissibility, %s %.0f mm (C = %.3f): %s; utilisation %.3f at most; admissible width %.0f mm; "
        "|K|max %.3g 1/m2 (rho_min %.1f m); bending %.1f, shear %.2f N/mm2 at most (%.3f s)"
        % (
            MATERIAL,
            THICKNESS,
            adm.MaterialConstant,
            "admissible" if adm.Admissible else "NOT admissible: " + ", ".join(adm.Failing),
            adm.MaxUtilisation,
            adm.AdmissibleWidth.Value,
            max(r.K_max for r in rows) * 1e6,
            min(r.rho_min for r in rows) / 1000,
            max(r.sigma_b for r in rows),
            max(r.tau for r in rows),
            time.perf_counter() - t1,
        )
    )
    report["admissibility"] = {
        "material": MATERIAL,
        "thickness": THICKNESS,
        "C": adm.MaterialConstant,
        "admissible": adm.Admissible,
        "max_utilisation": adm.MaxUtilisation,
        "admissible_width": adm.AdmissibleWidth.Value,
        "table": adm.Proxy.result.table(),
    }

    t1 = time.perf_counter()
    nest = api.make_nesting(flat, kerf=KERF, joint_stagger=STAGGER)  # the board: the catalogue's best
    nest.recompute()
    dxf = api.export_dxf(nest, os.path.join(OUT, "panels.dxf"), admissibility=adm)[0]
    csv_path = api.export_schedule(nest, os.path.join(OUT, "schedule.csv"), admissibility=adm)
    say(
        "[7/9] nesting (kerf %.0f mm, joints %.0f mm apart): %d planks cut into %d pieces on %d boards of the "
        "catalogue's best, %s; yield %.1f %% (at best %.1f %%, on %d boards, by area); wrote %s and %s (%.3f s)"
        % (
            KERF,
            STAGGER,
            pan.Panels,
            nest.Pieces,
            nest.Boards,
            nest.BoardUsed,
            100 * nest.Yield,
            100 * nest.MaxYield,
            nest.BoardsLowerBound,
            os.path.basename(dxf),
            os.path.basename(csv_path),
            time.perf_counter() - t1,
        )
    )
    report["nesting"] = {
        "board": nest.BoardUsed,
        "kerf": KERF,
        "stagger": STAGGER,
        "pieces": nest.Pieces,
        "boards": nest.Boards,
        "yield": nest.Yield,
        "boards_lower_bound": nest.BoardsLowerBound,
        "max_yield": nest.MaxYield,
    }

    doc.recompute()  # (what the stages above left touched: not the drawings' time)
    t1 = time.perf_counter()
    sd = api.make_shop_drawings(flat, project="Example roof", nesting=nest, admissibility=adm)
    doc.recompute()
    pages = list(sd.Pages)
    say(
        "[8/9] shop drawings: %d TechDraw pages (A3, planks at 1:%d, a schedule page), %d dimensions measured "
        "and checked against the planks (%.3f s); PDF and SVG are written by the GUI stage"
        % (len(pages), sd.Scale, 4 * sd.Planks, time.perf_counter() - t1)
    )
    report["pages"] = [p.Name for p in pages]
    # what each plank's dimensions read (the GUI stage finds them again in sheets.pdf)
    report["drawn"] = [
        {
            "id": d.split(" ", 1)[0],
            "page": next(k for k, p in enumerate(pages) if sd.PlankViews[i] in p.Views),
            "length": sd.LengthDimensions[i].getRawValue(),
            "width": sd.WidthDimensions[i].getRawValue(),
        }
        for i, d in enumerate(sd.Dimensions)
    ]
    path = os.path.join(OUT, "demo.FCStd")
    bad = [o.Name for o in doc.Objects if "Invalid" in o.State or "Error" in o.State]
    if bad:
        raise RuntimeError("objects failed to compute: %s" % ", ".join(bad))
    doc.saveAs(path)
    # every object recomputable: reopen the file, touch everything, recompute
    t1 = time.perf_counter()
    App.closeDocument(doc.Name)
    again = App.openDocument(path)
    for o in again.Objects:
        o.touch()
    again.recompute()
    failed = [o.Name for o in again.Objects if "Invalid" in o.State or "Error" in o.State]
    if failed:
        raise RuntimeError("objects failed to recompute after reopening: %s" % ", ".join(failed))
    say(
        "[9/9] saved %s (%d objects), reopened and recomputed every one of them (%.1f s)"
        % (path, len(again.Objects), time.perf_counter() - t1)
    )
    say("total %.2f s" % (time.perf_counter() - t_start))
    report["lines"] = lines
    report["seconds"] = time.perf_counter() - t_start
    with open(os.path.join(OUT, "report.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(OUT, "report.json"), "w") as f:
        json.dump(report, f, indent=1)


def run():
    """Runs main() once and ends the process: with status 0 when every stage passed, else with the
    failed stage's traceback on stderr and status 1. freecadcmd runs a script that raises on
    import a second time, as __main__, and reports only that run's error (which would then be
    another one, such as a file left by the first run): the process ends before it can."""
    import sys
    import traceback

    global App, Part, api
    try:
        import FreeCAD as App
        import Part

        from freecad.geodesic_patterns import api

        main()
    except BaseException:
        sys.stdout.flush()
        sys.stderr.write("demo failed:\n" + traceback.format_exc())
        sys.stderr.flush()
        os._exit(1)
    sys.stdout.flush()
    os._exit(0)


run()
