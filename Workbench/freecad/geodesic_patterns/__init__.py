"""Geodesic Patterns: a FreeCAD workbench that clads freeform surfaces with straight planks.

The compiled core is the module ``geopat`` (C++, pybind11), shipped beside this package in
the workbench folder ``Mod/GeodesicPatterns``. The Python API for scripts and the console is
``freecad.geodesic_patterns.api``; it works headless (``freecadcmd`` or ``/usr/bin/python3``
with FreeCAD's library folder on ``sys.path``).
"""

import os

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _version():
    """The version, written once: in the workbench folder's package.xml."""
    import re

    try:
        with open(os.path.join(PACKAGE_DIR, "..", "..", "package.xml")) as f:
            match = re.search(r"<version>([0-9.]+)</version>", f.read())
    except OSError:
        return "unknown"
    return match.group(1) if match else "unknown"


__version__ = _version()
RESOURCES = os.path.join(PACKAGE_DIR, "Resources")
ICONS = os.path.join(RESOURCES, "icons")


# Set by the gui floor when FreeCAD's GUI starts (init_gui.py): given a restored document object
# whose view provider has no proxy (the document was made without the GUI: freecadcmd, a script),
# it gives the object the workbench's view provider. None without the GUI.
_view_provider_restorer = None


# Set by the gui floor when FreeCAD's GUI starts: given a title, a progress object for a long
# computation of the core, step(fraction) -> bool (False: cancel) and close(); a dialog that keeps
# the window alive. None without the GUI (features/progress.py's CoreProgress then uses FreeCAD's
# sequencer, which reports nothing inside a recompute).
_progress_factory = None


def set_progress_factory(fn):
    global _progress_factory
    _progress_factory = fn


def progress_factory():
    return _progress_factory


def set_view_provider_restorer(fn):
    global _view_provider_restorer
    _view_provider_restorer = fn


def restore_view_provider(obj):
    """Gives ``obj`` its view provider when the GUI is up and it has none (see above)."""
    if _view_provider_restorer is not None:
        _view_provider_restorer(obj)


def icon(name):
    """Path of an SVG icon in Resources/icons."""
    return os.path.join(ICONS, name + ".svg")
