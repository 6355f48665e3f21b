"""Python tests run under /usr/bin/python3 (FreeCAD's interpreter) with FreeCAD's library
folder and the built workbench folder on sys.path."""

import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MOD = os.environ.get("GEOPAT_MOD", os.path.join(ROOT, "build", "Mod", "GeodesicPatterns"))
FREECAD_LIB = os.environ.get("FREECAD_LIB", "/usr/lib/freecad-python3/lib")
for p in (FREECAD_LIB, MOD):
    if p not in sys.path:
        sys.path.insert(0, p)
# FreeCAD puts the user's Mod folders first on sys.path when it starts: give it an empty user
# folder, so that the tests import the build tree, not an installed copy.
os.environ["FREECAD_USER_HOME"] = tempfile.mkdtemp(prefix="geopat-test-home-")

DATA = os.path.join(ROOT, "tests", "data")
# make test-asan runs some of these files through a Debug module with the sanitizer runtimes
# preloaded: latencies measured there are the instrumentation's, not the project's
SANITIZED = "libasan" in os.environ.get("LD_PRELOAD", "")
RESOURCES = os.path.join(ROOT, "Resources")


import pytest  # noqa: E402


@pytest.fixture
def doc():
    """A new FreeCAD document, closed after the test (if the test has not closed it)."""
    import FreeCAD as App

    d = App.newDocument("GeoTest")
    name = d.Name
    yield d
    if name in App.listDocuments():
        App.closeDocument(name)


@pytest.fixture
def console_warnings(capfd):
    """A function returning what FreeCAD's console has warned of since the test began (the console
    prints no warnings without the GUI unless told to)."""
    import FreeCAD as App

    was = App.Console.GetStatus("Console", "Wrn")
    App.Console.SetStatus("Console", "Wrn", True)
    seen = []

    def read():
        out = capfd.readouterr()
        seen.append(out.out + out.err)
        return "".join(seen)

    yield read
    App.Console.SetStatus("Console", "Wrn", bool(was))


def pytest_report_header(config):
    import geopat

    return "geopat from %s" % geopat.__file__


def end_cut_setbacks(flat, panel):
    """How far a flat plank's start and end cuts are set back along it, found again from the 3D
    panel: between the first (last) point of each long edge that the border did not cut (the
    ruling's own end, full_left / full_right); an edge the border cuts all along has its end
    points there instead."""
    import numpy as np

    ends = []
    for flat_pts, pts, full in ((flat.left, panel.left, panel.full_left), (flat.right, panel.right, panel.full_right)):
        flat_pts = np.asarray(flat_pts)
        if panel.trimmed:
            a, b = np.asarray(pts), np.asarray(full)
            uncut = np.nonzero(np.linalg.norm(a - b, axis=1) <= 1e-9 * (1.0 + np.abs(b).max(axis=1)))[0]
        else:
            uncut = np.arange(len(flat_pts))
        first, last = (uncut[0], uncut[-1]) if len(uncut) else (0, len(flat_pts) - 1)
        ends.append((flat_pts[first, 0], flat_pts[last, 0]))
    return abs(ends[0][0] - ends[1][0]), abs(ends[0][1] - ends[1][1])
