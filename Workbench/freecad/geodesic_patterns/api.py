"""Python API of the Geodesic Patterns workbench (headless: no GUI needed).

Typical use in the FreeCAD console or a script::

    from freecad.geodesic_patterns import api
    obj = api.make_geodesic(doc.getObject("Roof"), "Face1", uv=(0.5, 0.5), angle=30, length=20000)
    doc.recompute()
    obj.Shape            # a B-spline edge lying on the exact surface
    obj.TracedLength, obj.StopReason

Lower level, without document objects::

    mesh = api.mesh_from_face(face, max_edge_length=500)
    result = api.trace_on_face(face, (0.5, 0.5), angle=30, length=20000, mesh=mesh)
    result.edge, result.points, result.stop
"""

import os

import FreeCAD as App

from .compute import examples, workshop
from .compute.geodesics import (
    GeodesicResult,
    ShortestResult,
    direction_at,
    longest_direction,
    mesh_from_face,
    mesh_from_mesh_object,
    shortest_on_face,
    snap_to_geodesic,
    source_curve,
    trace_on_face,
)
from .compute.patterns import (
    LEVEL_SET_STARTS,
    PATTERN_METHODS,
    PatternResult,
    WebResult,
    default_uv,
    level_set_start_field,
    pattern_on_face,
    web_on_face,
)
from .compute.surfaces import FaceSurface, MeshSurface, ShellSurface, Surface, as_surface, edge_on_face
from .compute import fabrication, panels, patterns
from .compute.nesting import NESTING_DEFAULTS, board_choices
from .features import kinds
from .features.admissibility import AdmissibilityFeature
from .features.admissibility import make_admissible as run_make_admissible
from .features.base import length_argument
from .features.curvature import CurvatureAnalysisFeature
from .features.drawings import TEMPLATES, ShopDrawingsFeature, workshop_data, workshop_files
from .features.geodesic import GeodesicFeature
from .features.gridshell import GridshellLathsFeature
from .features.links import base_surface, new_face_feature, set_uv_property, start_uv
from .features.nesting import NestingFeature
from .features.panels import DEFAULTS as PANELS_DEFAULTS
from .features.panels import FlatPanelsFeature, PanelsFeature
from .features.pattern import DEFAULTS as PATTERN_DEFAULTS
from .features.pattern import GeodesicPatternFeature
from .features.shortest import ShortestGeodesicFeature
from .features.web import DEFAULTS as WEB_DEFAULTS
from .features.web import GeodesicWebFeature

__all__ = [
    "as_surface",
    "Surface",
    "FaceSurface",
    "ShellSurface",
    "MeshSurface",
    "GeodesicResult",
    "ShortestResult",
    "PatternResult",
    "default_uv",
    "mesh_from_face",
    "mesh_from_mesh_object",
    "direction_at",
    "trace_on_face",
    "edge_on_face",
    "make_geodesic",
    "shortest_on_face",
    "make_shortest_geodesic",
    "make_example_roof",
    "PATTERN_METHODS",
    "LEVEL_SET_STARTS",
    "WebResult",
    "web_on_face",
    "make_web",
    "level_set_start_field",
    "source_curve",
    "make_panels",
    "make_flat_panels",
    "make_admissibility",
    "make_admissible",
    "make_nesting",
    "make_shop_drawings",
    "make_gridshell_laths",
    "export_laths",
    "export_dxf",
    "export_schedule",
    "export_pages",
    "export_workshop",
    "workshop_files",
    "pattern_on_face",
    "make_pattern",
    "longest_direction",
    "snap_to_geodesic",
]



def _added(doc, type_id, feature_class, name, **properties):
    """A new object of ``type_id`` in ``doc`` with ``feature_class`` as its proxy, its
    ``properties`` set in the order given, and its view provider under the GUI."""
    obj = doc.addObject(type_id, name)
    feature_class(obj)
    for prop, value in properties.items():
        setattr(obj, prop, value)
    return _shown(obj)


