"""Toolbar and menu commands. Each opens a transaction (undo works) and runs its action
through FreeCADGui.doCommand, so the equivalent Python appears in the console."""

import os

import FreeCAD as App
import FreeCADGui as Gui

from .. import icon
from ..features import kinds
from ..features.links import face_name, linked_surface
from . import QT_TRANSLATE_NOOP, translate
from .task_panels.fabrication import AdmissibilityTaskPanel, LathsTaskPanel, NestingTaskPanel
from .task_panels.geodesic import CurvatureTaskPanel
from .task_panels.planks import PanelsTaskPanel, UnrollTaskPanel
from .task_panels.pattern import PatternTaskPanel
from .task_panels.web import WebTaskPanel

CONTEXT = "GeodesicPatterns"

SELECT_HINT = (
    "select a face of a Part or PartDesign object first (several faces of one object make a shell), or a Mesh object"
)


def _selected_face():
    """(object, sub-element names, the first one's picked point or None) of the selected base:
    the faces picked on one object (several faces make a shell), or a Mesh object."""
    for sel in Gui.Selection.getSelectionEx():
        names = list(sel.SubElementNames)
        pts = sel.PickedPoints
        shape = getattr(sel.Object, "Shape", None)
        plain = [face_name(s, shape) for s in names]
        faces = [p for p in plain if p is not None]
        if faces and shape is not None:
            i = plain.index(faces[0])
            return sel.Object, faces, (pts[i] if i < len(pts) else None)
        if sel.Object.isDerivedFrom("Mesh::Feature"):
            return sel.Object, [], (pts[0] if pts else None)
    return None


def _base_arguments(obj, subs):
    """The make_* call's base arguments as Python text: the object and its face(s)."""
    sub = subs[0] if len(subs) == 1 else (list(subs) or None)
    return "App.getDocument(%r).getObject(%r), %r" % (obj.Document.Name, obj.Name, sub)


def _surface(obj, subs):
    return linked_surface((obj, subs))


def idle():
    """No task panel is open: the commands that make or edit objects wait until it is closed
    (running one beside an open panel would leave an orphan and break the panel's Cancel)."""
    return not Gui.Control.activeDialog()


def _create_and_edit(doc, title, call, panel):
    """Runs `call` (the API call as Python text, ``name = api.make_...(...)``) through doCommand
    in a transaction, recomputes, and opens `panel(new_object)` (OK commits, Cancel aborts); on
    failure the transaction is aborted and the document kept."""
    import __main__

    if not idle():
        App.Console.PrintError("%s: %s\n" % (title, translate("GeodesicPatterns", "close the open task panel first")))
        return
    doc.openTransaction(title)
    try:
        Gui.doCommand("from freecad.geodesic_patterns import api")
        Gui.doCommand(call)
        variable = call.split("=", 1)[0].strip()
        new = getattr(__main__, variable)
        from .preferences import defaults_for

        for prop, literal in defaults_for(new):  # the user's preferences for new objects
            Gui.doCommand("%s.%s = %s" % (variable, prop, literal))
        Gui.doCommand("App.getDocument(%r).recompute()" % doc.Name)
        dialog = panel(new)
    except Exception as e:  # keep the document intact: undo the half-made object, close the transaction
        doc.abortTransaction()
        App.Console.PrintError("%s: %s\n" % (title, e))
        return
    Gui.Control.showDialog(dialog)


class ExampleRoofCommand:
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_ExampleRoof", "Adds the bundled example: a doubly curved B-spline roof, 40 m x 30 m")  # fmt: skip

    def GetResources(self):
        return {
            "Pixmap": icon("ExampleRoof"),
            "MenuText": QT_TRANSLATE_NOOP("GeodesicPatterns_ExampleRoof", "Example roof"),
            "ToolTip": self.TOOLTIP,
        }

    def IsActive(self):
        return idle()

    def Activated(self):
        if App.ActiveDocument is None:
            App.newDocument()
        doc = App.ActiveDocument
        doc.openTransaction("Example roof")
        Gui.doCommand("from freecad.geodesic_patterns import api")
        Gui.doCommand("api.make_example_roof(App.ActiveDocument)")
        Gui.doCommand("App.ActiveDocument.recompute()")
        doc.commitTransaction()
        Gui.SendMsgToActiveView("ViewFit")


