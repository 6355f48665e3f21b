"""Runs inside a real FreeCAD window (under Xvfb): recomputes a level-set pattern on the roof
(MaxEdgeLength 250 mm, 60 iterations: issue 13's case) while a 20 ms timer beats, first with
FreeCAD's own progress indicator (as before), then with the workbench's progress dialog (the
computation in a worker thread), then with a new tessellation, then panels along it, their
nesting, a curvature analysis and a shortest geodesic on fine new tessellations, and records
the longest time the window went without processing events in each; then presses the pattern's
dialog's Cancel inside an iteration, a tessellation and a factorisation. Writes
$GEOPAT_GUI_OUT/result.json. Launched by test_gui_responsive.py."""

import json
import os
import time
import traceback

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore

OUT = os.environ["GEOPAT_GUI_OUT"]
result = {}
beats = []


def beat():
    beats.append(time.monotonic())


def timed_recompute(doc, obj):
    """Recomputes obj; (seconds, the longest gap between two beats in it, the beats in it: the
    times the window processed its events, the thread the computation ran in)."""
    from freecad.geodesic_patterns.gui import progress

    obj.touch()
    beats.clear()
    progress.LAST = None
    t0 = time.monotonic()
    doc.recompute()
    t1 = time.monotonic()
    inside = [b for b in beats if t0 <= b <= t1]
    marks = [t0] + inside + [t1]
    thread = progress.LAST.computed_in if progress.LAST else None
    return t1 - t0, max(b - a for a, b in zip(marks, marks[1:])), len(inside), thread


def run():
    try:
        import freecad.geodesic_patterns as gp
        from freecad.geodesic_patterns import api
        from freecad.geodesic_patterns.gui import progress

        Gui.activateWorkbench("GeodesicPatternsWorkbench")
        timer = QtCore.QTimer()
        timer.timeout.connect(beat)
        timer.start(20)
        doc = App.newDocument("Responsive")
        roof = api.make_example_roof(doc)
        pat = api.make_pattern(roof, "Face1", width=1500.0, method="level set")
        pat.MaxEdgeLength = 250.0
        pat.MaxIterations = 60
        doc.recompute()  # the tessellation and the heat solver, cached for the runs below
        factory = gp.progress_factory()
        gp.set_progress_factory(None)  # FreeCAD's sequencer, as before
        result["before"] = timed_recompute(doc, pat)
        gp.set_progress_factory(factory)
        result["after"] = timed_recompute(doc, pat)
        result["freecad"] = [int(x) for x in App.Version()[:2]]
        result["calls"] = progress.LAST.calls if progress.LAST else 0
        result["curves"] = pat.Curves
        # a new tessellation and heat factorisation inside the recompute, which report no progress:
        # they run in the worker thread too
        pat.MaxEdgeLength = 240.0
        result["fresh"] = timed_recompute(doc, pat)
        # panels along the pattern: a computation of the core without progress calls
        pat.MaxEdgeLength = 250.0
        doc.recompute()
        panels = api.make_panels(pat)
        result["panels"] = timed_recompute(doc, panels)
        result["panels_count"] = panels.Panels
        # the other commands that compute: their unrolling and nesting, a curvature analysis and a
        # shortest geodesic on fresh fine tessellations
        flat = api.make_flat_panels(panels)
        nesting = api.make_nesting(flat)
        doc.recompute([flat])
        result["nesting"] = timed_recompute(doc, nesting)
        curvature = api.make_curvature_analysis(roof, "Face1", max_edge_length=80.0)
        result["curvature"] = timed_recompute(doc, curvature)
        shortest = api.make_shortest_geodesic(roof, "Face1", uv_a=(0.05, 0.05), uv_b=(0.95, 0.9))
        shortest.MaxEdgeLength = 75.0
        result["shortest"] = timed_recompute(doc, shortest)
        result["others_valid"] = [o.Label for o in (flat, nesting, curvature, shortest) if "Invalid" in o.State]
        pat.touch()
        doc.recompute()
        edges = len(pat.Shape.Edges)

        def cancelled_recompute(after):
            """The pattern recomputed with its dialog's Cancel pressed ``after`` seconds into the
            dialog's life. The press waits for the pattern's own dialog (a timer started with the
            recompute once fired in a dependent's recompute, after the pattern's dialog had closed)."""
            pressed = {}

            def press_cancel():
                d = progress.CURRENT
                if "at" in pressed or d is None or not d.title.startswith("Geodesic pattern"):
                    return
                if time.monotonic() - d.started < after:
                    return
                pressed["visible"] = d.dialog.isVisible()
                pressed["at"] = time.monotonic()
                pressed["dialog"] = d
                d.dialog.cancel()

            poll = QtCore.QTimer()
            poll.timeout.connect(press_cancel)
            poll.start(10)
            t0 = time.monotonic()
            try:
                doc.recompute([pat])
            finally:
                poll.stop()
            t1 = time.monotonic()
            return {
                "dialog_visible": pressed.get("visible"),
                "stopped_after": t1 - pressed["at"] if "at" in pressed else None,
                "refusals": pressed["dialog"].refusals if "dialog" in pressed else None,
                "computed_in": pressed["dialog"].computed_in if "dialog" in pressed else None,
                "dropped": pressed["dialog"].dropped if "dialog" in pressed else None,
                "ran": t1 - t0,
                "state": list(pat.State),
                "edges_kept": len(pat.Shape.Edges) == edges,
            }

        # Cancel 0.6 s into a recompute (of 200 iterations, about three times the 60 measured above)
        pat.Nu = 1.01  # a change, so that it computes again
        pat.MaxIterations = 200
        pat.touch()
        result["cancel"] = cancelled_recompute(0.6)
        # Cancel inside a new fine tessellation (about 700k triangles, 1.8 s), which reports no
        # fraction: the core asks the dialog about every 50 ms whether to go on
        pat.MaxEdgeLength = 60.0
        result["cancel_tessellation"] = cancelled_recompute(0.6)
        # Cancel inside the heat method's factorisations (about 2 s at 100 mm, 256k triangles),
        # which never check for Cancel themselves: they run on a thread of their own while the
        # core asks the dialog; the tessellation is made first, so that the press lands in them
        from freecad.geodesic_patterns.features.links import linked_surface

        pat.MaxEdgeLength = 100.0
        pat.Proxy.face_mesh(linked_surface(pat.Face), pat)
        result["cancel_heat"] = cancelled_recompute(0.7)
        result["ok"] = True
    except Exception:
        result["error"] = traceback.format_exc()
    with open(os.path.join(OUT, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    os._exit(0)


QtCore.QTimer.singleShot(500, run)
