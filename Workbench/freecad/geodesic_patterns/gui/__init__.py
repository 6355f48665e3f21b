"""GUI parts of the workbench: commands and task panels (imported only when the GUI is up).

Text the user reads goes through ``translate`` (FreeCAD's, with the workbench's context); text
defined before it is shown is marked with ``QT_TRANSLATE_NOOP`` so that ``make ts`` finds it for
the template Resources/translations/GeodesicPatterns.ts."""

from FreeCAD import Qt

translate = Qt.translate
QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP
