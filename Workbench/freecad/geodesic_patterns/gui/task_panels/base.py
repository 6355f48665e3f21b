"""What the workbench's task panels share.

A panel is a list of rows, each bound to one property of the object it edits. The widget is
chosen by the property's type: a unit-aware ``Gui::QuantitySpinBox`` for lengths and angles
(any unit typed, shown in the user's unit schema, with FreeCAD's expression button), a spin box
for numbers, a check box, a combo box for enumerations, a line edit for text. The tooltips are
the properties' own documentation. Rows that belong to some methods only are shown for them.

Every edit is applied through ``FreeCADGui.doCommand``: it is echoed to the Python console as
the Python that does it (a recorded macro replays it) and the object recomputes as a preview,
once the field is left (not at every keystroke). The preview recomputes the edited object only
(and what it depends on); the objects that depend on it follow at OK, or at every edit when the
panel's "Update dependent objects" box is ticked. Where the object's last full preview took
longer than COARSE_AFTER seconds, an edit is previewed on a mesh COARSENING times coarser first,
then on the full mesh once no edit has come for REFINE_AFTER seconds (and always before OK).
Everything happens inside one transaction: OK commits it (one undo step), Cancel aborts it and
restores what was there (or removes the object a command has just made), echoing that too.
"""

import time

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

from ...features.links import base_label
from ...features.tessellations import preview_coarsening
from .. import ok_cancel, shiboken, translate

# quantity properties: the unit the panel echoes in (the property's internal unit)
QUANTITY_UNITS = {
    "App::PropertyLength": "mm",
    "App::PropertyDistance": "mm",
    "App::PropertyAngle": "deg",
}
CONTEXT = "GeodesicPatterns"
COARSE_AFTER, COARSENING, REFINE_AFTER = 1.0, 2.0, 0.8  # s, edge length factor, s


class Row:
    """A property edited in a panel: its label, for which values of the object's Method (None:
    all), a display scale for plain numbers (100: a fraction shown in %), a suffix, and the
    range, step and decimals of the spin box."""

    def __init__(
        self,
        prop,
        label,
        methods=None,
        scale=1.0,
        suffix="",
        minimum=None,
        maximum=None,
        step=None,
        decimals=None,
        aim=None,
    ):
        self.prop, self.label, self.methods = prop, label, methods
        self.aim = aim  # an angle aimed by a click: from the point of this prefix ("Source")
        self.scale, self.suffix = scale, suffix
        self.minimum, self.maximum, self.step, self.decimals = minimum, maximum, step, decimals


class PointRow:
    """A point of the base, as the parameters ``<prefix>U``, ``<prefix>V`` (and ``<prefix>Face``
    on a shell), with a Pick button: the next click on the base places it."""

    def __init__(self, prefix, label, methods=None):
        self.prefix, self.label, self.methods = prefix, label, methods


def python_literal(kind, value):
    """A value of a property of type ``kind`` as Python text, as FreeCAD's property editor echoes
    it: a quantity with its internal unit ('1500.0 mm'), else its repr."""
    if kind in QUANTITY_UNITS:
        return repr("%r %s" % (value, QUANTITY_UNITS[kind]))
    return repr(value)


def differ(a, b):
    """Whether a widget's value and a property's differ (floats: beyond round-off)."""
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) > 1e-12 * max(1.0, abs(a), abs(b))
    return a != b


