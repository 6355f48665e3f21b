"""GUI parts of the workbench: commands and task panels (imported only when the GUI is up).

Text the user reads goes through ``translate`` (FreeCAD's, with the workbench's context); text
defined before it is shown is marked with ``QT_TRANSLATE_NOOP`` so that ``make ts`` finds it for
the template Resources/translations/GeodesicPatterns.ts."""

from FreeCAD import Qt

translate = Qt.translate
QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP


def shiboken():
    """Shiboken, the module that goes with the Qt binding FreeCAD's PySide shim stands for:
    shiboken6 under Qt 6 (FreeCAD 1.1), shiboken2 under Qt 5 (0.20 and 1.0)."""
    from PySide import QtCore

    if QtCore.qVersion().startswith("6."):
        import shiboken6 as module
    else:
        import shiboken2 as module
    return module


def ok_cancel():
    """The task panels' OK and Cancel buttons as the whole number FreeCAD's task dialog takes from
    getStandardButtons (PySide6's flags are no ints; PySide2's are)."""
    from PySide import QtGui

    both = QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel
    return int(getattr(both, "value", both))
