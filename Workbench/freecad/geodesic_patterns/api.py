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
from .features import kinds
from .features.admissibility import create_admissibility
from .features.admissibility import make_admissible as run_make_admissible
from .features.curvature import create_curvature_analysis
from .features.drawings import create_shop_drawings, workshop_data, workshop_files
from .features.geodesic import create_geodesic
from .features.gridshell import create_gridshell_laths
from .features.nesting import create_nesting
from .features.panels import create_flat_panels, create_panels
from .features.pattern import DEFAULTS as PATTERN_DEFAULTS
from .features.pattern import create_pattern
from .features.shortest import create_shortest_geodesic
from .features.web import create_web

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
    return _shown(
        create_shortest_geodesic(
            base, sub_name, uv_a=uv_a, uv_b=uv_b, point_a=point_a, point_b=point_b, doc=doc, name=name
        )
    )


def make_web(
    base,
    sub_name="Face1",
    width=1000.0,
    families=2,
    angle=None,
    uv=None,
    source_angle=0.0,
    point=None,
    doc=None,
    name="GeodesicWeb",
):
    """Creates a parametric GeodesicWeb object on face ``sub_name`` of ``base``; see web_on_face.
    The first source passes through ``uv`` or the 3D ``point`` on the base (the base as for
    make_geodesic). Returns the object; call doc.recompute()."""
    return _shown(
        create_web(
            base,
            sub_name,
            width=width,
            families=families,
            angle=angle,
            uv=uv,
            source_angle=source_angle,
            point=point,
            doc=doc,
            name=name,
        )
    )


def make_panels(
    pattern, method="binormal", panel_width=0.0, min_ruling_angle=20.0, tolerance=0.1, doc=None, name="Panels"
):
    """Creates a parametric Panels object along a GeodesicPattern object: "binormal" (rectifying
    developables, ``panel_width`` wide, 0: the pattern's width) or "tangent developable" (thesis
    Algorithm 5). One B-spline ruled face per panel within ``tolerance``; gaps, overlaps and
    offsets from the surface as results. Returns the object; call doc.recompute()."""
    return _shown(
        create_panels(
            pattern,
            method=method,
            panel_width=panel_width,
            min_ruling_angle=min_ruling_angle,
            tolerance=tolerance,
            doc=doc,
            name=name,
        )
    )


def make_flat_panels(panels_obj, spacing=0.0, doc=None, name="FlatPanels"):
    """Creates a parametric FlatPanels object: the exact developments of a Panels object side by
    side in the XY plane (outline, centreline and ruling marks, labels at LabelPositions)."""
    return _shown(create_flat_panels(panels_obj, spacing=spacing, doc=doc, name=name))


def make_admissibility(panels_obj, material="Timber", thickness=0.0, doc=None, name="Admissibility"):
    """Creates a parametric Admissibility object checking every panel of a Panels object against
    a material (Resources/materials/materials.json, a user file, or MaterialsFile): |K|max,
    rho_min, edge strain, d_max = 2 rho_min C, bending, shear, utilisation. The table (the
    thesis' Tab. 2 with the stresses) goes to a Spreadsheet object (its Table property)."""
    return _shown(create_admissibility(panels_obj, material=material, thickness=thickness, doc=doc, name=name))


def make_admissible(admissibility_obj):
    """Recomputes the pattern and panels of an Admissibility object at the largest width that
    passes and returns that width (mm); ValueError when no width can pass."""
    return run_make_admissible(admissibility_obj)


def make_nesting(
    flat_panels,
    board_length=None,
    board_width=None,
    kerf=5.0,
    stock_length=0.0,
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
    return _shown(
        create_nesting(
            flat_panels,
            board_length=board_length,
            board_width=board_width,
            kerf=kerf,
            stock_length=stock_length,
            joint_stagger=joint_stagger,
            board=board,
            doc=doc,
            name=name,
        )
    )


def make_gridshell_laths(web, lath_width=60.0, doc=None, name="GridshellLaths"):
    """Creates a parametric GridshellLaths object: the laths of a GeodesicWeb for a timber
    gridshell, ``lath_width`` wide, flat (a geodesic lath lies flat as a straight strip of its
    length), laid out one above the other with a line across each at its nodes. Results: Laths,
    LathIDs, Nodes, TotalLength, LongestLath, MaxBow (the largest bow of a lath's development:
    the lateral bending it would need, 0 along a geodesic). Returns the object; call
    doc.recompute()."""
    return _shown(create_gridshell_laths(web, lath_width=lath_width, doc=doc, name=name))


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
    return _shown(
        create_shop_drawings(
            flat_panels,
            project=project,
            size=size,
            material=material,
            nesting=nesting,
            admissibility=admissibility,
            doc=doc,
            name=name,
        )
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
    obj = create_pattern(
        base,
        sub_name,
        width=width,
        method=method,
        uv=uv,
        source_angle=source_angle,
        angle=angle,
        tolerance=tolerance,
        point=point,
        doc=doc,
        name=name,
    )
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
    return _shown(
        create_geodesic(
            base, sub_name, uv=uv, angle=angle, length=length, point=point, both_ways=both_ways, doc=doc, name=name
        )
    )


def make_curvature_analysis(base, sub_name="Face1", max_edge_length=0.0, doc=None, name="CurvatureAnalysis"):
    """Creates a parametric CurvatureAnalysis object (a Mesh feature): the base's tessellation
    (``max_edge_length`` mm, 0: automatic) with the Gaussian curvature K of the exact surface at
    the centre of each triangle, in 1/m2 (FaceCurvature; MinCurvature, MaxCurvature,
    MeanAbsCurvature, SaddleFraction: the part of the area where K < 0). The GUI colours it from
    blue (the most negative K, a saddle) through white (0) to red (the most positive), with a
    colour bar. Returns the object; call doc.recompute()."""
    return _shown(create_curvature_analysis(base, sub_name, max_edge_length=max_edge_length, doc=doc, name=name))


def make_example_roof(doc, name="Roof"):
    """Adds the bundled example surface (a doubly curved B-spline roof) as a Part::Feature."""
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = examples.roof_face()
    return obj
