"""Geodesic Patterns: a FreeCAD workbench that clads freeform surfaces with straight planks.

The compiled core is the module ``geopat`` (C++, pybind11), shipped beside this package in
the workbench folder ``Mod/GeodesicPatterns``. The Python API for scripts and the console is
``freecad.geodesic_patterns.api``; it works headless (``freecadcmd`` or ``/usr/bin/python3``
with FreeCAD's library folder on ``sys.path``).
"""

import os

__version__ = "0.1.0"

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
RESOURCES = os.path.join(PACKAGE_DIR, "Resources")
ICONS = os.path.join(RESOURCES, "icons")
UI = os.path.join(RESOURCES, "ui")


def icon(name):
    """Path of an SVG icon in Resources/icons."""
    return os.path.join(ICONS, name + ".svg")
