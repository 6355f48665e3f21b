"""The README is the front door: it opens with a picture that exists, stays short, links only to
files that exist, and its taste of the Python API runs headless as printed, writing what it says."""

import contextlib
import io
import os
import re

from conftest import ROOT

README = os.path.join(ROOT, "README.md")


def _text():
    return open(README, encoding="utf-8").read()


def taste():
    """The python block of the README's "A taste of the Python API" section."""
    text = _text()
    section = text[text.index("## A taste of the Python API") :]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_opens_with_a_picture_and_stays_short():
    lines = _text().splitlines()
    assert len(lines) <= 220, len(lines)
    picture = next(i for i, line in enumerate(lines) if line.startswith("!["))
    assert picture < 10
    path = re.search(r"\]\(([^)]+)\)", lines[picture]).group(1)
    assert os.path.getsize(os.path.join(ROOT, path)) > 10000


def test_every_file_the_readme_and_the_docs_link_exists():
    for doc in ["README.md"] + ["docs/" + f for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md")]:
        here = os.path.dirname(os.path.join(ROOT, doc))
        for target in re.findall(r"\]\(([^)#:]+)(?:#[^)]*)?\)", open(os.path.join(ROOT, doc), encoding="utf-8").read()):
            assert os.path.exists(os.path.join(here, target)), (doc, target)


def test_the_taste_of_the_api_runs_as_printed(tmp_path, monkeypatch):
    import FreeCAD as App

    monkeypatch.chdir(tmp_path)
    scope = {"__name__": "__readme__"}
    printed = io.StringIO()
    before = set(App.listDocuments())
    try:
        with contextlib.redirect_stdout(printed):
            exec(compile(taste(), "README.md (A taste of the Python API)", "exec"), scope)
        pattern, planks, nesting, check = (scope[k] for k in ("pattern", "planks", "nesting", "check"))
        doc = scope["doc"]
        assert [o.Label for o in doc.Objects if "Invalid" in o.State] == []
        assert pattern.Curves > 5 and planks.Panels > 5 and nesting.Boards > 0
        lines = printed.getvalue().splitlines()
        assert lines[0] == "%d curves, %d planks on %d boards" % (pattern.Curves, planks.Panels, nesting.Boards)
        assert lines[1].startswith("spacing %.0f-" % pattern.MinSpacing)
        assert 0 < check.MaxUtilisation
        for f in ("panels.dxf", "schedule.csv"):
            assert os.path.getsize(tmp_path / "out" / "shop" / f) > 100
    finally:
        for name in set(App.listDocuments()) - before:
            App.closeDocument(name)
