"""The progress dialog of the core's long computations under the GUI (a pattern, a web, panels):
application-modal, so that nothing else is edited while the recompute runs, shown once a
computation has taken SHOW_AFTER seconds, with Cancel (and Esc).

The computation itself runs in a worker thread (``run``; the core releases the GIL), while the
main thread processes the window's events every PAINT_EVERY seconds: the window repaints, the bar
moves and Cancel answers whatever the core is doing (a tessellation, a factorisation, one long
iteration). The core's progress callback (``step``) only records the fraction and returns False
once Cancel was pressed; the core stops at its next call. Called on the main thread (a
computation not given to ``run``), ``step`` processes the events itself, as before."""

import threading
import time

from PySide import QtCore, QtGui

from . import translate

SHOW_AFTER, PAINT_EVERY = 0.3, 0.05


class ProgressDialog:
    def __init__(self, title):
        import FreeCADGui as Gui

        self.title = title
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
        self.refusals = 0  # the calls answered "stop" (Cancel was pressed): the core stops at the first
        self.computed_in = None  # the name of the thread the computation ran in
        self.dropped = False  # Cancel came as it ended, with no ask after it: its result was dropped
        self.fraction = 0.0
        self.worker = None
        global CURRENT
        CURRENT = self

    def step(self, fraction):
        """The core's progress callback: False once Cancel was pressed. A fraction below 0 (-1:
        work that reports none, such as a tessellation) only asks; the bar stays as it is."""
        if fraction >= 0:
            self.calls += 1
            self.fraction = min(float(fraction), 1.0)
        if threading.current_thread() is threading.main_thread():
            now = time.monotonic()
            if now - self.last >= PAINT_EVERY:
                self.last = now
                self._paint()
        if self.cancelled:
            self.refusals += 1
        return not self.cancelled

    def _paint(self):
        if self.calls == 0 and self.worker is not None:
            self.dialog.setMaximum(0)  # no fraction reported (yet): a busy bar
        elif self.dialog.maximum() != 1000:
            self.dialog.setMaximum(1000)
        self.dialog.setValue(int(1000 * self.fraction))
        QtGui.QApplication.processEvents()
        if self.dialog.wasCanceled():
            self.cancelled = True

    def run(self, fn):
        """fn() in a worker thread while this thread keeps the window alive; its result, or its
        exception raised here."""
        box = {}

        def work():
            self.computed_in = threading.current_thread().name
            try:
                box["value"] = fn()
            except BaseException as e:  # noqa: BLE001 - handed to the main thread as it is
                box["error"] = e

        self.worker = threading.Thread(target=work, name="GeodesicPatterns computation", daemon=True)
        self.worker.start()
        try:
            while self.worker.is_alive():
                self.worker.join(PAINT_EVERY)
                self._paint()
        finally:
            self.worker = None
        if "error" in box:
            raise box["error"]
        if self.cancelled:  # pressed while a computation without progress calls ran: drop its result
            import geopat

            self.dropped = "error" not in box

            raise geopat.Cancelled("cancelled")
        return box["value"]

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