class Field:
    """One widget bound to one property of an object."""

    def __init__(self, obj, row, loader):
        self.row, self.prop = row, row.prop
        self.kind = obj.getTypeIdOfProperty(row.prop)
        self.binding = None
        self.shown = self.exact = None  # what load() showed and the exact value behind it
        if self.kind in QUANTITY_UNITS:
            w = freecad_widget(loader, "Gui::QuantitySpinBox")
            w.setProperty("unit", QUANTITY_UNITS[self.kind])
            lo = row.minimum if row.minimum is not None else (0.0 if self.kind != "App::PropertyAngle" else -360.0)
            hi = row.maximum if row.maximum is not None else (1e12 if self.kind != "App::PropertyAngle" else 360.0)
            w.setProperty("minimum", float(lo))
            w.setProperty("maximum", float(hi))
            if row.step is not None:
                w.setProperty("singleStep", float(row.step))
            # FreeCAD's expression button (f(x)) and a read-only field while an expression drives it
            self.binding = Gui.ExpressionBinding(w)
            self.binding.bind(obj, row.prop)
            w.setKeyboardTracking(False)  # "1200" takes effect on Enter, not at 1, 12 and 120 mm
            self.signal = w.valueChanged
        elif self.kind == "App::PropertyInteger":
            w = QtGui.QSpinBox()
            w.setRange(int(row.minimum if row.minimum is not None else 0), int(row.maximum or 1000000))
            w.setKeyboardTracking(False)
            self.signal = w.valueChanged
        elif self.kind in ("App::PropertyFloat", "App::PropertyPercent"):
            w = QtGui.QDoubleSpinBox()
            w.setDecimals(row.decimals if row.decimals is not None else 4)
            w.setRange(
                row.minimum if row.minimum is not None else -1e12, row.maximum if row.maximum is not None else 1e12
            )
            w.setSingleStep(row.step if row.step is not None else 0.1)
            w.setKeyboardTracking(False)
            self.signal = w.valueChanged
        elif self.kind == "App::PropertyBool":
            w = QtGui.QCheckBox()
            self.signal = w.toggled
        elif self.kind == "App::PropertyEnumeration":
            w = QtGui.QComboBox()
            w.addItems(list(obj.getEnumerationsOfProperty(row.prop)))
            self.signal = w.currentIndexChanged
        elif self.kind == "App::PropertyString":
            w = QtGui.QLineEdit()
            self.signal = w.editingFinished
        else:
            raise TypeError("no panel widget for %s (%s)" % (row.prop, self.kind))
        if row.suffix and hasattr(w, "setSuffix"):
            w.setSuffix(row.suffix)
        w.setObjectName(row.prop)
        w.setToolTip(translate("App::Property", obj.getDocumentationOfProperty(row.prop)))
        w.setSizePolicy(QtGui.QSizePolicy.Expanding, QtGui.QSizePolicy.Fixed)
        # wide enough for "1500.00 mm": a narrow combo view puts the label above instead
        w.setMinimumWidth(0 if self.kind == "App::PropertyBool" else 120)
        if self.kind == "App::PropertyBool":
            w.setText(translate(CONTEXT, row.label))
        self.widget = w

    def load(self, obj):
        """Shows the property's value (no signal)."""
        w, v = self.widget, getattr(obj, self.prop)
        w.blockSignals(True)
        try:
            if self.kind in QUANTITY_UNITS:
                w.setProperty("rawValue", float(v.Value))
            elif self.kind == "App::PropertyInteger":
                w.setValue(int(v))
            elif self.kind in ("App::PropertyFloat", "App::PropertyPercent"):
                w.setValue(float(v) * self.row.scale)
            elif self.kind == "App::PropertyBool":
                w.setChecked(bool(v))
            elif self.kind == "App::PropertyEnumeration":
                items = list(obj.getEnumerationsOfProperty(self.prop))
                if [w.itemText(i) for i in range(w.count())] != items:
                    w.clear()
                    w.addItems(items)
                w.setCurrentIndex(items.index(v) if v in items else 0)
            else:
                w.setText(str(v))
        finally:
            w.blockSignals(False)
        self.keep(self.current(obj))

    def keep(self, exact):
        """Remembers the exact value behind what the field now shows: a field shows fewer digits
        than a value may have (1234.5 mm as "1.23 m" under MKS, 0.0512 as "5.1 %"), and an edit of
        another field must not write the rounded one back."""
        self.shown, self.exact = self._raw(), exact

    def set_exact(self, value):
        """Shows ``value`` (internal units) and keeps it exact (an aimed angle)."""
        if self.kind in QUANTITY_UNITS:
            self.widget.setProperty("rawValue", float(value))
        else:
            self.widget.setValue(float(value) * self.row.scale)
        self.keep(float(value))

    def _raw(self):
        w = self.widget
        if self.kind in QUANTITY_UNITS:
            return float(w.property("rawValue"))
        if self.kind in ("App::PropertyFloat", "App::PropertyPercent"):
            return float(w.value())
        return None

    def value(self):
        """The widget's value, in the property's internal units (the exact value behind it while
        the field shows what it was given)."""
        w = self.widget
        raw = self._raw()
        if raw is not None and self.shown == raw:
            return self.exact
        if self.kind in QUANTITY_UNITS:
            return raw
        if self.kind == "App::PropertyInteger":
            return int(w.value())
        if self.kind in ("App::PropertyFloat", "App::PropertyPercent"):
            return raw / self.row.scale
        if self.kind == "App::PropertyBool":
            return bool(w.isChecked())
        if self.kind == "App::PropertyEnumeration":
            return w.currentText()
        return w.text()

    def current(self, obj):
        v = getattr(obj, self.prop)
        return float(v.Value) if self.kind in QUANTITY_UNITS else v

    def differs(self, obj):
        return differ(self.value(), self.current(obj))

    def literal(self, value):
        return python_literal(self.kind, value)


