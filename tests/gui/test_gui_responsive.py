"""The window stays alive through a long recompute (issue 13), in a real FreeCAD window under
Xvfb (responsive_script.py): a level-set pattern on the roof recomputed with FreeCAD's own
progress indicator, then with the workbench's progress dialog, a 20 ms timer beating; and the
dialog's Cancel. The figures are printed (pytest -s); the assertions are on behaviour (events are
processed during the computation, Cancel stops it and keeps the shapes), not on speed."""

import os

import pytest
from gui_runner import HERE, OUT, gui_environment, run_in_freecad


@pytest.fixture(scope="module")
def measured():
    got = run_in_freecad(os.path.join(HERE, "responsive_script.py"), gui_environment(os.path.join(OUT, "responsive")))
    assert got.get("ok"), got.get("error")
    (t0, gap0), (t1, gap1) = got["before"], got["after"]
    print(
        "\nlevel set on the roof, 250 mm mesh: recompute %.2f s with FreeCAD's indicator (window stalled %.2f s), "
        "%.2f s with the dialog (stalled %.2f s at most; %d progress calls); Cancel 0.6 s into 200 iterations stopped them %.3f s after the press"
        % (t0, gap0, t1, gap1, got["calls"], got["cancel"]["stopped_after"])
    )
    print(
        "with a new 240 mm tessellation and heat factorisation: %.2f s, stalled %.2f s at most; "
        "%d panels: %.2f s, stalled %.2f s at most" % (*got["fresh"], got["panels_count"], *got["panels"])
    )
    print(
        "nesting %.2f s (stalled %.2f s), curvature analysis at 80 mm %.2f s (stalled %.2f s), shortest geodesic at "
        "75 mm %.2f s (stalled %.2f s)" % (*got["nesting"], *got["curvature"], *got["shortest"])
    )
    return got


def test_the_window_processes_events_during_a_long_recompute(measured):
    (t0, gap0), (_t1, gap1) = measured["before"], measured["after"]
    assert gap0 > 0.8 * t0  # before: frozen for (nearly) the whole recompute
    assert gap1 < 0.5 and gap1 < 0.5 * gap0 and measured["calls"] > 1
    assert measured["curves"] > 5


def test_tessellation_heat_and_panels_do_not_freeze_the_window_either(measured):
    # (none of them reports progress: only the worker thread keeps the window alive)
    (t, gap), (_tp, gap_panels) = measured["fresh"], measured["panels"]
    assert t > 1.0 and gap < 0.5
    assert measured["panels_count"] > 5 and gap_panels < 0.5


def test_cancel_in_the_dialog_stops_the_recompute_and_keeps_the_shapes(measured):
    c = measured["cancel"]
    assert c["dialog_visible"]  # shown after 0.3 s
    assert c["stopped_after"] is not None and c["stopped_after"] < measured["before"][0]
    assert "Invalid" in c["state"] and c["edges_kept"]


def _stopped_within_half_a_second(c, when):
    print("\nCancel %s: stopped %.3f s after the press (ran %.2f s)" % (when, c["stopped_after"], c["ran"]))
    assert c["dialog_visible"]
    assert c["stopped_after"] is not None and c["stopped_after"] < 0.5
    assert "Invalid" in c["state"] and c["edges_kept"]


def test_cancel_inside_a_tessellation_stops_it_within_half_a_second(measured):
    # a tessellation reports no fraction: the core asks the dialog (with -1) about every 50 ms
    _stopped_within_half_a_second(measured["cancel_tessellation"], "0.6 s into a new 60 mm tessellation")


def test_cancel_inside_the_heat_method_s_factorisations_stops_them_within_half_a_second(measured):
    # CHOLMOD does not check for Cancel: its factorisations run on a thread of their own while the
    # core asks the dialog every 50 ms (before, Cancel waited for them: 8 s at 1M triangles)
    _stopped_within_half_a_second(measured["cancel_heat"], "0.7 s into the heat method's factorisations at 100 mm")


def test_nesting_curvature_and_shortest_geodesics_do_not_freeze_the_window(measured):
    assert measured["others_valid"] == []
    # the curvature analysis tessellates, evaluates its curvatures (the core releases the GIL: it
    # held it 3 s at 400k triangles beside a CI build, the window frozen 2.2 s) and builds FreeCAD's
    # Mesh (from a binary STL: 0.24 s of the GIL at 400k; at 250k 0.14 s, from a Python list 0.96 s)
    # off the main thread; what
    # stalls now is the main thread's part, the properties and the view's scene (0.39 s at most,
    # measured beside a CI build)
    for what in ("nesting", "shortest", "curvature"):
        t, gap = measured[what]
        assert gap < 0.5, (what, t, gap)
    assert measured["curvature"][0] > 0.5 and measured["shortest"][0] > 0.5  # (long enough to tell)
