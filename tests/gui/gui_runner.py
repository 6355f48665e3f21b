"""Runs a script inside a real FreeCAD window under Xvfb, with the workbench in a fresh user Mod
folder, and returns what the script wrote to $GEOPAT_GUI_OUT/result.json."""

import json
import os
import shutil
import subprocess
import tempfile

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MOD = os.environ.get("GEOPAT_MOD", os.path.join(ROOT, "build", "Mod", "GeodesicPatterns"))
OUT = os.environ.get("GEOPAT_TEST_OUT", os.path.join(ROOT, "out", "test"))


def gui_environment(out):
    """The environment of a FreeCAD run: a user home with the workbench linked in, the output folder."""
    if shutil.which("xvfb-run") is None or shutil.which("freecad") is None:
        pytest.fail("xvfb-run and freecad are needed: run scripts/install-deps.sh")
    home = tempfile.mkdtemp(prefix="geopat-gui-home-")
    os.makedirs(os.path.join(home, "Mod"))
    os.symlink(MOD, os.path.join(home, "Mod", "GeodesicPatterns"))
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out, exist_ok=True)
    return dict(
        os.environ,
        FREECAD_USER_HOME=home,
        GEOPAT_GUI_OUT=out,
        GEOPAT_TEST_DATA=os.path.join(ROOT, "tests", "data"),
        QTWEBENGINE_DISABLE_SANDBOX="1",
        QTWEBENGINE_CHROMIUM_FLAGS="--no-sandbox",
        QT_QPA_PLATFORM="xcb",
    )


def run_in_freecad(script, env, timeout=600):
    """Runs ``script`` in FreeCAD's GUI under Xvfb; the result.json it wrote. FreeCAD is started
    once: a crash fails the test. (Until 2026-12-22 an abort was run once more, taken for one of
    FreeCAD 1.1.3's at start-up; it was the workbench's task panels at OK under Python 3.14, see
    task_panels.base.retire.)"""
    path = os.path.join(env["GEOPAT_GUI_OUT"], "result.json")
    proc = subprocess.run(
        ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "freecad", script],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    assert os.path.exists(path), "FreeCAD wrote no result (exit %s):\n%s\n%s" % (
        proc.returncode,
        proc.stdout[-3000:],
        proc.stderr[-3000:],
    )
    with open(path) as f:
        return json.load(f)