class PointField:
    """The u and v fields of a point of the base, and its Pick button. On a mesh u and v are mm
    (along and across its longest extent from its centre): unit-aware fields; on a face they are
    its surface parameters: plain numbers."""

    def __init__(self, obj, row, loader=None, lengths=False):
        self.row, self.prefix, self.lengths = row, row.prefix, lengths
        if lengths:
            self.u, self.v = (freecad_widget(loader, "Gui::QuantitySpinBox") for _ in range(2))
        else:
            self.u, self.v = QtGui.QDoubleSpinBox(), QtGui.QDoubleSpinBox()
        for w, axis in ((self.u, "U"), (self.v, "V")):
            if lengths:
                w.setProperty("unit", "mm")
                w.setProperty("minimum", -1e12)
                w.setProperty("maximum", 1e12)
            else:
                w.setDecimals(6)
                w.setRange(-1e12, 1e12)
                w.setSingleStep(0.01)
            w.setKeyboardTracking(False)
            w.setObjectName(row.prefix + axis)
            w.setToolTip(translate("App::Property", obj.getDocumentationOfProperty(row.prefix + axis)))
            w.setSizePolicy(QtGui.QSizePolicy.Expanding, QtGui.QSizePolicy.Fixed)
            w.setMinimumWidth(50)
        self.pick = QtGui.QPushButton(translate("GeodesicPatterns", "Pick"))
        self.pick.setCheckable(True)
        self.pick.setObjectName("pick" + row.prefix)
        self.pick.setToolTip(translate("GeodesicPatterns", "Click on the face in the 3D view to place this point"))
        self.face = getattr(obj, row.prefix + "Face", None)
        self.widget = QtGui.QWidget()
        lay = QtGui.QGridLayout(self.widget)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.u, 0, 0)
        lay.addWidget(self.v, 0, 1)
        lay.addWidget(self.pick, 1, 0, 1, 2)
        self.signals = (self.u.valueChanged, self.v.valueChanged)

    def _get(self, w):
        return float(w.property("rawValue")) if self.lengths else float(w.value())

    def _set(self, w, x):
        w.blockSignals(True)
        if self.lengths:
            w.setProperty("rawValue", float(x))
        else:
            w.setValue(float(x))
        w.blockSignals(False)

    def props(self):
        return [self.prefix + "U", self.prefix + "V"] + ([self.prefix + "Face"] if self.face is not None else [])

    def load(self, obj):
        self.place((getattr(obj, self.prefix + "U"), getattr(obj, self.prefix + "V")))
        self.face = getattr(obj, self.prefix + "Face", None)

    def values(self):
        """u, v (the exact values behind the six decimals shown, while untouched) and the face."""
        vals = [x if self._get(w) == shown else self._get(w) for w, (shown, x) in zip((self.u, self.v), self.exact)]
        return vals + ([int(self.face)] if self.face is not None else [])

    def changes(self, obj):
        return [(p, v, repr(v)) for p, v in zip(self.props(), self.values()) if differ(v, getattr(obj, p))]

    def take(self, surface, pnt, panel):
        """A click on the base at ``pnt`` while Pick is down: the point goes there."""
        self.place(surface.uv_of_point(pnt))

    def place(self, uv):
        """Puts the point at the base's parameters uv (u, v[, face])."""
        self.exact = []
        for w, x in ((self.u, uv[0]), (self.v, uv[1])):
            self._set(w, x)
            self.exact.append((self._get(w), float(x)))
        if self.face is not None:
            self.face = int(uv[2]) if len(uv) > 2 else 0


