"""Colour bars for the false-colour views: a legend with values and units in the corner of the
3D view, one bar per kind of visible coloured object (a pattern's spacing deviation, planks'
offset from the surface), kept up to date as they recompute, show and hide.

A view provider that colours by a value offers ``legend(obj)``: None, or a Scale (title, low
and high values, unit, and the colour map its colours come from: fraction 0..1 -> (r, g, b))."""

from dataclasses import dataclass, replace
from typing import Callable

import FreeCADGui as Gui
from PySide import QtCore, QtGui

from . import shiboken


@dataclass(frozen=True)
class Scale:
    title: str
    low: float
    high: float
    unit: str
    colour: Callable  # fraction 0 (low) .. 1 (high) -> (r, g, b), the view provider's own map
    open_high: bool = False  # the top colour stands for the high value and above

    def label(self, t):
        v = self.low + t * (self.high - self.low)
        text = ("%.3g" % v) + (" " + self.unit if self.unit else "")
        return ("≥ " + text) if (self.open_high and t == 1.0) else text


class ColourBar(QtGui.QWidget):
    """A vertical bar from blue (bottom, the low value) to red (top), labelled at 0, 1/2 and 1."""

    def __init__(self, scale, parent=None):
        super().__init__(parent)
        self.scale = scale
        self.setObjectName("GeodesicPatternsLegend")
        self.setAttribute(QtCore.Qt.WA_TransparentForMouseEvents)
        self.setFixedSize(190, 150)
        self.setToolTip(scale.title)

    def texts(self):
        """What the bar says, top to bottom: the title, then the high, middle and low values."""
        s = self.scale
        return [s.title, s.label(1.0), s.label(0.5), s.label(0.0)]

    def paintEvent(self, _event):
        p = QtGui.QPainter(self)
        p.setRenderHint(QtGui.QPainter.Antialiasing)
        p.fillRect(self.rect(), QtGui.QColor(255, 255, 255, 215))
        title, hi, mid, lo = self.texts()
        p.setPen(QtGui.QColor(20, 20, 20))
        p.drawText(QtCore.QRect(6, 2, self.width() - 12, 34), QtCore.Qt.TextWordWrap, title)
        top, bottom, x = 40, self.height() - 10, 10
        grad = QtGui.QLinearGradient(0, bottom, 0, top)
        for k in range(11):
            r, g, b = self.scale.colour(k / 10.0)
            grad.setColorAt(k / 10.0, QtGui.QColor.fromRgbF(r, g, b))
        p.fillRect(QtCore.QRect(x, top, 18, bottom - top), grad)
        for t, text in ((1.0, hi), (0.5, mid), (0.0, lo)):
            y = int(bottom - t * (bottom - top))
            p.drawLine(x + 18, y, x + 24, y)
            p.drawText(x + 28, y + 5, text)
        p.end()


# the legends shown, by 3D view (view_key of its sub-window): {kind: ColourBar}
LEGENDS = {}


def view_widget(doc):
    """The sub-window of the document's 3D view (its first: titled "<label> : 1"), or None. The
    legends are its children, over the view: FreeCAD wraps its views without PySide learning
    when Qt deletes one, so the view's own wrapper may be one of a deleted widget."""
    import re

    sb = shiboken()

    mdi = Gui.getMainWindow().findChild(QtGui.QMdiArea)
    if mdi is None:
        return None
    for sub in mdi.subWindowList():
        if not sb.isValid(sub):
            continue
        m = re.match(r"^(.*) : (\d+)(\[\*\])?\*?$", sub.windowTitle())  # "Roof : 1[*]"
        if m and m.group(1) in (doc.Label, doc.Name):
            return sub
    return None


def view_key(view):
    """A view's key in LEGENDS: its C++ address (its Python wrapper may be made anew)."""
    sb = shiboken()

    return sb.getCppPointer(view)[0]


def refresh(doc):
    """Shows a legend for every kind of false colour among the document's visible objects."""
    view = view_widget(doc)
    if view is None:
        return {}
    scales = {}
    for o in doc.Objects:
        vp = getattr(getattr(o, "ViewObject", None), "Proxy", None)
        if vp is None or not hasattr(vp, "legend") or not o.ViewObject.Visibility:
            continue
        scale = vp.legend(o)
        if scale is not None:
            kind = type(vp).__name__
            # several objects of a kind share one bar: it spans all of them
            old = scales.get(kind)
            if old is not None:
                scale = replace(scale, low=min(old.low, scale.low), high=max(old.high, scale.high))
            scales[kind] = scale
    key = view_key(view)
    if key not in LEGENDS:
        view.installEventFilter(_Follow(view))
    shown = LEGENDS.setdefault(key, {})
    for kind in list(shown):
        if kind not in scales or shown[kind].scale != scales[kind]:
            shown.pop(kind).deleteLater()
    for kind, scale in scales.items():
        if kind not in shown:
            shown[kind] = ColourBar(scale, view)
    place(shown, view)
    return shown


class _Follow(QtCore.QObject):
    """Keeps a view's legends in its top right corner when the view is resized."""

    def eventFilter(self, watched, event):
        if event.type() == QtCore.QEvent.Resize:
            place(LEGENDS.get(view_key(watched), {}), watched)
        return False


def place(shown, view):
    for k, kind in enumerate(sorted(shown)):
        bar = shown[kind]
        bar.move(view.width() - bar.width() - 12, 40 + k * (bar.height() + 8))
        bar.show()
        bar.raise_()


_PENDING = set()


def schedule(doc):
    """Refreshes the document's legends once the events queued now are processed (a recompute
    changes many properties: one refresh for them all)."""
    if doc.Name in _PENDING:
        return
    _PENDING.add(doc.Name)

    def run():
        _PENDING.discard(doc.Name)
        import FreeCAD as App

        if doc.Name in App.listDocuments():
            refresh(doc)

    QtCore.QTimer.singleShot(0, run)