def _shown(obj):
    """The new object with its view provider (gui/view_providers.py) when the GUI is up: the
    make_* functions are where the floors meet, as in FreeCAD's Draft workbench."""
    if App.GuiUp:
        from .gui import view_providers

        view_providers.give_view_provider(obj)
    return obj


def make_shortest_geodesic(
    base, sub_name="Face1", uv_a=None, uv_b=None, point_a=None, point_b=None, doc=None, name="ShortestGeodesic"
):
    """Creates a parametric ShortestGeodesic object on face ``sub_name`` of ``base`` between two
    points, each given as parameters (uv_a, uv_b) or as 3D points on the base (point_a,
    point_b, projected onto it); the base as for make_geodesic. Returns the object; call
    doc.recompute() to compute it."""
    surface, link = base_surface(base, sub_name)
    a = start_uv(surface, uv_a, point_a, "start", default=False, name="uv_a")
    b = start_uv(surface, uv_b, point_b, "end", default=False, name="uv_b")
    doc = doc or base.Document
    obj = doc.addObject("Part::FeaturePython", name)
    ShortestGeodesicFeature(obj)
    obj.Face = link
    set_uv_property(obj, "Start", a)
    set_uv_property(obj, "End", b)
    return _shown(obj)


def make_web(
    base,
    sub_name="Face1",
    width=WEB_DEFAULTS.width,
    families=WEB_DEFAULTS.families,
    angle=WEB_DEFAULTS.angle,
    uv=None,
    source_angle=0.0,
    point=None,
    doc=None,
    name="GeodesicWeb",
):
    """Creates a parametric GeodesicWeb object on face ``sub_name`` of ``base``; see web_on_face.
    The first source passes through ``uv`` or the 3D ``point`` on the base (the base as for
    make_geodesic). Returns the object; call doc.recompute()."""
    checked_width = length_argument(width, "the web width")
    patterns.WebSpec(width=checked_width, families=families, angle=angle)  # refuses what the web cannot be
    obj, uv = new_face_feature(GeodesicWebFeature, base, sub_name, uv, doc, name, point)
    obj.Width = checked_width
    obj.Families = int(families)
    obj.CrossingAngle = float(angle or 0.0)
    set_uv_property(obj, "Source", uv)
    obj.SourceAngle = float(source_angle or 0.0)
    return _shown(obj)


def make_panels(
    pattern,
    method=PANELS_DEFAULTS.method,
    panel_width=0.0,
    min_ruling_angle=PANELS_DEFAULTS.min_ruling_angle,
    tolerance=PANELS_DEFAULTS.tolerance,
    doc=None,
    name="Panels",
):
    """Creates a parametric Panels object along a GeodesicPattern object: "binormal" (rectifying
    developables, ``panel_width`` wide, 0: the pattern's width) or "tangent developable" (thesis
    Algorithm 5). One B-spline ruled face per panel within ``tolerance``; gaps, overlaps and
    offsets from the surface as results. Returns the object; call doc.recompute()."""
    kinds.require(pattern, kinds.PATTERN, "pattern must be a GeodesicPattern object")
    checked_panelwidth = length_argument(panel_width or 0.0, "panel_width", "the pattern's width")
    checked_fittolerance = length_argument(tolerance, "the fitting tolerance")
    # refuses what the planks cannot be, before anything is added
    panels.PanelsSpec(method=method, min_ruling_angle=float(min_ruling_angle), tolerance=checked_fittolerance)
    return _added(
        doc or pattern.Document,
        "Part::FeaturePython",
        PanelsFeature,
        name,
        Pattern=pattern,
        Method=method,
        PanelWidth=checked_panelwidth,
        MinRulingAngle=float(min_ruling_angle),
        FitTolerance=checked_fittolerance,
    )