# The task panel that is open, if one is (for scripts and the GUI tests): OPEN[-1].
OPEN = []

# Panels that closed, kept with the widgets Python made for them until Qt has deleted their form
# (see retire()).
RETIRED = []


def retire(panel):
    """Keeps a closing panel, its form and every widget Python made for it, until Qt has deleted
    the form; the panels retired before that are let go of now if their forms are gone.

    FreeCAD's task dialog lets go of the form by setting the panel's ``form`` to None, and Python
    then deletes the widgets in the middle of that call. Under PySide6 with Python 3.14 (FreeCAD
    1.1 on Debian testing) a widget whose Python side was let go of while Qt was still deleting it
    made Shiboken free it twice: FreeCAD aborted ("double free or corruption", "free(): invalid
    size") at OK of the pattern's panel in about one run of the GUI smoke test in two. Kept, every
    Python side still exists when Qt deletes its widget and is merely told so. The next panel to
    open or close lets go of it."""
    let_go_of_retired()
    panel.kept_form = panel.form
    RETIRED.append(panel)


def let_go_of_retired():
    """Lets go of the retired panels whose forms Qt has deleted (at every panel's open and close)."""
    sb = shiboken()
    RETIRED[:] = [p for p in RETIRED if sb.isValid(p.kept_form)]


def freecad_widget(loader, class_name):
    """A new widget of one of FreeCAD's classes (Gui::QuantitySpinBox), through its UiLoader.
    FreeCAD wraps the widgets it makes without PySide learning when Qt deletes them; a wrapper of
    a deleted widget that something still holds (a findChildren of the main window keeps them
    all) is handed out again for a new widget Qt makes at the same address, dead ("Internal C++
    object already deleted"). Such a widget is left to Qt, hidden and without a parent, and
    another one made. Under PySide6 (FreeCAD 1.1) such a wrapper can pass Shiboken's check and
    still refuse its signals ("Signal source has been deleted"): a signal is connected once to
    tell."""
    sb = shiboken()

    def noop(*_):
        pass

    def usable(w):
        if not sb.isValid(w):
            return False
        try:
            w.objectNameChanged.connect(noop)
            w.objectNameChanged.disconnect(noop)
        except RuntimeError:
            return False
        return True

    for _ in range(16):
        w = loader.createWidget(class_name)
        if usable(w):
            return w
    raise RuntimeError("FreeCAD made no usable %s widget: reopen the panel" % class_name)


class Aim:
    """The Aim button of an angle field: the next click on the base sets the angle to the
    direction from the point ``prefix`` (as the panel has it) towards the click."""

    def __init__(self, field, prefix):
        self.field, self.prefix = field, prefix
        self.pick = QtGui.QPushButton(translate("GeodesicPatterns", "Aim"))
        self.pick.setCheckable(True)
        self.pick.setObjectName("aim" + field.prop)
        self.pick.setToolTip(
            translate("GeodesicPatterns", "Click on the face in the 3D view: the direction points there")
        )
        self.widget = QtGui.QWidget()
        lay = QtGui.QHBoxLayout(self.widget)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(field.widget, 1)
        lay.addWidget(self.pick)

    def take(self, surface, pnt, panel):
        point = next((p for p in panel.points if p.prefix == self.prefix), None)
        uv = point.values() if point is not None else surface.default_uv()
        if len(getattr(surface, "faces", ())) <= 1:
            uv = uv[:2]
        self.field.set_exact(surface.angle_towards(uv, pnt))


ROW_GAP = 3  # px above and below each row's label and field


def padded(widget):
    """The widget in a box with ROW_GAP above and below it."""
    box = QtGui.QWidget()
    lay = QtGui.QVBoxLayout(box)
    lay.setContentsMargins(0, ROW_GAP, 0, ROW_GAP)
    lay.addWidget(widget)
    return box


def obj_ref(obj):
    """An object as Python text for the console."""
    return "App.getDocument(%r).getObject(%r)" % (obj.Document.Name, obj.Name)


