"""The progress dialog of the core's long computations under the GUI (a level-set pattern, a web,
a segmentation): application-modal, so that nothing else is edited while the recompute runs,
shown once a computation has taken SHOW_AFTER seconds, with Cancel (and Esc). At every call of the
core's progress callback it processes the window's events, at most every PAINT_EVERY seconds:
the window repaints and the Cancel button answers between the core's iterations."""

import time

from PySide import QtCore, QtGui

from . import translate

SHOW_AFTER, PAINT_EVERY = 0.3, 0.05


class ProgressDialog:
    def __init__(self, title):
        import FreeCADGui as Gui

        self.started = time.monotonic()
        self.last = 0.0
        self.cancelled = False
        self.dialog = QtGui.QProgressDialog(
            title, translate("GeodesicPatterns", "Cancel"), 0, 1000, Gui.getMainWindow()
        )
        self.dialog.setObjectName("GeodesicPatternsProgress")
        self.dialog.setWindowTitle(translate("GeodesicPatterns", "Geodesic Patterns"))
        self.dialog.setWindowModality(QtCore.Qt.ApplicationModal)
        self.dialog.setMinimumDuration(int(1000 * SHOW_AFTER))
        self.dialog.setAutoClose(False)
        self.dialog.setAutoReset(False)
        self.dialog.setValue(0)
        self.calls = 0  # the core's progress calls (for the GUI tests)
        global CURRENT
        CURRENT = self

    def step(self, fraction):
        """The core's progress callback: False once Cancel was pressed."""
        self.calls += 1
        now = time.monotonic()
        if now - self.last >= PAINT_EVERY:
            self.last = now
            self.dialog.setValue(int(1000 * min(max(float(fraction), 0.0), 1.0)))
            QtGui.QApplication.processEvents()
        if self.dialog.wasCanceled():
            self.cancelled = True
        return not self.cancelled

    def close(self):
        global LAST, CURRENT
        LAST, CURRENT = self, None
        shown = self.dialog.isVisible()
        parent = self.dialog.parentWidget()
        self.dialog.reset()
        self.dialog.hide()
        self.dialog.deleteLater()
        self.dialog = None
        if shown and parent is not None:
            parent.activateWindow()  # the keyboard back to the window (the panel being typed in)


# the dialog showing now, and the last one closed with what it measured (for the GUI tests)
CURRENT = LAST = None
