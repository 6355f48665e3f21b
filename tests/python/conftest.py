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


def pytest_report_header(config):
    import geopat

    return "geopat from %s" % geopat.__file__


def end_cut_setbacks(flat, tol=1e-3):
    """How far a binormal flat plank's start and end cuts are set back along it, found from its
    outline alone: between the first (last) point of each long edge that lies on the edge's full
    line (y = +-d/2 about the straight centreline along x: the rectangle's sides), which a border
    cut does not reach; an edge the border cuts all along has its end points there instead."""
    import numpy as np

    left, right = np.asarray(flat.left), np.asarray(flat.right)
    half = 0.5 * flat.max_width
    ends = []
    for pts, y in ((left, half), (right, -half)):
        on = np.nonzero(np.abs(pts[:, 1] - y) < tol)[0]
        ends.append((pts[on[0], 0], pts[on[-1], 0]) if len(on) else (pts[0, 0], pts[-1, 0]))
    return abs(ends[0][0] - ends[1][0]), abs(ends[0][1] - ends[1][1])