class GeodesicCommand:
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Geodesic", "Straightest geodesic on a face: select a face, several faces or a mesh (the click point is the start), then set the direction and length")  # fmt: skip

    def GetResources(self):
        return {
            "Pixmap": icon("Geodesic"),
            "MenuText": QT_TRANSLATE_NOOP("GeodesicPatterns_Geodesic", "Geodesic"),
            "ToolTip": self.TOOLTIP,
        }

    def IsActive(self):
        return idle() and App.ActiveDocument is not None and _selected_face() is not None

    def Activated(self):
        picked = _selected_face()
        if picked is None:
            App.Console.PrintError("Geodesic: %s\n" % SELECT_HINT)
            return
        obj, subs, point = picked
        length = _surface(obj, subs).diagonal
        start = "" if point is None else ", point=(%r, %r, %r)" % (point.x, point.y, point.z)
        from .task_panels.geodesic import GeodesicTaskPanel

        _create_and_edit(
            obj.Document,
            "Geodesic",
            "_geo = api.make_geodesic(%s%s, angle=0.0, length=%r)" % (_base_arguments(obj, subs), start, length),
            lambda o: GeodesicTaskPanel(o, created=True),
        )


class ShortestGeodesicCommand:
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_ShortestGeodesic", "Shortest geodesic between two points of a face: select a face, several faces or a mesh (the click point is the start; a selected vertex, if any, is the end), then pick the end on the face")  # fmt: skip

    def GetResources(self):
        return {
            "Pixmap": icon("ShortestGeodesic"),
            "MenuText": QT_TRANSLATE_NOOP("GeodesicPatterns_ShortestGeodesic", "Shortest geodesic"),
            "ToolTip": self.TOOLTIP,
        }

    def IsActive(self):
        return idle() and App.ActiveDocument is not None and _selected_face() is not None

    def Activated(self):
        picked = _selected_face()
        if picked is None:
            App.Console.PrintError("Shortest geodesic: %s\n" % SELECT_HINT)
            return
        obj, subs, point = picked
        surface = _surface(obj, subs)
        start = point if point is not None else App.Vector(*surface.point_at(surface.default_uv()))
        end = None
        for sel in Gui.Selection.getSelectionEx():
            for s, p in zip(sel.SubElementNames, sel.PickedPoints):
                if s.startswith("Vertex"):
                    end = sel.Object.Shape.getElement(s).Point
        pick_end = end is None
        if end is None:  # a provisional end, to be picked in the task panel
            end = _provisional_end(surface, start)
        from .task_panels.shortest import ShortestTaskPanel

        _create_and_edit(
            obj.Document,
            "Shortest geodesic",
            "_sg = api.make_shortest_geodesic(%s, point_a=(%r, %r, %r), point_b=(%r, %r, %r))"
            % (_base_arguments(obj, subs), start.x, start.y, start.z, end.x, end.y, end.z),
            lambda o: ShortestTaskPanel(o, created=True, pick_end=pick_end),
        )


def _provisional_end(surface, start):
    """A point of the base away from ``start``, to be replaced by a pick: on the start's face a
    quarter of its parameter range along u, on a mesh a sixth of its size along its u axis."""
    uv = surface.uv_of_point((start.x, start.y, start.z))
    if surface.kind == "mesh":
        step = (surface.diagonal / 6.0, 0.0)
    else:
        u0, u1, _v0, _v1 = surface.faces[int(uv[2]) if len(uv) > 2 else 0].ParameterRange
        step = (0.25 * (u1 - u0), 0.0)
    for sign in (1.0, -1.0, 0.5, -0.5):
        cand = (uv[0] + sign * step[0], uv[1]) + tuple(uv[2:])
        try:
            return App.Vector(*surface.point_at(surface.check_uv(cand, "end")))
        except ValueError:
            continue
    return App.Vector(*surface.point_at(surface.default_uv()))


class _PanelCommand:
    """A command that makes an object (api.MAKE) and opens its task panel (PANEL: "module.Class").
    TITLE and TOOLTIP are marked for translation in the command's own context (its name), where
    FreeCAD looks them up."""

    TITLE = ICON = TOOLTIP = MAKE = PANEL = None  # PANEL: the task panel class

    def GetResources(self):
        return {"Pixmap": icon(self.ICON), "MenuText": self.TITLE, "ToolTip": self.TOOLTIP}

    def panel(self, obj):
        return self.PANEL(obj, created=True)


