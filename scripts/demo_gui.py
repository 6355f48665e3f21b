"""The demo's GUI stage (run by `make demo` under Xvfb after scripts/demo.py): opens
out/demo/demo.FCStd, writes the shop drawings as out/demo/sheets.pdf (and an SVG per page in
out/demo/sheets/), renders the panels on the roof and the flat layout, and writes
out/demo/report.html with the figures of out/demo/report.json. Progress goes to
out/demo/gui_stage.log, which `make demo` prints.
"""

import html
import json
import os
import time
import traceback

OUT = os.environ.get("GEOPAT_DEMO_OUT", os.path.join(os.getcwd(), "out", "demo"))


def log(text):
    with open(os.path.join(OUT, "gui_stage.log"), "a") as f:
        f.write(text + "\n")


def spacing_svg(profiles, width_mm, w=760, h=260):
    """A plot of the spacing along some curves (mm against m of arc length), as inline SVG."""
    pts = [(s, y) for p in profiles for s, y in zip(p["s"], p["width"]) if y == y]
    if not pts:
        return "<p>(no spacing measured)</p>"
    smax = max(s for s, _ in pts) or 1.0
    ylo, yhi = min(min(y for _, y in pts), width_mm) * 0.95, max(max(y for _, y in pts), width_mm) * 1.05
    X = lambda s: 50 + (w - 70) * s / smax  # noqa: E731
    Y = lambda y: h - 30 - (h - 50) * (y - ylo) / (yhi - ylo)  # noqa: E731
    colours = ["#1f5fbf", "#d9541a", "#2e9d4a", "#8a3fbf", "#b38a00", "#0f8c8c", "#bf1f5f", "#555555"]
    out = [
        '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">'
        % (w, h),
        '<rect x="50" y="20" width="%d" height="%d" fill="none" stroke="#999"/>' % (w - 70, h - 50),
    ]
    out.append(
        '<line x1="50" x2="%d" y1="%.1f" y2="%.1f" stroke="#444" stroke-dasharray="4 3"/>'
        % (w - 20, Y(width_mm), Y(width_mm))
    )
    out.append('<text x="%d" y="%.1f">W = %.0f</text>' % (w - 90, Y(width_mm) - 4, width_mm))
    for k, p in enumerate(profiles):
        seg = ["%.1f,%.1f" % (X(s), Y(y)) for s, y in zip(p["s"], p["width"]) if y == y]
        if len(seg) > 1:
            out.append(
                '<polyline fill="none" stroke="%s" stroke-width="1.5" points="%s"/>'
                % (colours[k % len(colours)], " ".join(seg))
            )
    for t in range(5):
        yv = ylo + (yhi - ylo) * t / 4
        out.append('<text x="4" y="%.1f">%.0f</text>' % (Y(yv) + 4, yv))
        sv = smax * t / 4
        out.append('<text x="%.1f" y="%d">%.0f m</text>' % (X(sv) - 10, h - 10, sv / 1000))
    out.append('<text x="50" y="14">spacing between neighbouring curves (mm) along the curve</text></svg>')
    return "\n".join(out)


def table(rows, head=True):
    out = ["<table>"]
    for i, r in enumerate(rows):
        tag = "th" if head and i == 0 else "td"
        out.append("<tr>" + "".join("<%s>%s</%s>" % (tag, html.escape(str(c)), tag) for c in r) + "</tr>")
    return "\n".join(out + ["</table>"])


def write_report(rep, files):
    pr = [["Method", "Rows", "Min mm", "Max mm", "Mean mm", "CV", "Coverage"]]
    for p in rep["patterns"]:
        pr.append(
            [
                p["method"],
                p["rows"],
                "%.0f" % p["min"],
                "%.0f" % p["max"],
                "%.0f" % p["mean"],
                "%.4f" % p["cv"],
                "%.3f" % p["coverage"],
            ]
        )
    pa = [
        [
            "Method",
            "Panels",
            "Largest gap mm",
            "Largest overlap mm",
            "Largest offset mm",
            "Mean offset mm",
            "Rulings left out",
        ]
    ]
    for p in rep["panels"]:
        pa.append(
            [
                p["method"],
                p["panels"],
                "%.1f" % p["max_gap"],
                "%.1f" % p["max_overlap"],
                "%.1f" % p["max_dev"],
                "%.2f" % p["mean_dev"],
                p["splits"],
            ]
        )
    a, n = rep["admissibility"], rep["nesting"]
    body = """<!doctype html><html><head><meta charset="utf-8"><title>Geodesic Patterns: example roof</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}table{border-collapse:collapse;
margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;font-size:13px}th{background:#eee}img{max-width:100%%;
border:1px solid #ddd}pre{background:#f6f6f6;padding:1em;font-size:12px;overflow-x:auto}</style></head><body>
<h1>Geodesic Patterns: the example roof</h1>
<p>Roof %.0f m &times; %.0f m, %.0f m&sup2;. Whole chain in %.1f s (scripts/demo.py) plus the GUI stage.</p>
<h2>Panels on the surface</h2><img src="panels.png" alt="panels on the roof">
<h2>Patterns: spacing</h2>%s
<h3>Spacing along the curves (parallel transport pattern, every fourth pair)</h3>%s
<h2>Panels: gaps and offsets</h2>%s
<h2>Admissibility</h2><p>%s, %.0f mm, C = %.3f: <b>%s</b>; largest utilisation %.3f; admissible width
%.0f mm.</p>%s
<h2>Flat layout</h2><img src="flat.png" alt="flat panels">
<h2>Nesting</h2><p>%d pieces on %d boards, %s (kerf %.0f mm, joints at least %.0f mm apart): material yield %.1f %% (at best %.1f %% on %d boards, by area).</p>
<h2>Files</h2><ul>%s</ul>
<h2>Report</h2><pre>%s</pre></body></html>""" % (
        rep["roof"]["x_m"],
        rep["roof"]["y_m"],
        rep["roof"]["area_m2"],
        rep["seconds"],
        table(pr),
        spacing_svg(rep["spacing_profiles"], rep["patterns"][0]["mean"] if False else 1500.0),
        table(pa),
        html.escape(a["material"]),
        a["thickness"],
        a["C"],
        "admissible" if a["admissible"] else "not admissible",
        a["max_utilisation"],
        a["admissible_width"],
        table(a["table"]),
        n["pieces"],
        n["boards"],
        html.escape(n["board"]),
        n["kerf"],
        n["stagger"],
        100 * n["yield"],
        100 * n["max_yield"],
        n["boards_lower_bound"],
        "".join('<li><a href="%s">%s</a></li>' % (html.escape(f), html.escape(f)) for f in files),
        html.escape("\n".join(rep["lines"])),
    )
    with open(os.path.join(OUT, "report.html"), "w") as f:
        f.write(body)


