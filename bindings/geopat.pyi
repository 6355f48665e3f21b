"""Type stubs of the compiled core module geopat, written by scripts/make_stubs.py from the module
(do not edit: run `make stubs`)."""

from typing import Any, Callable, ClassVar, Iterator, Optional, Union, overload

import numpy

__version__: str
COARSE_FACTOR: int
COARSE_START_ABOVE: int


class Cancelled(RuntimeError):
    ...


class Curvature:
    """
    Vertex curvatures of a mesh.
    """
    @property
    def d1(self) -> numpy.ndarray:
        """
        unit principal directions (V x 3)
        """
        ...
    @property
    def d2(self) -> numpy.ndarray:
        ...
    @property
    def gaussian(self) -> numpy.ndarray:
        """
        angle defect / mixed area
        """
        ...
    @property
    def k1(self) -> numpy.ndarray:
        """
        principal curvatures, k1 >= k2
        """
        ...
    @property
    def k2(self) -> numpy.ndarray:
        ...
    @property
    def mean(self) -> numpy.ndarray:
        """
        from the cotangent Laplacian
        """
        ...


class DarbouxFrame:
    """
    The Darboux frame along a curve on the surface.
    """
    @property
    def T(self) -> numpy.ndarray:
        """
        unit tangent
        """
        ...
    @property
    def geodesic_curvature(self) -> numpy.ndarray:
        """
        positive: turning towards u
        """
        ...
    @property
    def geodesic_torsion(self) -> numpy.ndarray:
        """
        zero along lines of curvature
        """
        ...
    @property
    def n(self) -> numpy.ndarray:
        """
        surface normal
        """
        ...
    @property
    def normal_curvature(self) -> numpy.ndarray:
        """
        positive on a sphere with outward normals
        """
        ...
    @property
    def points(self) -> numpy.ndarray:
        """
        curve points (on the exact surface if exact)
        """
        ...
    @property
    def s(self) -> numpy.ndarray:
        """
        arc length
        """
        ...
    @property
    def u(self) -> numpy.ndarray:
        """
        n x T
        """
        ...


class EnergyTerms:
    """
    The terms of the level-set energy F.
    """
    @property
    def angle(self) -> float:
        """
        F_angle (webs)
        """
        ...
    @property
    def curvature(self) -> float:
        """
        F_k
        """
        ...
    @property
    def regularity(self) -> float:
        """
        F_Delta
        """
        ...
    @property
    def total(self) -> float:
        """
        F
        """
        ...
    @property
    def width(self) -> float:
        """
        F_w
        """
        ...


class EvolutionPattern:
    """
    The evolution method's pattern and why each side stopped.
    """
    @property
    def pattern(self) -> Pattern:
        """
        the curves (a Pattern)
        """
        ...
    @property
    def residuals(self) -> numpy.ndarray:
        """
        RMS fit deviation / W of each evolved curve
        """
        ...
    @property
    def stop(self) -> tuple:
        """
        (left, right): PatternStop of each side
        """
        ...
    @property
    def stop_reason(self) -> str:
        """
        "left: covered; right: no fit" and the like
        """
        ...


class FlatPanel:
    """
    A panel unrolled into the plane, centreline from the origin along +x.
    """
    @property
    def centre(self) -> numpy.ndarray:
        """
        N x 2
        """
        ...
    @property
    def centreline_deviation(self) -> float:
        """
        largest distance of the centreline from its chord / its length
        """
        ...
    @property
    def end_corners(self) -> tuple:
        """
        where the end cuts meet the long edges: ((start left, start right), (end left, end right)), indices
        into left and right (a cut along an oblique border runs along the cut points between them)
        """
        ...
    @property
    def gaussian_curvature(self) -> float:
        """
        angle defect of the 3D strip (0: developable)
        """
        ...
    @property
    def left(self) -> numpy.ndarray:
        """
        N x 2
        """
        ...
    @property
    def length(self) -> float:
        """
        centreline length (equal to the 3D one; trimmed: its part on the plank)
        """
        ...
    @property
    def length_error(self) -> float:
        """
        largest relative change of a length
        """
        ...
    @property
    def max_width(self) -> float:
        ...
    @property
    def min_width(self) -> float:
        ...
    @property
    def right(self) -> numpy.ndarray:
        """
        N x 2
        """
        ...


class GeodesicFit:
    """
    The geodesic nearest to a curve given by points.
    """
    @property
    def curve(self) -> MeshCurve:
        """
        the geodesic, traced both ways (a MeshCurve)
        """
        ...
    @property
    def direction(self) -> numpy.ndarray:
        """
        its tangent there
        """
        ...
    @property
    def rms(self) -> float:
        """
        root mean square distance of the points to it
        """
        ...
    @property
    def start(self) -> tuple:
        """
        (face, barycentric) of a point of the geodesic near the middle of the points
        """
        ...


