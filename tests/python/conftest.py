"""Python tests run under /usr/bin/python3 (FreeCAD's interpreter) with FreeCAD's library
folder and the built workbench folder on sys.path."""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MOD = os.environ.get("GEOPAT_MOD", os.path.join(ROOT, "build", "Mod", "GeodesicPatterns"))
FREECAD_LIB = os.environ.get("FREECAD_LIB", "/usr/lib/freecad-python3/lib")
for p in (FREECAD_LIB, MOD):
    if p not in sys.path:
        sys.path.insert(0, p)

DATA = os.path.join(ROOT, "tests", "data")
RESOURCES = os.path.join(ROOT, "Resources")
