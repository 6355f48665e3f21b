"""The translation template Resources/translations/GeodesicPatterns.ts holds every string the GUI
marks for translation: pylupdate5 (Debian's pyqt5-dev-tools, as `make ts` runs it) finds no
string that is not in it, and it holds none the code no longer has."""

import glob
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TS = os.path.join(ROOT, "Resources", "translations", "GeodesicPatterns.ts")
GUI = os.path.join(ROOT, "Workbench", "freecad", "geodesic_patterns")


def messages(path):
    root = ET.parse(path).getroot()
    return {(c.findtext("name"), m.findtext("source")) for c in root.iter("context") for m in c.iter("message")}


def test_the_template_is_current(tmp_path):
    if shutil.which("pylupdate5") is None:
        pytest.fail("pylupdate5 is needed: run scripts/install-deps.sh")
    docs = tmp_path / "property_docs.py"
    subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "property_docs.py"), str(docs)], check=True)
    gui = glob.glob(os.path.join(GUI, "gui", "*.py")) + glob.glob(os.path.join(GUI, "gui", "task_panels", "*.py"))
    sources = sorted(gui) + [os.path.join(GUI, "init_gui.py"), str(docs)]
    fresh = tmp_path / "fresh.ts"
    env = dict(os.environ, LC_ALL="C.UTF-8", LANG="C.UTF-8")  # (it fails on the encoding of the C locale)
    run = subprocess.run(
        ["pylupdate5", "-noobsolete"] + sources + ["-ts", str(fresh)], capture_output=True, text=True, env=env
    )
    assert run.returncode == 0, run.stdout + run.stderr
    have, want = messages(TS), messages(fresh)
    assert want - have == set(), "run make ts: new strings %s" % sorted(want - have)[:10]
    assert have - want == set(), "run make ts: strings gone from the code %s" % sorted(have - want)[:10]
    assert len(want) > 50  # the panels' labels, titles and messages at least


def test_panel_labels_are_marked():
    """Every panel's title and row labels are in the template (they are marked where defined)."""
    import ast

    have = {s for _c, s in messages(TS)}
    missing, rows = [], 0
    for path in glob.glob(os.path.join(GUI, "gui", "task_panels", "*.py")):
        tree = ast.parse(open(path).read())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and getattr(node.func, "id", "") in ("Row", "PointRow"):
                rows += 1
                label = node.args[1] if len(node.args) > 1 else None
                if not (isinstance(label, ast.Call) and getattr(label.func, "id", "") == "QT_TRANSLATE_NOOP"):
                    missing.append((os.path.basename(path), ast.dump(node.args[0])))
                elif label.args[1].value not in have:
                    missing.append((os.path.basename(path), label.args[1].value))
    assert missing == [] and rows > 30  # (the rows were found where the panels are)


def test_every_commands_menu_text_and_tooltip_are_marked():
    """FreeCAD looks a command's texts up in the command's own context (its name)."""
    import re

    src = open(os.path.join(GUI, "gui", "commands.py")).read()
    names = re.findall(r'"(GeodesicPatterns_\w+)": \w+\(\),', src)
    have = messages(TS)
    counts = {n: sum(1 for c, _s in have if c == n) for n in names}
    assert len(names) >= 13 and all(v == 2 for v in counts.values()), counts


def test_every_property_doc_is_in_the_template_under_app_property():
    """FreeCAD translates property docs in the App::Property context: each one the features add."""
    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    import property_docs

    docs = property_docs.property_docs()
    have = {s for c, s in messages(TS) if c == "App::Property"}
    assert len(docs) > 100 and set(docs) <= have, sorted(set(docs) - have)[:5]