class GeodesicVectorField:
    """
    A unit vector per face whose integral curves are geodesics.
    """
    @property
    def coarse_iterations(self) -> int:
        """
        the iterations of its coarse start (0 without one)
        """
        ...
    @property
    def final_residual(self) -> float:
        ...
    @property
    def initial_residual(self) -> float:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def spread(self) -> numpy.ndarray:
        """
        per face: the field's spread across itself
        """
        ...
    @property
    def vectors(self) -> numpy.ndarray:
        """
        per face (F x 3)
        """
        ...


class HeatDistanceSolver:
    """
    Geodesic distance by the heat method, factorised once and reused for every query.
    """
    def __init__(self, mesh: SurfaceMesh, time_factor: float = ..., intrinsic_delaunay: bool = ..., average_boundary_conditions: bool = ..., refinements: int = ..., progress: object = ...) -> None:
        """
        time_factor: t = time_factor * h^2 (h the mean edge length); intrinsic_delaunay: build the
        operators on the intrinsic Delaunay triangulation; average_boundary_conditions: average the
        Neumann and Dirichlet heat flows on meshes with boundary; refinements: intrinsic midpoint
        subdivisions before solving (x4 triangles each, same surface; -1: one below 50,000 triangles,
        none above); progress: None or a callable asked with -1 (no fraction) about every 50 ms,
        factorisations included, whether to go on; returning False raises geopat.Cancelled.
        """
        ...
    @property
    def flips(self) -> int:
        """
        Edge flips of the intrinsic Delaunay option.
        """
        ...
    def from_points(self, faces: numpy.ndarray, barycentric: numpy.ndarray) -> numpy.ndarray:
        """
        Distance per vertex from surface points (a point set, or the dense points of a curve).
        """
        ...
    def from_vertices(self, vertices: list[int]) -> numpy.ndarray:
        """
        Distance per vertex from a set of source vertices (inf where unreachable).
        """
        ...


class JacobiField:
    """
    Jacobi fields along a geodesic and their fit to a target width.
    """
    @property
    def K(self) -> numpy.ndarray:
        """
        Gaussian curvature
        """
        ...
    @property
    def a(self) -> float:
        ...
    @property
    def b(self) -> float:
        ...
    @property
    def fit(self) -> numpy.ndarray:
        """
        a w1 + b w2 (empty without a target)
        """
        ...
    @property
    def rms_error(self) -> float:
        ...
    @property
    def s(self) -> numpy.ndarray:
        """
        arc length
        """
        ...
    @property
    def w1(self) -> numpy.ndarray:
        """
        w(0) = 1, w'(0) = 0
        """
        ...
    @property
    def w2(self) -> numpy.ndarray:
        """
        w(0) = 0, w'(0) = 1
        """
        ...


class LevelSetResult:
    """
    An optimised level-set field (or a web's fields, stacked) and its levels per family.
    """
    @property
    def coverage(self) -> list[float]:
        """
        per family: strip area / surface area
        """
        ...
    @property
    def energy(self) -> numpy.ndarray:
        """
        the best F after each iteration
        """
        ...
    @property
    def factorizations(self) -> int:
        """
        Gauss-Newton: Cholesky factorisations (the other damped solves reuse one by conjugate gradients)
        """
        ...
    @property
    def final(self) -> EnergyTerms:
        """
        EnergyTerms at the end
        """
        ...
    @property
    def initial(self) -> EnergyTerms:
        """
        EnergyTerms at the start
        """
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def level_values(self) -> list[list[int]]:
        """
        per family: the value k of each level
        """
        ...
    @property
    def levels(self) -> list[list[list[MeshCurve]]]:
        """
        per family, per level: its polylines (MeshCurve each)
        """
        ...
    @property
    def phi(self) -> numpy.ndarray:
        """
        the field(s), one value per vertex and family
        """
        ...
    @property
    def seconds(self) -> numpy.ndarray:
        """
        when each entry of energy was reached
        """
        ...
    @property
    def spacing(self) -> list[list[SpacingProfile]]:
        """
        per family: SpacingProfile from each level to the next
        """
        ...
    @property
    def stop(self) -> PatternStop:
        """
        PatternStop: converged, iteration_limit or time_limit
        """
        ...


class MeshCurve:
    """
    A curve on a mesh as surface points (faces, barycentric), in the tracers' convention.
    """
    def __init__(self, faces: numpy.ndarray, barycentric: numpy.ndarray) -> None:
        """
        A curve from its points' faces and barycentric coordinates (checked on the mesh where it is used).
        """
        ...
    def __len__(self) -> int:
        ...
    @property
    def barycentric(self) -> numpy.ndarray:
        """
        barycentric coordinates of each point (N x 3)
        """
        ...
    @property
    def faces(self) -> numpy.ndarray:
        """
        face of each point
        """
        ...


