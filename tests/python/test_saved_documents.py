"""Documents saved by earlier versions of the workbench keep opening: every object restores its
proxy, recomputes without error and gives the numbers it was saved with.

`tests/data/documents/workbench_0.1.0.FCStd` was saved in the FreeCAD GUI by the code of
2026-12-16 (before the package was split into compute / features / gui): a roof with every kind
of object (geodesic, shortest geodesic, pattern, web, panels, developments, admissibility,
nesting, shop drawings), view providers included (tests/gui checks those)."""

import os

import FreeCAD as App
import pytest
from conftest import DATA

SAVED = os.path.join(DATA, "documents", "workbench_0.1.0.FCStd")


@pytest.fixture
def saved():
    d = App.openDocument(SAVED)
    yield d
    App.closeDocument(d.Name)


def test_a_document_saved_by_version_0_1_0_opens_and_recomputes(saved):
    before = {
        o.Name: (
            getattr(o, "TracedLength", None),
            getattr(o, "Curves", None),
            getattr(o, "Panels", None),
            getattr(o, "Boards", None),
        )
        for o in saved.Objects
    }
    proxied = [o for o in saved.Objects if hasattr(o, "Proxy")]
    assert len(proxied) >= 25
    for o in proxied:
        assert o.Proxy is not None, o.Name
    for o in saved.Objects:
        if hasattr(o, "Proxy"):
            o.touch()
    saved.recompute()
    for o in saved.Objects:
        assert "Invalid" not in o.State and "Error" not in o.State, (o.Name, o.State)
    for o in saved.Objects:
        traced, curves, panels, boards = before[o.Name]
        if traced is not None:
            assert abs(o.TracedLength.Value - traced.Value) < 1e-6 * max(1.0, traced.Value), o.Name
        if curves is not None:
            assert o.Curves == curves, o.Name
        if isinstance(panels, int):
            # border rows (on in restored documents) add planks beyond the outermost curves; the
            # planks along the curves are those saved
            assert o.Panels - getattr(o, "BorderPlanks", 0) == panels, (o.Name, o.Panels)
        if boards is not None:
            # trimmed planks now reach the border at their ends (a station where the centreline
            # crosses it, 2026-12-17): never fewer boards than saved, a few more for the longer ends
            assert boards <= o.Boards <= 1.05 * boards + 1, (o.Name, boards, o.Boards)


def test_a_recompute_after_opening_makes_the_results_kept_in_memory(saved):
    """Curves, panels and boards are not saved: the first recompute after opening must make them,
    without the user touching anything (FreeCAD 0.20 purges what restoring touched)."""
    pan = next(o for o in saved.Objects if hasattr(o, "PanelIDs") and hasattr(o, "Proxy") and hasattr(o, "Pattern"))
    with pytest.raises(ValueError, match="recompute the document"):
        pan.Proxy.panels_result(pan)
    saved.recompute()
    assert list(pan.Proxy.panels_result(pan).ids) == list(pan.PanelIDs)
    nest = next(o for o in saved.Objects if hasattr(o, "Yield"))
    assert len(nest.Proxy.nested_boards(nest)) == nest.Boards


def test_the_saved_scoped_face_links_become_global_and_keep_their_base(saved):
    """0.1.0 saved Face as a scoped App::PropertyLinkSub (a face inside a PartDesign Body then
    warned 'out of the allowed scope' at every recompute); restored, it is an
    App::PropertyLinkSubGlobal linking the same base and faces."""
    linked = [o for o in saved.Objects if hasattr(o, "Proxy") and "Face" in o.PropertiesList]
    assert len(linked) >= 4
    for o in linked:
        assert o.getTypeIdOfProperty("Face") == "App::PropertyLinkSubGlobal", o.Name
        assert o.Face[0] is not None and o.Face[0].Name == "Roof", (o.Name, o.Face)


def test_a_face_inside_a_partdesign_body_links_without_scope_warnings(tmp_path):
    """A pattern on a face of a PartDesign Body (the pattern outside the Body) recomputes without
    FreeCAD's 'go out of the allowed scope' warning, run as a user's script in freecadcmd."""
    import subprocess

    script = tmp_path / "body.py"
    script.write_text(
        "import FreeCAD as App\n"
        "from freecad.geodesic_patterns import api\n"
        "doc = App.newDocument('B')\n"
        "body = doc.addObject('PartDesign::Body', 'Body')\n"
        "box = doc.addObject('PartDesign::AdditiveBox', 'Box')\n"
        "body.addObject(box)\n"
        "box.Length = box.Width = box.Height = 1000\n"
        "doc.recompute()\n"
        "pat = api.make_pattern(box, 'Face6', width=200.0)\n"
        "doc.recompute()\n"
        "pat.Width = 250.0\n"
        "doc.recompute()\n"
        "print('CURVES', pat.Curves, list(pat.State))\n"
    )
    from conftest import MOD

    # the build's workbench, in a user folder of its own (not an installed copy)
    home = tmp_path / "home"
    (home / "Mod").mkdir(parents=True)
    (home / "Mod" / "GeodesicPatterns").symlink_to(MOD)
    env = dict(os.environ, HOME=str(home), FREECAD_USER_HOME=str(home))
    run = subprocess.run(["freecadcmd", str(script)], capture_output=True, text=True, timeout=300, env=env)
    out = run.stdout + run.stderr
    assert "CURVES" in out, out[-2000:]
    assert "allowed scope" not in out, out[-2000:]
    assert "Invalid" not in out.split("CURVES")[1]


NEWER = os.path.join(DATA, "documents", "saved_by_freecad_1.0.FCStd")


def test_a_document_saved_by_freecad_1_0_opens_and_recomputes_to_the_numbers_saved():
    """Saved by FreeCAD 1.0.0 in the Debian 13 root (make_saved_document.py beside it); opened on
    every version (on 0.20.2: a document of a newer FreeCAD, where FreeCAD allows it), each object
    recomputes, and the results are those saved: curves, planks and their lengths, boards."""
    from freecad.geodesic_patterns.features import kinds

    d = App.openDocument(NEWER)
    try:
        names = ("TracedLength", "GeodesicLength", "Curves", "Nodes", "Panels", "TotalLength", "Boards", "Admissible")
        before = {o.Name: {n: getattr(o, n) for n in names if hasattr(o, n)} for o in d.Objects}
        saved_ids = {o.Name: list(o.PanelIDs) for o in d.Objects if kinds.is_a(o, kinds.FLAT_PANELS)}
        assert sum(1 for o in d.Objects if kinds.kind(o)) == 8
        for o in d.Objects:
            if kinds.kind(o):
                o.touch()
        d.recompute()
        assert [o.Label for o in d.Objects if "Invalid" in o.State or "Error" in o.State] == []
        for o in d.Objects:
            for n, was in before[o.Name].items():
                now = getattr(o, n)
                if hasattr(was, "Value"):
                    assert abs(now.Value - was.Value) <= 1e-6 * max(1.0, abs(was.Value)), (o.Name, n, was, now)
                else:
                    assert now == was, (o.Name, n, was, now)
        assert {n: list(d.getObject(n).PanelIDs) for n in saved_ids} == saved_ids
    finally:
        App.closeDocument(d.Name)