def make_flat_panels(panels_obj, spacing=0.0, doc=None, name="FlatPanels"):
    """Creates a parametric FlatPanels object: the exact developments of a Panels object side by
    side in the XY plane (outline, centreline and ruling marks, labels at LabelPositions)."""
    kinds.require(panels_obj, kinds.PANELS, "panels must be a Panels object")
    checked_spacing = length_argument(spacing or 0.0, "the spacing of the flat panels", "a quarter of the widest")
    return _added(
        doc or panels_obj.Document,
        "Part::FeaturePython",
        FlatPanelsFeature,
        name,
        Source=panels_obj,
        Spacing=checked_spacing,
    )


def make_admissibility(panels_obj, material="Timber", thickness=0.0, doc=None, name="Admissibility"):
    """Creates a parametric Admissibility object checking every panel of a Panels object against
    a material (Resources/materials/materials.json, a user file, or MaterialsFile): |K|max,
    rho_min, edge strain, d_max = 2 rho_min C, bending, shear, utilisation. The table (the
    thesis' Tab. 2 with the stresses) goes to a Spreadsheet object (its Table property)."""
    kinds.require(panels_obj, kinds.PANELS, "panels must be a Panels object")
    materials = fabrication.load_materials()
    if material not in materials:
        raise ValueError("unknown material %r: use one of %s" % (material, ", ".join(sorted(materials))))
    doc = doc or panels_obj.Document
    checked_thickness = length_argument(
        thickness or 0.0, "the plank thickness", "the material's first typical thickness"
    )
    return _added(
        doc,
        "App::FeaturePython",
        AdmissibilityFeature,
        name,
        Panels=panels_obj,
        Material=material,
        Thickness=checked_thickness,
        Table=doc.addObject("Spreadsheet::Sheet", name + "Table"),
    )


def make_admissible(admissibility_obj):
    """Recomputes the pattern and panels of an Admissibility object at the largest width that
    passes and returns that width (mm); ValueError when no width can pass."""
    return run_make_admissible(admissibility_obj)


def make_nesting(
    flat_panels,
    board_length=None,
    board_width=None,
    kerf=NESTING_DEFAULTS.kerf,
    stock_length=NESTING_DEFAULTS.stock_length,
    joint_stagger=None,
    board=None,
    doc=None,
    name="Nesting",
):
    """Creates a parametric Nesting object: the flat planks of a FlatPanels object cut into pieces
    no longer than ``stock_length`` (0: the board length less two kerfs), each joint at least
    ``joint_stagger`` along the plank from its neighbours' joints (0: joints where they fall, in
    line; None: 1000 mm, or a quarter of a custom board's length when that is less), and placed
    onto boards (first-fit decreasing on shelves, each piece slid along its outline and turned
    end for end where that saves length). The board: ``board_length`` x
    ``board_width`` (a custom board), or ``board``, a name of the catalogue
    (Resources/stock/boards.json and the user's own), or "auto" (the default: the catalogue's
    board with the best yield). Results: Boards, BoardUsed, Pieces, Yield, BoardsLowerBound,
    MaxYield, PieceLabels, Joints."""
    kinds.require(flat_panels, kinds.FLAT_PANELS, "flat panels must be a FlatPanels object")
    custom = board_length is not None or board_width is not None  # (the other is then the default's)
    checked_boardlength = length_argument(
        NESTING_DEFAULTS.board_length if board_length is None else board_length, "board_length"
    )
    checked_boardwidth = length_argument(
        NESTING_DEFAULTS.board_width if board_width is None else board_width, "board_width"
    )
    if board is None:
        board = "custom" if custom else NESTING_DEFAULTS.board
    elif custom and board != "custom":
        raise ValueError("board=%r and a board size exclude each other: give one of them" % (board,))
    offered = board_choices()
    if board not in offered:
        raise ValueError("unknown board %r: use one of %s" % (board, ", ".join(offered)))
    checked_kerf = length_argument(kerf, "kerf", "no kerf")
    checked_stocklength = length_argument(stock_length or 0.0, "stock_length", "the board length less two kerfs")
    if joint_stagger is None:  # 1 m, or a quarter of a custom board's length on small boards
        d = NESTING_DEFAULTS
        joint_stagger = d.stagger_for_custom(checked_boardlength) if custom else d.joint_stagger
    checked_stagger = length_argument(joint_stagger, "joint_stagger", "joints where they fall")
    return _added(
        doc or flat_panels.Document,
        "Part::FeaturePython",
        NestingFeature,
        name,
        Source=flat_panels,
        BoardLength=checked_boardlength,
        BoardWidth=checked_boardwidth,
        Kerf=checked_kerf,
        StockLength=checked_stocklength,
        JointStagger=checked_stagger,
        Board=board,
    )