class Panel:
    """
    A developable strip of planar quads: its rulings' centre, left and right ends (N x 3).
    """
    def __init__(self, centre: numpy.ndarray, left: numpy.ndarray, right: numpy.ndarray, s: Optional[numpy.ndarray] = ..., full_left: Optional[numpy.ndarray] = ..., full_right: Optional[numpy.ndarray] = ...) -> None:
        """
        A panel from its rulings (checked; s, the centre's arc length, computed when left out).
        """
        ...
    def __len__(self) -> int:
        ...
    @property
    def capped(self) -> numpy.ndarray:
        """
        rulings whose length was limited (binormal method)
        """
        ...
    @property
    def centre(self) -> numpy.ndarray:
        """
        centre points of the rulings (N x 3)
        """
        ...
    @property
    def centre_offset(self) -> float:
        """
        largest distance of the centreline from the curve
        """
        ...
    @property
    def curve(self) -> int:
        """
        index of the pattern curve it follows (border rows: before the first, -1, -2, ...; after the last, n, n + 1, ...)
        """
        ...
    @property
    def full_left(self) -> numpy.ndarray:
        """
        a trimmed panel's left ends before the cut (empty: not trimmed)
        """
        ...
    @property
    def full_right(self) -> numpy.ndarray:
        """
        a trimmed panel's right ends before the cut
        """
        ...
    @property
    def left(self) -> numpy.ndarray:
        """
        left ends (N x 3)
        """
        ...
    @property
    def max_twist(self) -> float:
        """
        largest quad non-planarity / the quad's diagonal
        """
        ...
    @property
    def regression(self) -> numpy.ndarray:
        """
        quads the edge of regression runs through (a fold)
        """
        ...
    @property
    def right(self) -> numpy.ndarray:
        """
        right ends (N x 3)
        """
        ...
    @property
    def ruling_angle(self) -> numpy.ndarray:
        """
        angle of each ruling to the tangent, radians
        """
        ...
    @property
    def s(self) -> numpy.ndarray:
        """
        arc length of the centre points
        """
        ...
    @property
    def trimmed(self) -> bool:
        """
        cut at the border
        """
        ...


class PanelGap:
    """
    Gap and overlap between the facing boundaries of two neighbouring panels.
    """
    @property
    def alongside(self) -> int:
        """
        ruling ends measured (0: the panels do not face each other)
        """
        ...
    @property
    def gap_area(self) -> float:
        ...
    @property
    def max_gap(self) -> float:
        ...
    @property
    def max_overlap(self) -> float:
        ...
    @property
    def overlap_area(self) -> float:
        ...
    @property
    def where(self) -> numpy.ndarray:
        """
        where the largest gap is, on the first panel's boundary
        """
        ...


class PanelSet:
    """
    The panels of a pattern and the points where they were split.
    """
    @property
    def panels(self) -> list[Panel]:
        """
        Panel list, along each curve, curve after curve
        """
        ...
    @property
    def splits(self) -> numpy.ndarray:
        """
        centre points of the rulings left out (N x 3)
        """
        ...


class PatchPattern:
    """
    The level-set pattern of one patch.
    """
    @property
    def faces(self) -> numpy.ndarray:
        """
        the patch's faces in the whole mesh
        """
        ...
    @property
    def levels(self) -> list[list[MeshCurve]]:
        """
        its levels with faces numbered in the whole mesh
        """
        ...
    @property
    def pattern(self) -> LevelSetResult:
        """
        its LevelSetResult (faces numbered in the patch)
        """
        ...


class Pattern:
    """
    A family of curves with its source and measured spacing.
    """
    @property
    def coverage(self) -> float:
        """
        strip area / surface area, at most 1
        """
        ...
    @property
    def curves(self) -> list[MeshCurve]:
        """
        the family, ordered across the surface (MeshCurve each)
        """
        ...
    @property
    def source(self) -> MeshCurve:
        """
        the source geodesic (joined both ways)
        """
        ...
    @property
    def spacing(self) -> list[SpacingProfile]:
        """
        SpacingProfile from curve i to curve i + 1
        """
        ...
    @property
    def station_on_curve(self) -> numpy.ndarray:
        """
        arc length on each curve where it meets the source
        """
        ...
    @property
    def stations(self) -> numpy.ndarray:
        """
        arc length on the source where each curve starts
        """
        ...