class _FaceFeatureCommand(_PanelCommand):
    """A command that makes a feature on the selected face (through the face's click point, at a
    width of the face's diagonal / WIDTH_DIVISOR) and opens its task panel."""

    WIDTH_DIVISOR = 30.0

    def IsActive(self):
        return idle() and App.ActiveDocument is not None and _selected_face() is not None

    def arguments(self, obj, subs, point):
        """The make_* call's arguments after the base, as Python text: the width and the click point."""
        width = round(_surface(obj, subs).diagonal / self.WIDTH_DIVISOR, 0) or 1.0
        start = "" if point is None else ", point=(%r, %r, %r)" % (point.x, point.y, point.z)
        return ", width=%r%s" % (width, start)

    def Activated(self):
        picked = _selected_face()
        if picked is None:
            App.Console.PrintError("%s: %s\n" % (self.TITLE, SELECT_HINT))
            return
        obj, subs, point = picked
        _create_and_edit(
            obj.Document,
            self.TITLE,
            "_new = api.%s(%s%s)" % (self.MAKE, _base_arguments(obj, subs), self.arguments(obj, subs, point)),
            self.panel,
        )


class GeodesicPatternCommand(_FaceFeatureCommand):
    TITLE, ICON, MAKE = (
        QT_TRANSLATE_NOOP("GeodesicPatterns_Pattern", "Geodesic pattern"),
        "GeodesicPattern",
        "make_pattern",
    )
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Pattern", "A family of geodesics at the plank width on a face: select a face, several faces or a mesh (the click point is on the source geodesic), then choose the method and the width")  # fmt: skip
    PANEL = PatternTaskPanel


class CurvatureAnalysisCommand(_FaceFeatureCommand):
    TITLE = QT_TRANSLATE_NOOP("GeodesicPatterns_Curvature", "Curvature analysis")
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Curvature", "The Gaussian curvature of a face, shown on its tessellation from blue (saddles, K < 0) through white to red (domes), with a colour bar in 1/m2: select a face, several faces or a mesh")  # fmt: skip
    ICON, MAKE = "CurvatureAnalysis", "make_curvature_analysis"
    PANEL = CurvatureTaskPanel

    def arguments(self, obj, subs, point):
        return ""  # the whole face: no width, no point