def make_gridshell_laths(web, lath_width=60.0, doc=None, name="GridshellLaths"):
    """Creates a parametric GridshellLaths object: the laths of a GeodesicWeb for a timber
    gridshell, ``lath_width`` wide, flat (a geodesic lath lies flat as a straight strip of its
    length), laid out one above the other with a line across each at its nodes. Results: Laths,
    LathIDs, Nodes, TotalLength, LongestLath, MaxBow (the largest bow of a lath's development:
    the lateral bending it would need, 0 along a geodesic). Returns the object; call
    doc.recompute()."""
    kinds.require(web, kinds.WEB, "the laths need a GeodesicWeb object")
    checked = length_argument(lath_width, "lath_width")
    return _added(
        doc or web.Document,
        "Part::FeaturePython",
        GridshellLathsFeature,
        name,
        Source=web,
        LathWidth=checked,
    )


def export_laths(laths, folder, overwrite=False):
    """Writes a GridshellLaths object's laths.dxf (each lath's outline on CUT, centreline and a
    line across it at every node on MARK, lath and node IDs with crossing angles on TEXT) and
    laths.csv (per lath: length, bow, nodes, the lengths between them, each node's position and
    angle; then per node: its point, angle and laths). Existing files are refused
    (FileExistsError) unless ``overwrite``. Returns the files written."""
    from .compute import gridshell

    shell = laths.Proxy.gridshell(laths)
    dxf, csv_path = gridshell.lath_files(folder)
    workshop.refuse_overwrite([dxf, csv_path], overwrite)
    return gridshell.write_lath_dxf(dxf, shell, overwrite=True) + gridshell.write_lath_schedule(
        csv_path, shell, overwrite=True
    )


def make_shop_drawings(
    flat_panels,
    project="",
    size="A3",
    material="",
    nesting=None,
    admissibility=None,
    doc=None,
    name="ShopDrawings",
):
    """Creates a parametric ShopDrawings object: TechDraw sheets (``size`` "A3" or "A1", ISO 7200
    title blocks with ``project``, or the document's label) of the flat planks of a FlatPanels
    object, each dimensioned (overall length and width) with its ID, rulings and centreline, and a
    schedule sheet; or of the laths of a GridshellLaths object, each with its nodes marked.
    ``nesting`` (a Nesting object of the same flat planks) adds each plank's pieces and boards to
    the schedule; ``admissibility`` (an Admissibility object of the same panels) its
    material, thickness and utilisation (``material`` is the text used without it). On every
    recompute it follows the planks: views, dimensions and sheets are added and removed as planks
    appear and vanish, every dimension is measured again and checked against the model, and the
    title blocks and schedule are filled again. Results: Planks, Scale, Dimensions, Pages.
    Returns the object; call doc.recompute()."""
    if size not in TEMPLATES:
        raise ValueError("unknown sheet size %r: use one of %s" % (size, ", ".join(TEMPLATES)))
    kinds.require(
        flat_panels,
        (kinds.FLAT_PANELS, kinds.GRIDSHELL_LATHS),
        "shop drawings need a FlatPanels or a GridshellLaths object",
    )
    if nesting is not None:
        kinds.require(nesting, kinds.NESTING, "nesting must be a Nesting object (or None)")
    if admissibility is not None:
        kinds.require(admissibility, kinds.ADMISSIBILITY, "admissibility must be an Admissibility object (or None)")
    return _added(
        doc or flat_panels.Document,
        "App::FeaturePython",
        ShopDrawingsFeature,
        name,
        Source=flat_panels,
        Nesting=nesting,
        Admissibility=admissibility,
        Project=project,
        Material=material,
        SheetSize=size,
    )


