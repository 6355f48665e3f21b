"""The parametric Admissibility object: the material check of every panel of a Panels object
(the thesis' Tab. 2 with the stresses) in a Spreadsheet, and "Make admissible"."""

from ..compute import fabrication
from . import kinds
from .base import Feature, add_enum, add_property

GROUP = "Admissibility"
RESULT = "Result"


class AdmissibilityFeature(Feature):
    TYPE = kinds.ADMISSIBILITY
    RESULTS_IN_MEMORY = "result"

    @staticmethod
    def setup(obj):
        add_property(obj, "App::PropertyLink", "Panels", GROUP, "The Panels object to check")
        add_property(
            obj,
            "App::PropertyFile",
            "MaterialsFile",
            GROUP,
            "Optional: a materials file of your own (JSON, the format of Resources/materials)",
        )
        names = sorted(fabrication.load_materials(obj.MaterialsFile or None))
        add_enum(obj, "Material", GROUP, "The plank material", names)
        add_property(
            obj,
            "App::PropertyLength",
            "Thickness",
            GROUP,
            "Plank thickness (0: the material's first typical thickness)",
            0.0,
        )
        add_property(obj, "App::PropertyLink", "Table", GROUP, "The spreadsheet the table is written to")
        add_property(obj, "App::PropertyBool", "Admissible", RESULT, "Every panel passes", read_only=True)
        add_property(obj, "App::PropertyFloat", "MaxUtilisation", RESULT, "Largest utilisation ratio", read_only=True)
        add_property(
            obj,
            "App::PropertyLength",
            "AdmissibleWidth",
            RESULT,
            "The widest plank every panel allows (tensile limit d_max and the combined check)",
            read_only=True,
        )
        add_property(obj, "App::PropertyLength", "UsedThickness", RESULT, "The thickness checked", read_only=True)
        add_property(obj, "App::PropertyStringList", "Failing", RESULT, "Panels that fail", read_only=True)
        add_property(obj, "App::PropertyFloat", "MaterialConstant", RESULT, "C = sqrt(2 sigma_max / E)", read_only=True)

    def execute(self, obj):
        pan = obj.Panels
        kinds.require(pan, kinds.PANELS, "Admissibility: link a Panels object in the Panels property")
        materials = fabrication.load_materials(obj.MaterialsFile or None)
        res = pan.Proxy.panels_result(pan)
        mesh = pan.Proxy.panels_mesh(pan)
        check = fabrication.check_panels(res, mesh, obj.Material, obj.Thickness.Value or None, materials)
        self.result = check
        obj.Admissible = check.admissible
        obj.MaxUtilisation = check.max_utilisation
        obj.AdmissibleWidth = check.admissible_width if check.admissible_width < 1e300 else 0.0
        obj.UsedThickness = check.thickness
        obj.Failing = check.failing
        obj.MaterialConstant = fabrication.material_constant(materials[obj.Material])
        if obj.Table is not None:
            fill_sheet(obj.Table, check.table())


def fill_sheet(sheet, rows):
    """Writes rows of strings into a Spreadsheet, from A1."""
    sheet.clearAll()
    for i, row in enumerate(rows):
        for j, value in enumerate(row):
            cell = "%s%d" % (chr(ord("A") + j), i + 1)
            sheet.set(cell, ("'" + value) if not _is_number(value) else value)
    sheet.recompute()
    sheet.purgeTouched()  # filled by its Admissibility object, which recomputes it


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def make_admissible(adm, max_rounds=8, shrink=0.97):
    """Recomputes the pattern and its panels at the largest width that passes: the pattern's
    width (and the panels' own, if set) drops to `shrink` times the admissible width until every
    panel passes. Returns the width found. Raises ValueError when the failure is not the width's
    (bending or shear from the thickness), saying what to change."""
    doc = adm.Document
    pan = adm.Panels
    pat = pan.Pattern
    doc.recompute()
    for _ in range(max_rounds):
        if adm.Admissible:
            return pat.Width.Value
        res = adm.Proxy.result
        if adm.AdmissibleWidth.Value <= 0:
            worst = max(res.rows, key=lambda r: r.utilisation)
            raise ValueError(
                "panel %s is not admissible at any width: bending %.1f and shear %.2f N/mm2 from the "
                "thickness %.1f mm (utilisation %.2f); choose a thinner plank or another material"
                % (worst.id, worst.sigma_b, worst.tau, res.thickness, worst.utilisation)
            )
        width = shrink * min(adm.AdmissibleWidth.Value, pat.Width.Value)
        pat.Width = width
        if pan.PanelWidth.Value:
            pan.PanelWidth = width
        doc.recompute()
    if not adm.Admissible:
        raise ValueError("no admissible width found in %d rounds (last %.1f mm)" % (max_rounds, pat.Width.Value))
    return pat.Width.Value