def check_sheets(pdf, drawn):
    """Reads sheets.pdf back (pdftotext, page by page) and refuses it unless each plank's page shows
    its ID, its overall length and its width as the model's dimensions read them (whole mm)."""
    import subprocess

    texts = {}
    wrong = []
    for d in drawn:
        k = d["page"]
        if k not in texts:
            texts[k] = subprocess.run(
                ["pdftotext", "-layout", "-f", str(k + 1), "-l", str(k + 1), pdf, "-"],
                check=True,
                capture_output=True,
                text=True,
            ).stdout
        words = texts[k].split()
        for what, value in (("id", d["id"]), ("length", "%.0f" % d["length"]), ("width", "%.0f" % d["width"])):
            if value not in words:
                wrong.append("%s: its %s %s is not on page %d" % (d["id"], what, value, k + 1))
    if wrong:
        raise RuntimeError("sheets.pdf does not show the model's dimensions:\n  " + "\n  ".join(wrong))
    return len(drawn)


def run():
    import FreeCAD as App
    import FreeCADGui as Gui

    t0 = time.perf_counter()
    try:
        # FreeCAD 1.1 animates a change of view: a picture taken right after shows the camera on its way
        # (the setting is the user's, but the stage ends by os._exit, which does not save it)
        App.ParamGet("User parameter:BaseApp/Preferences/View").SetBool("UseNavigationAnimations", False)
        from freecad.geodesic_patterns import api

        with open(os.path.join(OUT, "report.json")) as f:
            rep = json.load(f)
        doc = App.openDocument(os.path.join(OUT, "demo.FCStd"))
        pages = [doc.getObject(n) for n in rep["pages"]]
        view = Gui.ActiveDocument.ActiveView
        show = {"Panels_binormal"}  # (the roof under them would flicker through)
        for o in doc.Objects:
            if getattr(o, "ViewObject", None) is not None and not o.TypeId.startswith("TechDraw::"):
                o.ViewObject.Visibility = o.Name in show
        pan = doc.getObject("Panels_binormal")
        pan.ViewObject.Proxy.updateData(pan, "PanelDeviation")  # blue on the surface to red at the largest offset
        view.viewIsometric()
        Gui.SendMsgToActiveView("ViewFit")
        Gui.updateGui()
        view.saveImage(os.path.join(OUT, "panels.png"), 1400, 900, "White")
        for o in doc.Objects:
            if getattr(o, "ViewObject", None) is not None and not o.TypeId.startswith("TechDraw::"):
                o.ViewObject.Visibility = o.Name == "Flat_binormal"
        view.viewTop()
        Gui.SendMsgToActiveView("ViewFit")
        Gui.updateGui()
        view.saveImage(os.path.join(OUT, "flat.png"), 1400, 1000, "White")
        log("[gui 1/3] pictures: panels.png (the panels on the roof), flat.png (the flat layout)")
        files = api.export_pages(pages, os.path.join(OUT, "sheets"))
        pdf = os.path.join(OUT, "sheets.pdf")
        os.replace(os.path.join(OUT, "sheets", "sheets.pdf"), pdf)
        checked = check_sheets(pdf, rep["drawn"])
        log(
            "[gui 2/3] shop drawings: %s (%d pages, %.0f kB; every one of its %d planks shows its ID, length and "
            "width as the model's dimensions read them) and %d SVG pages in sheets/"
            % (
                os.path.basename(pdf),
                len(pages),
                os.path.getsize(pdf) / 1024,
                checked,
                len([f for f in files if f.endswith(".svg")]),
            )
        )
        write_report(
            rep, ["demo.FCStd", "panels.dxf", "sheets.pdf", "schedule.csv", "report.txt", "panels.png", "flat.png"]
        )
        log("[gui 3/3] report.html (%.1f s for the GUI stage)" % (time.perf_counter() - t0))
    except BaseException:
        log("GUI stage failed:\n" + traceback.format_exc())
        os._exit(1)
    log("GUI stage: done")
    os._exit(0)


from PySide import QtCore  # noqa: E402

QtCore.QTimer.singleShot(500, run)