def _workshop(nesting, admissibility, material=""):
    flat = nesting.Source
    return workshop_data(flat.Panels, flat, nesting, admissibility, material, "export")


def export_dxf(nesting, path, per_board=False, admissibility=None, material="", overwrite=False):
    """Writes the nested boards of a Nesting object as DXF (layers CUT, MARK, TEXT; lines,
    polylines and text only): every piece with its label, every board with its name, material
    (from ``admissibility``, an Admissibility object of the same panels, or ``material``), size,
    yield and the pieces on it; one file per board with ``per_board``. Existing files are refused
    (FileExistsError) unless ``overwrite``. Returns the paths written."""
    shop = _workshop(nesting, admissibility, material)
    return workshop.write_dxf(
        path,
        nesting.Proxy.nested_boards(nesting),
        per_board=per_board,
        material=shop.material_text,
        overwrite=overwrite,
    )


def export_schedule(nesting, path, admissibility=None, material="", overwrite=False):
    """Writes the CSV schedule of a Nesting object's panels (ID, length, widths, area, material,
    thickness, utilisation, pieces, boards). An existing file is refused (FileExistsError) unless
    ``overwrite``. Returns the path."""
    res = nesting.Source.Proxy.flat_result(nesting.Source)
    shop = _workshop(nesting, admissibility, material)
    return workshop.write_schedule_csv(path, shop.schedule_rows(res.ids, res.flats), overwrite=overwrite)


def export_pages(pages, folder, stem="sheets", overwrite=False):
    """Writes TechDraw pages (the shop drawings: a ShopDrawings object or a list of pages) as PDF
    (one file when pdfunite is there, one a page otherwise) and one SVG a page. Needs FreeCAD's
    GUI (xvfb-run freecad ... where there is no display). Existing files are refused
    (FileExistsError) unless ``overwrite``. Returns the files written."""
    if not App.GuiUp:
        raise RuntimeError(
            "PDF and SVG export of TechDraw pages needs FreeCAD's GUI: run under the GUI "
            "(xvfb-run freecad ... where there is no display)"
        )
    from .gui import sheets

    if kinds.is_a(pages, kinds.SHOP_DRAWINGS):  # its sheets, in order
        pages = list(pages.Pages)
    return sheets.export_pages(pages, folder, stem, overwrite=overwrite)


def export_workshop(nesting, folder, drawings=None, admissibility=None, per_board=False, overwrite=False):
    """Writes what the workshop cuts from into ``folder``: panels.dxf (or one file a board with
    ``per_board``), schedule.csv, and with ``drawings`` (a ShopDrawings object; needs the GUI) its
    sheets as sheets/sheets.pdf and one SVG a sheet. Material, thickness and utilisation come from
    ``admissibility``, or from the drawings' Admissibility. Nothing is written when a file exists
    already, unless ``overwrite`` (FileExistsError names them). Returns the files written."""
    if admissibility is None and drawings is not None:
        admissibility = drawings.Admissibility
    if drawings is not None and drawings.Source != nesting.Source:
        raise ValueError(
            "the drawings %s show %s, the nesting %s nests %s: export the drawings of the same flat planks"
            % (drawings.Label, drawings.Source.Label, nesting.Label, nesting.Source.Label)
        )
    if drawings is not None and not App.GuiUp:
        raise RuntimeError("the drawings' PDF and SVG need FreeCAD's GUI: export without drawings, or under the GUI")
    workshop.refuse_overwrite(workshop_files(nesting, folder, drawings, per_board), overwrite)
    files = export_dxf(nesting, os.path.join(folder, "panels.dxf"), per_board, admissibility, overwrite=True)
    files.append(export_schedule(nesting, os.path.join(folder, "schedule.csv"), admissibility, overwrite=True))
    if drawings is not None:
        files += export_pages(drawings, os.path.join(folder, "sheets"), overwrite=True)
    return files