class GeodesicWebCommand(_FaceFeatureCommand):
    TITLE, ICON, MAKE = QT_TRANSLATE_NOOP("GeodesicPatterns_Web", "Geodesic web"), "GeodesicWeb", "make_web"
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Web", "Two or three families of geodesics crossing at a given angle (a gridshell's beams and joints): select a face, several faces or a mesh (the click point is on the first source geodesic)")  # fmt: skip
    WIDTH_DIVISOR = 20.0
    PANEL = WebTaskPanel


def _selected_object(*of_kinds):
    """The first selected workbench object of one of ``of_kinds`` (features.kinds), or None."""
    for sel in Gui.Selection.getSelectionEx():
        if kinds.is_a(sel.Object, *of_kinds):
            return sel.Object
    return None


class _DerivedFeatureCommand(_PanelCommand):
    """A command that makes a feature from a selected object (of the kind NEEDS) and opens its
    task panel."""

    NEEDS = SELECT = None

    def IsActive(self):
        return idle() and App.ActiveDocument is not None and _selected_object(self.NEEDS) is not None

    def Activated(self):
        src = _selected_object(self.NEEDS)
        if src is None:
            App.Console.PrintError("%s: select a %s object first\n" % (self.TITLE, self.SELECT))
            return
        doc = src.Document
        _create_and_edit(
            doc,
            self.TITLE,
            "_new = api.%s(App.getDocument(%r).getObject(%r))" % (self.MAKE, doc.Name, src.Name),
            self.panel,
        )


class PanelsCommand(_DerivedFeatureCommand):
    TITLE, ICON, MAKE, NEEDS, SELECT = (
        QT_TRANSLATE_NOOP("GeodesicPatterns_Panels", "Panels"),
        "Panels",
        "make_panels",
        kinds.PATTERN,
        "Geodesic pattern",
    )
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Panels", "Developable planks along a geodesic pattern, as B-spline ruled faces coloured by their offset from the surface: select a geodesic pattern")  # fmt: skip
    PANEL = PanelsTaskPanel


class UnrollCommand(_DerivedFeatureCommand):
    TITLE, ICON, MAKE, NEEDS, SELECT = (
        QT_TRANSLATE_NOOP("GeodesicPatterns_Unroll", "Unroll"),
        "FlatPanels",
        "make_flat_panels",
        kinds.PANELS,
        "Panels",
    )
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Unroll", "The exact developments of the panels, side by side in the XY plane: select a Panels object")  # fmt: skip
    PANEL = UnrollTaskPanel


def _run_in_transaction(doc, title, lines):
    """Runs API lines through doCommand in one transaction; on failure undoes them (the design is
    kept as it was) and says why."""
    doc.openTransaction(title)
    try:
        Gui.doCommand("from freecad.geodesic_patterns import api")
        for line in lines:
            Gui.doCommand(line)
    except Exception as e:
        doc.abortTransaction()
        doc.recompute()
        App.Console.PrintError("%s: %s\n" % (title, e))
        return False
    doc.commitTransaction()
    return True


class AdmissibilityCommand(_DerivedFeatureCommand):
    """Checks the selected Panels against a material; the table goes to a spreadsheet."""

    TITLE, ICON, MAKE, NEEDS, SELECT = (
        QT_TRANSLATE_NOOP("GeodesicPatterns_Admissibility", "Admissibility"),
        "Admissibility",
        "make_admissibility",
        kinds.PANELS,
        "Panels",
    )
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Admissibility", "Checks every panel against a material (strain, width limit, bending, shear): select a Panels object, then choose the material and thickness; the thesis' Tab. 2 goes to a spreadsheet")  # fmt: skip
    PANEL = AdmissibilityTaskPanel


class MakeAdmissibleCommand:
    """Recomputes the pattern and panels of the selected Admissibility at the widest width that passes."""

    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_MakeAdmissible", "Narrows the pattern and its panels to the widest width every panel passes: select an Admissibility object")  # fmt: skip

    def GetResources(self):
        return {
            "Pixmap": icon("MakeAdmissible"),
            "MenuText": QT_TRANSLATE_NOOP("GeodesicPatterns_MakeAdmissible", "Make admissible"),
            "ToolTip": self.TOOLTIP,
        }

    def IsActive(self):
        return idle() and App.ActiveDocument is not None and _selected_object(kinds.ADMISSIBILITY) is not None

    def Activated(self):
        adm = _selected_object(kinds.ADMISSIBILITY)
        doc = adm.Document
        _run_in_transaction(
            doc,
            "Make admissible",
            [
                "_w = api.make_admissible(App.getDocument(%r).getObject(%r))" % (doc.Name, adm.Name),
                "App.Console.PrintMessage('Make admissible: width %.1f mm\\n' % _w)",
            ],
        )


class NestCommand(_DerivedFeatureCommand):
    """Cuts the selected flat planks to stock length and nests them onto boards."""

    TITLE, ICON, MAKE, NEEDS, SELECT = (
        QT_TRANSLATE_NOOP("GeodesicPatterns_Nest", "Nest on boards"),
        "Nesting",
        "make_nesting",
        kinds.FLAT_PANELS,
        "FlatPanels",
    )
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Nest", "Cuts the flat planks into stock-length pieces, joints staggered between neighbours, and places them onto boards or sheets of the stock catalogue (the one with the best yield unless you choose): select a FlatPanels object, then set the board, kerf, stock length and stagger")  # fmt: skip
    PANEL = NestingTaskPanel


class GridshellLathsCommand(_DerivedFeatureCommand):
    """The laths of the selected geodesic web, flat, with their nodes: for a timber gridshell."""

    TITLE, ICON, MAKE, NEEDS, SELECT = (
        QT_TRANSLATE_NOOP("GeodesicPatterns_GridshellLaths", "Gridshell laths"),
        "GeodesicWeb",
        "make_gridshell_laths",
        kinds.WEB,
        "GeodesicWeb",
    )
    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_GridshellLaths", "The laths of a geodesic web, flat with their nodes marked, their lengths between nodes, node IDs and crossing angles (export them with Export for the workshop): select a GeodesicWeb object")  # fmt: skip
    PANEL = LathsTaskPanel


class ShopDrawingsCommand:
    """The parametric shop drawings of the selected flat planks: TechDraw sheets and a schedule."""

    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_ShopDrawings", "TechDraw sheets (A3) of the flat planks, each dimensioned with its ID and ruling marks, and a schedule sheet, kept up to date on every recompute: select a FlatPanels object")  # fmt: skip

    def GetResources(self):
        return {
            "Pixmap": icon("ShopDrawings"),
            "MenuText": QT_TRANSLATE_NOOP("GeodesicPatterns_ShopDrawings", "Shop drawings"),
            "ToolTip": self.TOOLTIP,
        }

    def IsActive(self):
        return (
            idle()
            and App.ActiveDocument is not None
            and _selected_object(kinds.FLAT_PANELS, kinds.GRIDSHELL_LATHS) is not None
        )

    def Activated(self):
        flat = _selected_object(kinds.FLAT_PANELS, kinds.GRIDSHELL_LATHS)
        doc = flat.Document
        mine = _shop_drawings_of(flat)
        if mine is not None:  # one set of drawings per flat planks: they follow the planks, there is no second
            App.Console.PrintMessage(
                "%s already has its shop drawings, %s (%d sheets); they follow every recompute\n"
                % (flat.Label, mine.Label, len(mine.Pages))
            )
            Gui.Selection.clearSelection()
            Gui.Selection.addSelection(mine)
            return
        # the fabrication objects of the same planks, when there are: boards, material, utilisation
        if kinds.is_a(flat, kinds.GRIDSHELL_LATHS):  # gridshell laths: neither nested nor checked
            nest = adm = None
        else:
            nest = next((o for o in flat.InList if kinds.is_a(o, kinds.NESTING) and o.Source == flat), None)
            adm = _admissibility_of(flat.Source)
        from .task_panels.fabrication import ShopDrawingsTaskPanel

        _create_and_edit(
            doc,
            "Shop drawings",
            "_new = api.make_shop_drawings(App.getDocument(%r).getObject(%r), project=%r, nesting=%s, admissibility=%s)"
            % (
                doc.Name,
                flat.Name,
                doc.Label,
                "App.getDocument(%r).getObject(%r)" % (doc.Name, nest.Name) if nest else None,
                "App.getDocument(%r).getObject(%r)" % (doc.Name, adm.Name) if adm else None,
            ),
            lambda o: ShopDrawingsTaskPanel(o, created=True),
        )


def _shop_drawings_of(flat):
    """The ShopDrawings object of a FlatPanels object, or None."""
    return next((o for o in flat.InList if kinds.is_a(o, kinds.SHOP_DRAWINGS) and o.Source == flat), None)


def _admissibility_of(panels):
    """An Admissibility object of a Panels object, or None."""
    return next((o for o in panels.InList if kinds.is_a(o, kinds.ADMISSIBILITY) and o.Panels == panels), None)


class ExportCommand:
    """Writes the workshop's files for the selected nesting: DXF, CSV schedule, PDF and SVG pages.
    Writing files changes nothing in the document: it is no undo step. It asks before replacing
    files, and lists the files it wrote."""

    TOOLTIP = QT_TRANSLATE_NOOP("GeodesicPatterns_Export", "Writes panels.dxf (CUT, MARK, TEXT; every board and piece named), schedule.csv and the shop drawings as PDF and SVG into a folder: select a Nesting object")  # fmt: skip

    def GetResources(self):
        return {
            "Pixmap": icon("Export"),
            "MenuText": QT_TRANSLATE_NOOP("GeodesicPatterns_Export", "Export for the workshop"),
            "ToolTip": self.TOOLTIP,
        }

    def IsActive(self):
        return (
            idle()
            and App.ActiveDocument is not None
            and _selected_object(kinds.NESTING, kinds.GRIDSHELL_LATHS) is not None
        )

    def Activated(self):
        from .task_panels.fabrication import ExportTaskPanel

        laths = _selected_object(kinds.GRIDSHELL_LATHS)
        if laths is not None:
            from ..compute.gridshell import lath_files

            panel = ExportTaskPanel(
                laths, lambda folder, ask: self.export_laths(laths, folder, ask=ask), lambda folder: lath_files(folder)
            )
        else:
            from ..features.drawings import workshop_files

            nest = _selected_object(kinds.NESTING)
            panel = ExportTaskPanel(
                nest,
                lambda folder, ask: self.export(nest, folder, ask=ask),
                lambda folder: workshop_files(nest, folder, _shop_drawings_of(nest.Source)),
            )
        Gui.Control.showDialog(panel)

    @staticmethod
    def export(nest, folder, ask=None):
        """Exports a nesting's files into ``folder``; with ``ask`` (QMessageBox), asks before
        replacing files."""
        from ..features.drawings import workshop_files

        sd = _shop_drawings_of(nest.Source)
        adm = sd.Admissibility if sd is not None else None
        if adm is None:
            adm = _admissibility_of(nest.Source.Source)
        call = "api.export_workshop(%s, %r, drawings=%s, admissibility=%s, overwrite=%%r)" % (
            _ref(nest),
            folder,
            _ref(sd),
            _ref(adm),
        )
        return _write_files(nest.Document, workshop_files(nest, folder, sd), call, folder, ask)

    @staticmethod
    def export_laths(laths, folder, ask=None):
        """Writes laths.dxf and laths.csv into ``folder``; with ``ask`` (QMessageBox), asks before
        replacing them."""
        from ..compute.gridshell import lath_files

        call = "api.export_laths(%s, %r, overwrite=%%r)" % (_ref(laths), folder)
        return _write_files(laths.Document, lath_files(folder), call, folder, ask)


def _ref(o):
    """An object as Python text for the console, or None."""
    return "App.getDocument(%r).getObject(%r)" % (o.Document.Name, o.Name) if o is not None else "None"


def _write_files(doc, files, call, folder, ask):
    """Recomputes the document and runs ``call`` (the API call as Python text, its overwrite flag
    left as %r) through doCommand, which writes ``files``; asks first (``ask``: QMessageBox) when
    some exist, and without anyone to ask refuses to replace them. True when written."""
    Gui.doCommand("from freecad.geodesic_patterns import api")
    Gui.doCommand("App.getDocument(%r).recompute()" % doc.Name)  # results are made on recompute, not saved
    there = [f for f in files if os.path.exists(f)]
    if there and ask is not None:
        answer = ask.question(
            Gui.getMainWindow(),
            "Export for the workshop",
            "%d file(s) exist in %s already:\n%s\n\nReplace them?"
            % (len(there), folder, "\n".join(os.path.relpath(f, folder) for f in there[:12])),
            ask.Yes | ask.No,
            ask.No,
        )
        if answer != ask.Yes:
            App.Console.PrintMessage("Export for the workshop: nothing written (%d files exist)\n" % len(there))
            return None
    try:
        Gui.doCommand("_files = " + call % (bool(there) and ask is not None))
    except Exception as e:
        App.Console.PrintError("Export for the workshop: %s\n" % e)
        return None
    Gui.doCommand("print('\\n'.join(_files))")
    return True


COMMANDS = {
    "GeodesicPatterns_ExampleRoof": ExampleRoofCommand(),
    "GeodesicPatterns_Geodesic": GeodesicCommand(),
    "GeodesicPatterns_ShortestGeodesic": ShortestGeodesicCommand(),
    "GeodesicPatterns_Pattern": GeodesicPatternCommand(),
    "GeodesicPatterns_Web": GeodesicWebCommand(),
    "GeodesicPatterns_Curvature": CurvatureAnalysisCommand(),
    "GeodesicPatterns_Panels": PanelsCommand(),
    "GeodesicPatterns_Unroll": UnrollCommand(),
    "GeodesicPatterns_Admissibility": AdmissibilityCommand(),
    "GeodesicPatterns_MakeAdmissible": MakeAdmissibleCommand(),
    "GeodesicPatterns_Nest": NestCommand(),
    "GeodesicPatterns_GridshellLaths": GridshellLathsCommand(),
    "GeodesicPatterns_ShopDrawings": ShopDrawingsCommand(),
    "GeodesicPatterns_Export": ExportCommand(),
}
TOOLBAR = [
    "GeodesicPatterns_ExampleRoof",
    "GeodesicPatterns_Geodesic",
    "GeodesicPatterns_ShortestGeodesic",
    "GeodesicPatterns_Pattern",
    "GeodesicPatterns_Web",
    "GeodesicPatterns_Curvature",
    "GeodesicPatterns_Panels",
    "GeodesicPatterns_Unroll",
    "GeodesicPatterns_Admissibility",
    "GeodesicPatterns_MakeAdmissible",
    "GeodesicPatterns_Nest",
    "GeodesicPatterns_GridshellLaths",
    "GeodesicPatterns_ShopDrawings",
    "GeodesicPatterns_Export",
]
MENU = TOOLBAR


def register():
    for name, cmd in COMMANDS.items():
        Gui.addCommand(name, cmd)
