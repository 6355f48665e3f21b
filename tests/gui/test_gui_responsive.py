"""The window stays alive through a long recompute (issue 13), in a real FreeCAD window under
Xvfb (responsive_script.py): a level-set pattern on the roof recomputed with FreeCAD's own
progress indicator, then with the workbench's progress dialog, a 20 ms timer beating; and the
dialog's Cancel. The figures are printed (pytest -s); the assertions are on structure, never on
the clock, which a busy machine slows (stalls of 0.57 s against a bound of 0.5 s failed a run
beside other work): the computation ran in the worker thread, the window processed its events
during it, Cancel was answered and the core stopped at its first "stop", the shapes were kept."""

import os

import pytest
from gui_runner import HERE, OUT, gui_environment, run_in_freecad


@pytest.fixture(scope="module")
def measured():
    got = run_in_freecad(os.path.join(HERE, "responsive_script.py"), gui_environment(os.path.join(OUT, "responsive")))
    assert got.get("ok"), got.get("error")
    (t0, gap0, *_), (t1, gap1, *_) = got["before"], got["after"]
    print(
        "\nlevel set on the roof, 250 mm mesh: recompute %.2f s with FreeCAD's indicator (window stalled %.2f s), "
        "%.2f s with the dialog (stalled %.2f s at most; %d progress calls); Cancel 0.6 s into 200 iterations stopped them %.3f s after the press"
        % (t0, gap0, t1, gap1, got["calls"], got["cancel"]["stopped_after"])
    )
    print(
        "with a new 240 mm tessellation and heat factorisation: %.2f s, stalled %.2f s at most; "
        "%d panels: %.2f s, stalled %.2f s at most" % (*got["fresh"][:2], got["panels_count"], *got["panels"][:2])
    )
    print(
        "nesting %.2f s (stalled %.2f s), curvature analysis at 80 mm %.2f s (stalled %.2f s), shortest geodesic at "
        "75 mm %.2f s (stalled %.2f s)" % (*got["nesting"][:2], *got["curvature"][:2], *got["shortest"][:2])
    )
    return got


WORKER = "GeodesicPatterns computation"  # the worker thread's name (gui/progress.py)


def alive(recompute):
    """Whether a recompute (seconds, longest stall, beats, thread) ran in the worker thread while
    the window processed its events: a 20 ms timer beat in it at least 5 times (a frozen window
    lets it beat at most once, when it thaws)."""
    _t, _gap, beats, thread = recompute
    return thread == WORKER and beats >= 5


def test_the_window_processes_events_during_a_long_recompute(measured):
    before, after = measured["before"], measured["after"]
    assert before[3] is None  # FreeCAD's own indicator: the computation in the main thread
    assert alive(after) and after[2] > 3 * before[2], (before, after)
    assert measured["calls"] > 1 and measured["curves"] > 5


def test_tessellation_heat_and_panels_do_not_freeze_the_window_either(measured):
    # (none of them reports progress: only the worker thread keeps the window alive)
    assert alive(measured["fresh"]) and measured["fresh"][0] > 1.0, measured["fresh"]
    assert alive(measured["panels"]) and measured["panels_count"] > 5, measured["panels"]


def _cancelled(c):
    """Cancel was pressed in the pattern's visible dialog; the core stopped at its first "stop"
    (one or two answers: an inner loop and the one around it may each ask once on the way out),
    or it ended before it asked again and its result was dropped (seen on 1.1.3, where the level
    set converged 0.41 s after the press); the pattern kept its shapes, marked Invalid."""
    assert c["dialog_visible"] and c["stopped_after"] is not None, c
    assert c["computed_in"] == WORKER, c
    assert 1 <= c["refusals"] <= 2 or (c["refusals"] == 0 and c["dropped"]), c
    assert "Invalid" in c["state"] and c["edges_kept"], c


def test_cancel_in_the_dialog_stops_the_recompute_and_keeps_the_shapes(measured):
    _cancelled(measured["cancel"])
    assert measured["cancel"]["stopped_after"] < measured["before"][0]  # before a whole recompute of 60


def _stopped(c, when):
    print("\nCancel %s: stopped %.3f s after the press (ran %.2f s)" % (when, c["stopped_after"], c["ran"]))
    _cancelled(c)


def test_cancel_inside_a_tessellation_stops_it_at_the_next_ask(measured):
    # a tessellation reports no fraction: the core asks the dialog (with -1) about every 50 ms
    _stopped(measured["cancel_tessellation"], "0.6 s into a new 60 mm tessellation")


def test_cancel_inside_the_heat_method_s_factorisations_stops_them_at_the_next_ask(measured):
    # CHOLMOD does not check for Cancel: its factorisations run on a thread of their own while the
    # core asks the dialog every 50 ms (before, Cancel waited for them: 8 s at 1M triangles)
    _stopped(measured["cancel_heat"], "0.7 s into the heat method's factorisations at 100 mm")


def test_nesting_curvature_and_shortest_geodesics_do_not_freeze_the_window(measured):
    assert measured["others_valid"] == []
    # the curvature analysis tessellates, evaluates its curvatures (the core releases the GIL) and
    # builds FreeCAD's Mesh off the main thread; what runs in the main thread is the properties
    # and the view's scene (its stall, 0.39 s at most beside a CI build, is printed above)
    for what in ("nesting", "shortest", "curvature"):
        assert alive(measured[what]), (what, measured[what])
    assert measured["curvature"][0] > 0.5 and measured["shortest"][0] > 0.5  # (long enough to tell)