class PatternStop:
    """
    Why a pattern method stopped (the evolution methods: per side).
    """
    not_run: ClassVar[PatternStop]
    covered: ClassVar[PatternStop]
    no_fit: ClassVar[PatternStop]
    max_curves: ClassVar[PatternStop]
    converged: ClassVar[PatternStop]
    iteration_limit: ClassVar[PatternStop]
    time_limit: ClassVar[PatternStop]
    __members__: ClassVar[dict[str, PatternStop]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...


class PiecewisePattern:
    """
    Rows of geodesic pieces (the piecewise evolution method).
    """
    @property
    def breakpoints(self) -> list[list[float]]:
        """
        per row: arc lengths of its junctions
        """
        ...
    @property
    def coverage(self) -> float:
        ...
    @property
    def deviation(self) -> list[list[float]]:
        """
        per row, per piece: largest target distance / W
        """
        ...
    @property
    def pieces(self) -> int:
        ...
    @property
    def rows(self) -> list[list[MeshCurve]]:
        """
        per row its pieces (MeshCurve each), the source's row included
        """
        ...
    @property
    def spacing(self) -> list[SpacingProfile]:
        """
        SpacingProfile between rows i and i + 1
        """
        ...
    @property
    def stop(self) -> tuple:
        """
        (left, right): PatternStop of each side
        """
        ...
    @property
    def stop_reason(self) -> str:
        """
        as for EvolutionPattern
        """
        ...


class Segmentation:
    """
    The surface cut into patches where one family no longer fits.
    """
    @property
    def count(self) -> int:
        ...
    @property
    def cut_edges(self) -> int:
        ...
    @property
    def patch(self) -> numpy.ndarray:
        """
        per face, its patch
        """
        ...
    @property
    def singularities(self) -> numpy.ndarray:
        """
        vertices
        """
        ...


class SegmentedLevelSet:
    """
    The segmented level-set method's result.
    """
    @property
    def field(self) -> GeodesicVectorField:
        """
        the GeodesicVectorField
        """
        ...
    @property
    def patches(self) -> list:
        """
        a PatchPattern per patch
        """
        ...
    @property
    def segmentation(self) -> Segmentation:
        """
        the Segmentation
        """
        ...


class ShortestPath:
    """
    A locally shortest geodesic between two surface points.
    """
    @property
    def barycentric(self) -> numpy.ndarray:
        """
        barycentric coordinates of each point
        """
        ...
    @property
    def faces(self) -> numpy.ndarray:
        """
        face of each point
        """
        ...
    @property
    def iterations(self) -> int:
        """
        rerouting rounds used
        """
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def points(self) -> numpy.ndarray:
        """
        polyline: start, every edge crossing and vertex corner, end
        """
        ...
    @property
    def strip(self) -> numpy.ndarray:
        """
        the faces the path runs through, in order
        """
        ...
    @property
    def surface_points(self) -> tuple:
        """
        (faces, barycentric) of every point
        """
        ...
    @property
    def vertices(self) -> numpy.ndarray:
        """
        mesh vertex at each point, or -1
        """
        ...


class ShortestPathSolver:
    """
    Locally shortest geodesics between surface points on one mesh (the search graph is built once).

    A Dijkstra path on the mesh edges and the unfolded diagonals of adjacent faces gives a strip of
    faces; the funnel algorithm straightens the path inside the unfolded strip; wherever it bends
    around an interior vertex whose other side spans less than pi, the strip is rerouted, until
    the path is straight across every edge and bends only at saddle or boundary vertices.
    """
    def __init__(self, mesh: SurfaceMesh) -> None:
        ...
    def solve(self, a: object, b: object) -> ShortestPath:
        """
        The shortest geodesic between two surface points, each a 3D point (snapped to the closest
        surface point) or (face, barycentric): a ShortestPath.
        """
        ...


class SpacingProfile:
    """
    The spacing between two neighbouring curves, measured along perpendicular geodesics.
    """
    @property
    def cv(self) -> float:
        """
        coefficient of variation: standard deviation / mean
        """
        ...
    @property
    def hits(self) -> int:
        """
        stations whose perpendicular met the second curve
        """
        ...
    @property
    def max(self) -> float:
        ...
    @property
    def mean(self) -> float:
        ...
    @property
    def min(self) -> float:
        ...
    @property
    def s(self) -> numpy.ndarray:
        """
        arc length of the stations along the first curve
        """
        ...
    @property
    def s_max(self) -> float:
        """
        where the maximum occurs
        """
        ...
    @property
    def s_min(self) -> float:
        """
        where the minimum occurs
        """
        ...
    @property
    def width(self) -> numpy.ndarray:
        """
        geodesic distance to the second curve at each station (NaN: no hit)
        """
        ...


class SurfaceDeviation:
    """
    Distance of a panel to the reference surface.
    """
    @property
    def max(self) -> float:
        ...
    @property
    def mean(self) -> float:
        ...
    @property
    def per_ruling(self) -> list[float]:
        """
        the largest offset of each ruling's five points
        """
        ...
    @property
    def where(self) -> numpy.ndarray:
        ...


class SurfaceMesh:
    """
    A validated, consistently oriented, manifold triangle mesh.

    Build it from arrays with SurfaceMesh(V, F), from a file with SurfaceMesh.from_file(path), or
    from an OpenCASCADE face with SurfaceMesh.from_brep(brep_string, ...). Invalid input raises
    ValueError naming the first offending element.
    """
    def __init__(self, V: numpy.ndarray, F: numpy.ndarray, progress: object = ...) -> None:
        """
        Mesh from an N x 3 float array of points and an M x 3 int array of triangles. progress:
        None or a callable asked with -1 (no fraction) about every 50 ms whether to go on; returning
        False raises geopat.Cancelled.
        """
        ...
    def angle_sums(self) -> numpy.ndarray:
        """
        Total angle around each vertex (2*pi at a flat interior vertex).
        """
        ...
    def boundary_loops(self) -> list[list[int]]:
        """
        Boundary loops as vertex lists, surface on their left.
        """
        ...
    def chart_of(self, faces: numpy.ndarray) -> numpy.ndarray:
        """
        The chart (the CAD face, in the order meshed) of each triangle in `faces`: the face
        whose (u, v) parameters() returns for a point in that triangle.
        """
        ...
    def closest_point(self, point: numpy.ndarray) -> tuple:
        """
        The closest surface point to a 3D point, as (face, barycentric).
        """
        ...
    def corner_angles(self) -> numpy.ndarray:
        """
        M x 3 corner angles (radians).
        """
        ...
    def corner_parameters(self) -> numpy.ndarray:
        """
        M x 6 (u, v) per triangle corner.
        """
        ...
    def curvature(self, smoothing_passes: int = ...) -> Curvature:
        """
        Vertex curvatures (a Curvature): gaussian (angle defect / area), mean (cotangent Laplacian),
        k1 >= k2 and unit directions d1, d2 (least-squares fit of the shape operator).
        """
        ...
    def decimated(self, vertices: int, progress: object = ...) -> SurfaceMesh:
        """
        A coarser mesh of the same surface, of about `vertices` vertices: OpenMesh's quadric
        decimater, refusing collapses that turn a face's normal by over 45 degrees or make a
        triangle's aspect ratio pass 10 (it may stop above `vertices`). No exact surface or
        parameters. About 43 us a collapse (4.0-4.2 s from 100k to 6k vertices). progress: None or a
        callable asked with -1 about every 1,000 collapses; returning False raises geopat.Cancelled.
        """
        ...
    def exact_positions(self, faces: numpy.ndarray, barycentric: numpy.ndarray) -> numpy.ndarray:
        """
        Points on the exact surface for surface points (their mesh positions if there is none).
        """
        ...
    def face_areas(self) -> numpy.ndarray:
        """
        Triangle areas.
        """
        ...
    def face_normals(self) -> numpy.ndarray:
        """
        Unit face normals, M x 3.
        """
        ...
    @property
    def faces(self) -> numpy.ndarray:
        """
        M x 3 triangles.
        """
        ...
    @staticmethod
    def from_brep(brep: str, max_edge_length: float = ..., deflection: float = ..., face_index: int = ..., max_vertices: int = ..., faces: Optional[list[int]] = ..., progress: object = ...) -> SurfaceMesh:
        """
        Tessellates face `face_index` of a BREP string (shape.exportBrepToString()), or the faces
        listed in `faces` (0-based; [] for all) joined along the edges they share into one mesh
        with a chart per face (chart_of).

        max_edge_length: longest triangle edge (0: the diagonal / 50); deflection: largest
        chord error (0: no limit). Untrimmed faces get an arc-length adapted parameter grid of
        well-shaped triangles; trimmed faces are meshed by OpenCASCADE's BRepMesh, their boundary
        refined on the trimming curves, and remeshed. The mesh keeps (u, v) per triangle corner
        and the exact surface. progress: None or a callable asked with -1 (no fraction) about every
        50 ms whether to go on; returning False raises geopat.Cancelled.
        """
        ...
    @staticmethod
    def from_file(path: str) -> SurfaceMesh:
        """
        Reads an .off, .obj or .stl file.
        """
        ...
    @property
    def has_exact_surface(self) -> bool:
        """
        True when surface points map onto an exact (CAD) surface.
        """
        ...
    @property
    def has_parameters(self) -> bool:
        """
        True when the mesh was made from a CAD face and keeps (u, v).
        """
        ...
    def is_boundary_vertex(self, v: int) -> bool:
        """
        True if vertex v lies on the boundary.
        """
        ...
    def mean_edge_length(self) -> float:
        """
        Mean length of the edges.
        """
        ...
    @property
    def n_charts(self) -> int:
        """
        Number of charts (CAD faces) the parameters belong to; 0 without parameters.
        """
        ...
    @property
    def n_components(self) -> int:
        """
        Number of connected components.
        """
        ...
    @property
    def n_edges(self) -> int:
        """
        Number of edges.
        """
        ...
    @property
    def n_faces(self) -> int:
        """
        Number of triangles.
        """
        ...
    @property
    def n_vertices(self) -> int:
        """
        Number of vertices.
        """
        ...
    def parameters(self, faces: numpy.ndarray, barycentric: numpy.ndarray) -> numpy.ndarray:
        """
        (u, v) of surface points, refined by Newton projection onto the exact surface.
        """
        ...
    def point_with_exact_position(self, point: numpy.ndarray) -> tuple:
        """
        The surface point (face, barycentric) whose exact-surface position is `point` (the inverse
        of exact_positions); the closest point when the mesh has no exact surface.
        """
        ...
    def position(self, face: int, barycentric: numpy.ndarray) -> numpy.ndarray:
        """
        3D position of the surface point (face, barycentric).
        """
        ...
    def total_area(self) -> float:
        """
        Surface area.
        """
        ...
    def vertex_areas(self) -> numpy.ndarray:
        """
        Mixed Voronoi vertex areas.
        """
        ...
    def vertex_normals(self) -> numpy.ndarray:
        """
        Angle-weighted unit vertex normals, N x 3.
        """
        ...
    def vertex_parameters(self) -> numpy.ndarray:
        """
        N x 2 (u, v) per vertex.
        """
        ...
    @property
    def vertices(self) -> numpy.ndarray:
        """
        N x 3 points.
        """
        ...
    def write(self, path: str) -> None:
        """
        Writes the mesh as .off, .obj or .stl.
        """
        ...


class Trace:
    """
    A traced straightest geodesic. Its arrays are read-only views.
    """
    @property
    def barycentric(self) -> numpy.ndarray:
        """
        N x 3 barycentric coordinates in those faces.
        """
        ...
    @property
    def crossings(self) -> int:
        """
        Number of edges and vertices crossed.
        """
        ...
    @property
    def faces(self) -> numpy.ndarray:
        """
        Face of each polyline point's surface point.
        """
        ...
    @property
    def final_barycentric(self) -> numpy.ndarray:
        """
        Barycentric coordinates of the end point in final_face.
        """
        ...
    @property
    def final_direction(self) -> numpy.ndarray:
        """
        Unit tangent at the end.
        """
        ...
    @property
    def final_face(self) -> int:
        """
        Face of the end point.
        """
        ...
    @property
    def length(self) -> float:
        """
        Arc length traced.
        """
        ...
    @property
    def points(self) -> numpy.ndarray:
        """
        N x 3 polyline: start, every edge or vertex crossing, end.
        """
        ...
    @property
    def stop(self) -> str:
        """
        'length', 'boundary' or 'step_limit'.
        """
        ...
    @property
    def vertices(self) -> numpy.ndarray:
        """
        Mesh vertex passed at each point, or -1.
        """
        ...


class WebNode:
    """
    Where a level of one family crosses a level of another (a gridshell joint).
    """
    @property
    def angle(self) -> float:
        """
        crossing angle, radians in [0, pi/2]
        """
        ...
    @property
    def family_a(self) -> int:
        ...
    @property
    def family_b(self) -> int:
        ...
    @property
    def level_a(self) -> int:
        ...
    @property
    def level_b(self) -> int:
        ...
    @property
    def point(self) -> tuple:
        """
        (face, barycentric)
        """
        ...


class WebResult:
    """
    A geodesic web: its fields and their levels, the nodes, the crossing angles.
    """
    @property
    def angle_std(self) -> float:
        ...
    @property
    def fields(self) -> LevelSetResult:
        """
        the LevelSetResult of every family (levels, spacing per family)
        """
        ...
    @property
    def max_angle(self) -> float:
        ...
    @property
    def mean_angle(self) -> float:
        """
        radians
        """
        ...
    @property
    def min_angle(self) -> float:
        ...
    @property
    def node_points(self) -> tuple:
        """
        (faces, barycentric) of every node
        """
        ...
    @property
    def nodes(self) -> list:
        """
        the WebNode list
        """
        ...


def binormal_panels(mesh: SurfaceMesh, curves: list, width: float, min_ruling_angle: float = ..., spacing: float = ..., trim: bool = ...) -> PanelSet:
    """
    The binormal method along each curve (MeshCurve or (faces, barycentric)), width `width`: a PanelSet
    (splits: centre points of rulings left out, within min_ruling_angle of the tangent).
    trim: cut the rulings where they leave the surface over its border.
    """
    ...


def border_rows(mesh: SurfaceMesh, curves: list, width: float, max_rows: int = ...) -> tuple[list[MeshCurve], list[MeshCurve]]:
    """
    The curves of the rows beyond a family's outermost curves (curves ordered across the surface,
    `width` apart), where the surface reaches further: (rows before the first curve, outermost first;
    rows after the last, innermost first), MeshCurve each. A row is the geodesic through the end of
    a perpendicular geodesic `width` long from an outermost curve, along its tangent carried there;
    where the border is nearer than a width, no row's centre is on the mesh and none is made (give
    a mesh of the surface continued past its border for those).
    """
    ...


def brep_face_count(brep: str) -> int:
    """
    Number of faces in a BREP string.
    """
    ...


def continued_face_brep(brep: str, margin: float, continuity: int = ..., face_index: int = ...) -> str:
    """
    Face `face_index` of a BREP string with its B-spline or Bezier surface continued `margin` past
    its bounds where it does not close (OpenCASCADE's GeomLib::ExtendSurfByLength; continuity 1:
    along the tangents), as an untrimmed face's BREP string; '' for an analytic surface.
    """
    ...


def darboux_frame(mesh: SurfaceMesh, faces: numpy.ndarray, barycentric: numpy.ndarray, exact: bool = ..., spacing: float = ...) -> DarbouxFrame:
    """
    The Darboux frame (T, n, u = n x T) of a curve of surface points and its geodesic curvature,
    normal curvature (positive on a sphere with outward normals) and geodesic torsion, on the exact
    surface when there is one. spacing > 0 resamples the curve at that arc length first.
    """
    ...


def direction_field(mesh: SurfaceMesh, start: object, direction: numpy.ndarray, width: float) -> numpy.ndarray:
    """
    Planes across `direction` through start, over width (levels run along the direction).
    """
    ...


def distance_field(heat: HeatDistanceSolver, faces: numpy.ndarray, barycentric: numpy.ndarray, width: float) -> numpy.ndarray:
    """
    Signed heat-method distance to a curve on the heat solver's mesh, over width: + on the curve's left.
    """
    ...


def evolution_pattern(mesh: SurfaceMesh, start: object, direction: numpy.ndarray, width: float, side: int = ..., max_length: float = ..., max_curves: int = ..., max_residual: float = ...) -> EvolutionPattern:
    """
    The evolution method: from the source geodesic, each next geodesic best fits (nlopt BOBYQA,
    from the Jacobi-field prediction) the points at distance `width` along perpendiculars from
    the previous one; it stops when the surface is covered or no fit is within max_residual * width.
    Returns an EvolutionPattern.
    """
    ...


def fit_geodesic(mesh: SurfaceMesh, points: numpy.ndarray, max_length: float = ...) -> GeodesicFit:
    """
    The geodesic nearest to a curve given by points on the surface (N x 3): a GeodesicFit.
    """
    ...


def gaussian_curvature_at(mesh: SurfaceMesh, faces: numpy.ndarray, barycentric: numpy.ndarray) -> numpy.ndarray:
    """
    Gaussian curvature at surface points: the exact surface's when there is one, else the vertex
    values interpolated.
    """
    ...


def geodesic_web(mesh: SurfaceMesh, phi0: list[numpy.ndarray], width: float, angle: float = ..., angle_weight: float = ..., lambda_: float = ..., nu: float = ..., max_iterations: int = ..., progress: object = ...) -> WebResult:
    """
    A geodesic web: 2 or 3 fields (phi0, one value per vertex each) optimised together with the
    angle term for crossing angle `angle` (radians). Returns a WebResult.
    """
    ...


def jacobi_field(mesh: SurfaceMesh, faces: numpy.ndarray, barycentric: numpy.ndarray, target: list[float] = ..., exact: bool = ...) -> JacobiField:
    """
    Jacobi fields along a geodesic of surface points: w1 (w=1, w'=0), w2 (w=0, w'=1) solving
    w'' + K w = 0, and for a target width per point the least-squares fit a*w1 + b*w2.
    """
    ...


def join_with_shortest_paths(mesh: SurfaceMesh, faces: numpy.ndarray, barycentric: numpy.ndarray, closed: bool = ...) -> tuple:
    """
    A path through the points with consecutive points joined by shortest geodesics: (faces, barycentric).
    """
    ...


def level_set_pattern(mesh: SurfaceMesh, phi0: numpy.ndarray, width: float, lambda_: float = ..., nu: float = ..., solver: str = ..., max_iterations: int = ..., time_limit: float = ..., progress: object = ...) -> LevelSetResult:
    """
    The level-set method: minimises F = F_k + lambda F_Delta + nu F_w from phi0 (one value per
    vertex) with 'gauss-newton', 'lbfgs' or 'bobyqa' (the thesis' baseline). progress(fraction)
    returning False cancels (geopat.Cancelled). Returns a LevelSetResult (one family).
    """
    ...


def make_cone(r0: float, r1: float, h: float, n: int, m: int) -> SurfaceMesh:
    """
    Truncated cone mesh.
    """
    ...


def make_cylinder(r: float, h: float, n: int, m: int) -> SurfaceMesh:
    """
    Open cylinder mesh.
    """
    ...


def make_grid(nx: int, ny: int, sx: float, sy: float) -> SurfaceMesh:
    """
    Planar grid mesh.
    """
    ...


def make_icosphere(r: float, level: int) -> SurfaceMesh:
    """
    Subdivided icosahedron on a sphere.
    """
    ...


def make_saddle(a: float, c: float, n: int) -> SurfaceMesh:
    """
    Hyperbolic paraboloid z = (x^2 - y^2) / (2c) over [-a, a]^2.
    """
    ...


def make_torus(R: float, r: float, n: int, m: int) -> SurfaceMesh:
    """
    Torus mesh.
    """
    ...


def panel_gap(a: Panel, b: Panel) -> PanelGap:
    """
    Gap and overlap between the facing boundaries of two neighbouring panels: a PanelGap.
    """
    ...


def panel_surface_distance(mesh: SurfaceMesh, panel: Panel) -> SurfaceDeviation:
    """
    Distance of the panel to the mesh: a SurfaceDeviation.
    """
    ...


def parallel_transport_pattern(mesh: SurfaceMesh, start: object, direction: numpy.ndarray, width: float, angle: float = ..., max_length: float = ...) -> Pattern:
    """
    The parallel transport method: geodesics leaving the source geodesic (through start, along
    direction) every `width` of its arc length at `angle` (radians) to it. Returns a Pattern.
    """
    ...


def piecewise_evolution_pattern(mesh: SurfaceMesh, start: object, direction: numpy.ndarray, width: float, tolerance: float = ..., min_piece_length: float = ..., alignment: float = ..., side: int = ..., max_length: float = ..., max_rows: int = ...) -> PiecewisePattern:
    """
    The piecewise evolution method: rows of geodesic pieces, each keeping the points at distance
    `width` from the previous row within tolerance * width; rows split where one geodesic cannot.
    min_piece_length (0: 3 * width) is aimed at; alignment * width is how far a breakpoint moves to
    line up with the previous row's. Returns a PiecewisePattern.
    """
    ...


def random_field(mesh: SurfaceMesh, width: float, seed: int = ...) -> numpy.ndarray:
    """
    Uniform random values in [0, extent / width) (the thesis' start).
    """
    ...


def segmented_level_set(mesh: SurfaceMesh, direction: numpy.ndarray, width: float, tolerance: float = ..., residual_tolerance: float = ..., lambda_: float = ..., nu: float = ..., max_iterations: int = ..., progress: object = ..., coarse: SurfaceMesh = ..., coarse_start_above: int = ...) -> SegmentedLevelSet:
    """
    Geodesic vector field from `direction` (projected on every face), segmentation where one family
    no longer fits (spacing drift over one width above tolerance, residual above residual_tolerance
    radians, singularities), and a level-set pattern per patch started from the integrated field.
    Above `coarse_start_above` faces (COARSE_START_ABOVE, 40,000; 0: never) the field starts from
    its solution on `coarse`, a coarser mesh of the same surface (a tessellation at 4 times the
    edge length), or without one on the mesh decimated to a COARSE_FACTOR-th of its vertices.
    Returns a SegmentedLevelSet.
    """
    ...


def tangent_developable_panels(mesh: SurfaceMesh, curves: list, width: float, min_ruling_angle: float = ..., spacing: float = ..., trim: bool = ...) -> PanelSet:
    """
    Thesis Algorithm 5 on curves traced at width / 2: panels along the even curves trimmed at the odd
    ones (strips split where near-tangent rulings are dropped). Returns a PanelSet.
    """
    ...


def trace_geodesic(mesh: SurfaceMesh, start: object, direction: numpy.ndarray, length: float = ..., max_steps: int = ..., vertex_tolerance: float = ..., stop_when_closed: bool = ...) -> Trace:
    """
    Traces a straightest geodesic (Polthier and Schmies 1998).

    start: a 3D point (snapped to the closest surface point) or (face, barycentric).
    direction: a 3D tangent vector (projected onto the surface). The trace stops at the
    boundary, at `length`, after `max_steps` face crossings (0: 20 per face, or 8 per mean edge
    length of `length`, from 100,000 to 2 million) or, with stop_when_closed, where it passes
    its start again heading
    the same way ("closed"), and says which in `stop`.
    """
    ...


def trace_geodesics(mesh: SurfaceMesh, faces: numpy.ndarray, barycentric: numpy.ndarray, directions: numpy.ndarray, length: float = ..., max_steps: int = ..., vertex_tolerance: float = ..., threads: int = ...) -> list:
    """
    Many traces at once on `threads` threads (0: all cores), without the GIL.
    """
    ...


def transport(mesh: SurfaceMesh, faces: numpy.ndarray, barycentric: numpy.ndarray, vector: numpy.ndarray) -> tuple:
    """
    Parallel transport of a tangent vector along a path of surface points (consecutive points in
    one face or in faces sharing an edge or a vertex, as traces and shortest paths give them).
    Returns (vectors N x 3, holonomy, closed): for a closed path the rotation (radians) once around.
    """
    ...


def trim_to_boundary(mesh: SurfaceMesh, panel: Panel) -> list[Panel]:
    """
    The panel cut where it leaves `mesh` over its border (as binormal_panels(trim=True) cuts): its
    pieces on the surface (none when it lies beside it), a list of Panel. The panel may have been
    made on another mesh (a mesh of the surface continued past the border).
    """
    ...


def unroll_panel(panel: Panel) -> FlatPanel:
    """
    The exact development of a Panel: a FlatPanel.
    """
    ...