def make_pattern(
    base,
    sub_name="Face1",
    width=PATTERN_DEFAULTS.width,
    method=PATTERN_DEFAULTS.method,
    uv=None,
    source_angle=0.0,
    angle=PATTERN_DEFAULTS.angle,
    tolerance=PATTERN_DEFAULTS.tolerance,
    point=None,
    doc=None,
    name="GeodesicPattern",
):
    """Creates a parametric GeodesicPattern object on face ``sub_name`` of ``base``; see
    PatternSpec for the parameters and their defaults, but for the source's direction: the
    object starts along the face's u direction (source_angle 0); None sets AutoSource, the
    longest extent, which is PatternSpec's default. The source passes through ``uv`` or the 3D ``point`` on
    the base (the base as for make_geodesic). Returns the object; call doc.recompute()."""
    if method not in patterns.PATTERN_METHODS:
        raise ValueError("unknown pattern method %r: use one of %s" % (method, ", ".join(patterns.PATTERN_METHODS)))
    checked_width = length_argument(width, "the pattern width")
    obj, uv = new_face_feature(GeodesicPatternFeature, base, sub_name, uv, doc, name, point)
    obj.Method = method
    obj.Width = checked_width
    obj.Angle = float(angle)
    set_uv_property(obj, "Source", uv)
    if source_angle is None:
        obj.AutoSource = True
    else:
        obj.SourceAngle = float(source_angle)
    obj.Tolerance = float(tolerance)
    return _shown(obj)


def make_geodesic(
    base, sub_name="Face1", uv=None, angle=0.0, length=None, point=None, both_ways=False, doc=None, name="Geodesic"
):
    """Creates a parametric Geodesic object on face ``sub_name`` of object ``base``.

    Give the start either as parameters ``uv`` or as a 3D ``point`` on the base (projected
    onto it); by default the middle of the face's parameter range.

    The base: ``sub_name`` a face of ``base`` ("Face1"), a list of faces of its shape (a shell,
    joined along shared edges; uv=(u, v, k) on face k of the list, k = 0 if left out), or None
    for the whole shape; a Mesh object as ``base`` (sub_name ignored) is used as it is, uv then
    in mm in its principal plane from its centre. ``angle`` is in
    degrees from the face's u direction, ``length`` in mm (default: the face's diagonal);
    ``both_ways`` traces backwards too. Returns the new object; call doc.recompute().
    """
    surface, link = base_surface(base, sub_name)
    uv = start_uv(surface, uv, point)
    if length is None:
        length = surface.diagonal
    doc = doc or base.Document
    checked_length = length_argument(length, "length")
    obj = doc.addObject("Part::FeaturePython", name)
    GeodesicFeature(obj)
    obj.Face = link
    set_uv_property(obj, "Start", uv)
    obj.Angle = float(angle)
    obj.Length = checked_length
    obj.BothWays = bool(both_ways)
    return _shown(obj)


def make_curvature_analysis(base, sub_name="Face1", max_edge_length=0.0, doc=None, name="CurvatureAnalysis"):
    """Creates a parametric CurvatureAnalysis object (a Mesh feature): the base's tessellation
    (``max_edge_length`` mm, 0: automatic) with the Gaussian curvature K of the exact surface at
    the centre of each triangle, in 1/m2 (FaceCurvature; MinCurvature, MaxCurvature,
    MeanAbsCurvature, SaddleFraction: the part of the area where K < 0). The GUI colours it from
    blue (the most negative K, a saddle) through white (0) to red (the most positive), with a
    colour bar. Returns the object; call doc.recompute()."""
    _surface, link = base_surface(base, sub_name)
    return _added(
        doc or base.Document,
        "Mesh::FeaturePython",
        CurvatureAnalysisFeature,
        name,
        Face=link,
        MaxEdgeLength=float(max_edge_length),
    )


def make_example_roof(doc, name="Roof"):
    """Adds the bundled example surface (a doubly curved B-spline roof) as a Part::Feature."""
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = examples.roof_face()
    return obj