class EditPanel:
    """A task panel editing ``obj`` with the rows ROWS (Row, PointRow); ``created``: the object
    was just made by a command (Cancel removes it; the command opened the transaction)."""

    TITLE = ""
    ICON = None
    ROWS = ()
    SWITCH = "Method"  # the property whose value says which rows (Row.methods) are shown

    def __init__(self, obj, created):
        let_go_of_retired()
        self.obj = obj
        self.doc = obj.Document
        self.created = created
        self.closed = False
        if not created:
            self.doc.openTransaction("Edit %s" % obj.Label)
        self.form = self.build()
        self.load()
        self.original = self.values()
        for f in self.fields:
            f.signal.connect(self.update)
        for p in self.points:
            for s in p.signals:
                s.connect(self.update)
        self.pickers = self.points + self.aims  # the Pick and Aim buttons: a click on the base
        for p in self.pickers:
            p.pick.toggled.connect(lambda on, p=p: self.start_picking(p, on))
        self.picking = None
        if self.pickers:
            Gui.Selection.addObserver(self)
        self.preview = None
        self.full_seconds = 0.0  # how long the last preview on the full mesh took
        self.refine_timer = QtCore.QTimer()
        self.refine_timer.setSingleShot(True)
        self.refine_timer.timeout.connect(self.refine)
        self.show_rows()
        self.show_result()
        OPEN.append(self)

    # the form
    def build(self):
        form = QtGui.QWidget()
        form.setObjectName(type(self).__name__)
        form.setWindowTitle(translate(CONTEXT, self.TITLE))
        if self.ICON:
            from ... import icon

            form.setWindowIcon(QtGui.QIcon(icon(self.ICON)))
        lay = QtGui.QFormLayout(form)
        # narrow combo views: a label above its field rather than fields pushed off the panel
        lay.setRowWrapPolicy(QtGui.QFormLayout.WrapLongRows)
        lay.setFieldGrowthPolicy(QtGui.QFormLayout.AllNonFixedFieldsGrow)
        # the rows' gaps are their own margins: a hidden row (another method's) leaves none
        lay.setVerticalSpacing(0)
        self.base = QtGui.QLabel(self.base_text())
        self.base.setObjectName("faceName")
        self.base.setWordWrap(True)
        lay.addRow(translate(CONTEXT, self.BASE_LABEL), self.base)
        loader = Gui.UiLoader()
        self.fields, self.points, self.rows, self.aims = [], [], [], []
        for row in self.ROWS:
            if isinstance(row, PointRow):
                if row.prefix + "U" not in self.obj.PropertiesList:
                    continue
                base = (getattr(self.obj, "Face", None) or (None,))[0]
                on_mesh = base is not None and base.isDerivedFrom("Mesh::Feature")
                field = PointField(self.obj, row, loader, lengths=on_mesh)
                self.points.append(field)
            else:
                if row.prop not in self.obj.PropertiesList:
                    continue  # an object of an older version, before this property
                field = Field(self.obj, row, loader)
                self.fields.append(field)
                if row.aim:
                    aim = Aim(field, row.aim)
                    self.aims.append(aim)
            if isinstance(field, Field) and field.kind == "App::PropertyBool":
                label = QtGui.QLabel()  # the check box carries its label
            else:
                label = QtGui.QLabel(translate(CONTEXT, row.label))
                label.setWordWrap(True)
            shown = padded(self.aims[-1].widget if self.aims and self.aims[-1].field is field else field.widget)
            label.setContentsMargins(0, ROW_GAP, 0, ROW_GAP)
            lay.addRow(label, shown)
            self.rows.append((row, label, shown))
        self.extra_rows(lay)
        self.dependents = None
        if self.obj.InList:  # objects that depend on this one: previewed with it only when asked
            self.dependents = QtGui.QCheckBox(translate("GeodesicPatterns", "Update dependent objects"))
            self.dependents.setObjectName("updateDependents")
            self.dependents.setToolTip(translate("GeodesicPatterns", "Recompute the objects that depend on this one at every edit too (otherwise at OK)"))  # fmt: skip
            lay.addRow(self.dependents)
        self.result = QtGui.QLabel()
        self.result.setObjectName("result")
        self.result.setWordWrap(True)
        lay.addRow(self.result)
        return form

    BASE_LABEL = "Face"

    def base_text(self):
        o = self.obj
        if hasattr(o, "Face"):
            return base_label(o.Face)
        for name in ("Pattern", "Source", "Panels"):
            src = getattr(o, name, None)
            if src is not None and hasattr(src, "Label"):
                return src.Label
        return "-"

    def extra_rows(self, layout):
        """More rows of a panel (buttons, a folder), after the property rows."""

    def load(self):
        for f in self.fields + self.points:
            f.load(self.obj)

    def show_rows(self):
        """Shows the rows of the object's current method (its SWITCH property) only."""
        method = getattr(self.obj, self.SWITCH, None)
        for row, label, widget in self.rows:
            on = row.methods is None or method in row.methods
            label.setVisible(on)
            widget.setVisible(on)

    # edits
    def changes(self):
        """[(property, value, Python literal)] the widgets differ in from the object."""
        out = [(f.prop, f.value(), f.literal(f.value())) for f in self.fields if f.differs(self.obj)]
        for p in self.points:
            out += p.changes(self.obj)
        return out

    def update(self, *_):
        """Applies the edits through the console and recomputes (the preview)."""
        if self.closed:
            return
        changes = self.changes()
        if not changes:
            return
        ref = obj_ref(self.obj)
        try:
            for prop, _value, text in changes:
                Gui.doCommand("%s.%s = %s" % (ref, prop, text))
            coarse = self.can_coarsen() and self.full_seconds > COARSE_AFTER
            self.set_coarsening(COARSENING if coarse else 1.0)
            seconds = self.recompute_preview()
            if coarse:
                self.refine_timer.start(int(1000 * REFINE_AFTER))  # restarted by every edit
            else:
                self.full_seconds = seconds
        except Exception as e:  # a value the property refuses: say so, keep the panel open
            App.Console.PrintError("%s: %s\n" % (translate(CONTEXT, self.TITLE), e))
        self.load()
        self.show_rows()
        self.show_result()

    def recompute_preview(self):
        """Recomputes the edited object (and its dependents when the box is ticked); seconds."""
        t0 = time.monotonic()
        if self.dependents is not None and self.dependents.isChecked():
            Gui.doCommand("App.getDocument(%r).recompute()" % self.doc.Name)
        else:
            Gui.doCommand("App.getDocument(%r).recompute([%s])" % (self.doc.Name, obj_ref(self.obj)))
        return time.monotonic() - t0

    def can_coarsen(self):
        """Whether an edit may be previewed on a coarser mesh first: an object on a tessellated
        face (not a mesh base, whose triangles are its own), dependents not previewed with it."""
        base = (getattr(self.obj, "Face", None) or (None,))[0]
        return (
            "MaxEdgeLength" in self.obj.PropertiesList
            and base is not None
            and not base.isDerivedFrom("Mesh::Feature")
            and not (self.dependents is not None and self.dependents.isChecked())
        )

    def coarsening(self):
        return preview_coarsening(self.obj)

    def set_coarsening(self, factor):
        proxy = getattr(self.obj, "Proxy", None)
        if proxy is None or factor == self.coarsening():
            return
        if factor == 1.0:
            del proxy.preview_coarsening
        else:
            proxy.preview_coarsening = factor
        self.obj.touch()

    def refine(self):
        """The full mesh, once the user has paused (or before OK): the coarse preview replaced."""
        self.refine_timer.stop()
        if self.closed or self.coarsening() == 1.0:
            return
        self.set_coarsening(1.0)
        try:
            self.full_seconds = self.recompute_preview()
        except Exception as e:
            App.Console.PrintError("%s: %s\n" % (translate(CONTEXT, self.TITLE), e))
        self.show_result()

    def result_text(self, obj):
        raise NotImplementedError

    def show_result(self):
        if getattr(self, "preview", None) is not None:
            self.preview.update()
        o = self.obj
        if "Invalid" in o.State or "Error" in o.State:
            self.result.setText(translate("GeodesicPatterns", "Not computed: see the report view for the reason."))
        else:
            try:
                text = self.result_text(o)
            except Exception as e:  # a result property of an older document, missing
                text = str(e)
            if self.coarsening() > 1:
                text += (
                    "\n"
                    + translate(
                        "GeodesicPatterns", "Preview on a mesh %gx coarser; the full mesh follows when you pause."
                    )
                    % self.coarsening()
                )
            self.result.setText(text)

    # picking a point on the base
    def start_picking(self, point, on):
        if on:
            for p in self.pickers:
                if p is not point and p.pick.isChecked():
                    p.pick.setChecked(False)
            self.picking = point
            Gui.Selection.clearSelection()
        elif self.picking is point:
            self.picking = None

    def addSelection(self, doc, obj_name, sub, pnt):
        """Selection observer: a click on the base while a Pick (Aim) button is down places its
        point (aims its angle)."""
        point = self.picking
        if point is None:
            return
        base, subs = self.obj.Face
        if obj_name != base.Name or (subs and sub not in subs):
            App.Console.PrintWarning(
                "%s: %s %s\n"
                % (translate(CONTEXT, self.TITLE), translate("GeodesicPatterns", "click on"), base_label(self.obj.Face))
            )
            return
        from ...features.links import linked_surface

        try:
            point.take(linked_surface(self.obj.Face), pnt, self)
        except ValueError as e:  # (aiming at the point itself)
            App.Console.PrintWarning("%s: %s\n" % (translate(CONTEXT, self.TITLE), e))
            return
        point.pick.setChecked(False)
        self.update()

    # OK and Cancel
    def accept(self):
        if self.closed:
            return True
        self.full_seconds = 0.0  # what OK keeps is computed on the full mesh
        self.update()
        self.refine()
        if any("Touched" in o.State for o in self.doc.Objects):  # the dependents, at the latest now
            Gui.doCommand("App.getDocument(%r).recompute()" % self.doc.Name)
        self.doc.commitTransaction()
        return self._close()

    def reject(self):
        if self.closed:
            return True
        self.refine_timer.stop()
        self.set_coarsening(1.0)
        doc = self.doc
        if self.created:
            # the command's transaction made the object: removed in it, the transaction aborted
            # (no undo step); the console shows the removal
            Gui.doCommand("App.getDocument(%r).removeObject(%r)" % (doc.Name, self.obj.Name))
            doc.abortTransaction()
            doc.recompute()
        else:
            edited = [p for p, v in self.values().items() if v != self.original[p]]
            doc.abortTransaction()
            # the console shows what Cancel restored, as the Python that does it
            ref = obj_ref(self.obj)
            for prop in edited:
                Gui.doCommand("%s.%s = %s" % (ref, prop, self.literal(prop)))
            Gui.doCommand("App.getDocument(%r).recompute()" % doc.Name)
        return self._close()

    def values(self):
        """{property: value} of the edited properties, as the object has them."""
        out = {f.prop: f.current(self.obj) for f in self.fields}
        for p in self.points:
            out.update({name: getattr(self.obj, name) for name in p.props()})
        return out

    def literal(self, prop):
        """The object's value of an edited property as Python text."""
        field = next((f for f in self.fields if f.prop == prop), None)
        value = getattr(self.obj, prop)
        return field.literal(field.current(self.obj)) if field is not None else repr(value)

    def _close(self):
        self.closed = True
        self.refine_timer.stop()
        if self.pickers:
            Gui.Selection.removeObserver(self)
        if self.preview is not None:
            self.preview.remove()
        self.cleanup()
        self._release()
        retire(self)
        Gui.Control.closeDialog()
        if not self.created and Gui.ActiveDocument is not None:
            Gui.ActiveDocument.resetEdit()
        return True

    def _release(self):
        """Drops the panel's references to the widgets FreeCAD made (its QuantitySpinBox): their
        Python side is not told when Qt deletes them, and one held after that is handed out again,
        dead, for a new widget at the same address (see freecad_widget). The widgets Python made
        are kept with the panel (retire)."""
        for f in self.fields:
            f.signal = f.binding = None
            if f.kind in QUANTITY_UNITS:
                f.widget = None
        for p in self.points:
            if p.lengths:
                p.u = p.v = p.signals = None
        if OPEN and OPEN[-1] is self:
            OPEN.pop()

    def cleanup(self):
        pass

    def getStandardButtons(self):
        return ok_cancel()
