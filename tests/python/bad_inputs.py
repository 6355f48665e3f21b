"""The bad-input corpus: calls a careless or adversarial user makes into `geopat`, each with the
exception it must raise and a pattern its message must match (the parameter's name, and where it
matters its value). `test_bad_inputs.py` runs them in one process; run this file itself to run each
case in a process of its own, with a time limit, and see crashes and hangs as such:

    GEOPAT_MOD=build/Mod/GeodesicPatterns python3 tests/python/bad_inputs.py [--timeout 60] [-k text]

Each case is Python source run in `context()`'s namespace: the module `geopat` (also as `g`),
`np`, a few meshes, curves, panels and files, and `tmp`, a fresh folder."""

from __future__ import annotations

import dataclasses
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(ROOT, "tests", "data")


@dataclasses.dataclass(frozen=True)
class Case:
    id: str
    code: str
    error: type  # the exception type the call must raise
    match: str  # a regular expression the message must match (re.search)


CASES: list[Case] = []


def case(id_, code, match, error=ValueError):
    assert id_ not in {c.id for c in CASES}, id_
    CASES.append(Case(id_, code, error, match))


# Bad numbers of each kind, and the value each must be reported with.
NUMBERS = {"nan": ("float('nan')", "nan"), "inf": ("float('inf')", "inf"), "-inf": ("-float('inf')", "-inf"),
           "neg": ("-1.5", "-1.5"), "zero": ("0.0", "0"), "huge": ("1e300", "1e\\+300")}  # fmt: skip


def numbers(id_, template, param, kinds):
    """One case per kind of bad number put in `template`'s {v}; the message must name `param`."""
    for kind in kinds:
        value, shown = NUMBERS[kind]
        case("%s-%s" % (id_, kind), template.format(v=value), r"\b%s\b.*%s|%s.*\b%s\b" % (param, shown, shown, param))


# --- meshes from arrays ----------------------------------------------------------------------------------
case("mesh-none", "g.SurfaceMesh(None, F3)", r"V", TypeError)
case("mesh-2-columns", "g.SurfaceMesh(np.zeros((3, 2)), F3)", r"V", TypeError)
case("mesh-no-vertices", "g.SurfaceMesh(np.zeros((0, 3)), F3)", r"no vertices")
case("mesh-no-faces", "g.SurfaceMesh(V3, np.zeros((0, 3), int))", r"no triangles")
case("mesh-nan-vertex", "g.SurfaceMesh(np.array([[0, 0, 0], [1, np.nan, 0], [0, 1, 0.]]), F3)", r"vertex 1.*non-finite")
case("mesh-inf-vertex", "g.SurfaceMesh(np.array([[0, 0, 0], [1, 0, 0], [0, np.inf, 0.]]), F3)", r"vertex 2.*non-finite")
case("mesh-index-9", "g.SurfaceMesh(V3, [[0, 1, 9]])", r"vertex 9")
case("mesh-index-negative", "g.SurfaceMesh(V3, [[0, 1, -1]])", r"-1")
case("mesh-index-float", "g.SurfaceMesh(V3, np.array([[0, 1, 1.5]]))", r"integers")
case("mesh-index-int64-wrap", "g.SurfaceMesh(V3, np.array([[0, 1, 2**32 + 2]], dtype=np.int64))", r"range of indices")
case("mesh-index-4-columns", "g.SurfaceMesh(V3, [[0, 1, 2, 0]])", r"3 columns")
case("mesh-index-strings", "g.SurfaceMesh(V3, [['a', 'b', 'c']])", r"F|integers", (TypeError, ValueError))
case("mesh-repeated-vertex", "g.SurfaceMesh(V3, [[0, 1, 1]])", r"repeats a vertex")
case("mesh-zero-area", "g.SurfaceMesh(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.]]), F3)", r"zero area|degenerate")
case("mesh-inconsistent", "g.SurfaceMesh(V4, [[0, 1, 2], [0, 3, 2]])", r"orientation is inconsistent")
case("mesh-non-manifold-edge", "g.SurfaceMesh(np.vstack([V4, [[0.5, 0.5, 1]]]), [[0, 1, 2], [0, 2, 3], [2, 0, 4]])",
     r"edge|manifold")  # fmt: skip
case("mesh-duplicate-face", "g.SurfaceMesh(V3, [[0, 1, 2], [0, 1, 2]])", r"edge|manifold|duplicate|orientation")
case("mesh-scale-1e150", "g.SurfaceMesh(grid.vertices * 1e150, grid.faces)", r"rescale the mesh")
case("mesh-scale-1e-150", "g.SurfaceMesh(grid.vertices * 1e-150, grid.faces)", r"rescale the mesh")
case("mesh-curve-face-float", "g.MeshCurve(np.array([0.5, 1.0]), np.full((2, 3), 1 / 3))", r"integers")
case("mesh-curve-lengths", "g.MeshCurve([0, 1, 2], np.full((2, 3), 1 / 3))", r"barycentric|rows|same number")
case("mesh-curve-nan", "g.MeshCurve([0, 1], np.full((2, 3), np.nan))", r"barycentric.*finite|finite.*barycentric")
case("mesh-curve-bary-sum", "g.MeshCurve([0, 1], np.full((2, 3), 0.9))", r"barycentric.*sum to 1")

# --- primitives ---------------------------------------------------------------------------------------------
numbers("grid-sx", "g.make_grid(4, 4, {v}, 1.0)", "sx", ["nan", "inf", "neg", "zero"])
numbers("grid-sy", "g.make_grid(4, 4, 1.0, {v})", "sy", ["nan", "neg"])
case("grid-nx-0", "g.make_grid(0, 4, 1.0, 1.0)", r"\bnx\b")
case("grid-ny-negative", "g.make_grid(4, -3, 1.0, 1.0)", r"\bny\b")
case("grid-huge", "g.make_grid(100000, 100000, 1.0, 1.0)", r"fewer divisions")
case("grid-nx-overflow", "g.make_grid(2**40, 4, 1.0, 1.0)", r"nx", TypeError)
numbers("cylinder-r", "g.make_cylinder({v}, 1.0, 16, 4)", "r", ["nan", "neg", "zero", "inf"])
numbers("cylinder-h", "g.make_cylinder(1.0, {v}, 16, 4)", "h", ["nan", "neg"])
case("cylinder-n-2", "g.make_cylinder(1.0, 1.0, 2, 4)", r"\bn\b")
case("cylinder-m-0", "g.make_cylinder(1.0, 1.0, 16, 0)", r"\bm\b")
numbers("cone-r0", "g.make_cone({v}, 0.5, 1.0, 16, 4)", "r0", ["nan", "neg"])
numbers("cone-r1", "g.make_cone(1.0, {v}, 1.0, 16, 4)", "r1", ["nan", "neg"])
numbers("cone-h", "g.make_cone(1.0, 0.5, {v}, 16, 4)", "h", ["nan", "zero"])
case("cone-both-radii-zero", "g.make_cone(0.0, 0.0, 1.0, 16, 4)", r"r0|r1")
numbers("torus-R", "g.make_torus({v}, 0.5, 16, 8)", "R", ["nan", "neg"])
numbers("torus-r", "g.make_torus(2.0, {v}, 16, 8)", "r", ["nan", "zero"])
case("torus-r-above-R", "g.make_torus(1.0, 2.0, 16, 8)", r"\br\b.*\bR\b|\bR\b.*\br\b")
case("torus-huge", "g.make_torus(3, 1, 60000, 60000)", r"fewer divisions")
numbers("sphere-r", "g.make_icosphere({v}, 1)", "r", ["nan", "neg", "zero"])
case("sphere-level-negative", "g.make_icosphere(1.0, -1)", r"level")
case("sphere-level-huge", "g.make_icosphere(1.0, 20)", r"level")
numbers("saddle-a", "g.make_saddle({v}, 1.0, 8)", "a", ["nan", "inf"])
numbers("saddle-c", "g.make_saddle(1.0, {v}, 8)", "c", ["nan", "neg", "zero"])

# --- mesh files ---------------------------------------------------------------------------------------------
case("file-missing", "g.SurfaceMesh.from_file(tmp + '/none.off')", r"cannot open|none\.off")
case("file-folder", "g.SurfaceMesh.from_file(tmp)", r"use a \.off, \.obj or \.stl file")
case(
    "file-extension",
    "g.SurfaceMesh.from_file(write('m.xyz', 'OFF\\n3 1 0\\n' + TRI + '3 0 1 2\\n'))",
    r"\.xyz|format|extension",
)
case("file-empty-off", "g.SurfaceMesh.from_file(write('e.off', ''))", r"e\.off")
case("file-empty-obj", "g.SurfaceMesh.from_file(write('e.obj', ''))", r"e\.obj")
case("file-empty-stl", "g.SurfaceMesh.from_file(write('e.stl', ''))", r"e\.stl")
case("file-off-header", "g.SurfaceMesh.from_file(write('h.off', 'OFF\\nthree one zero\\n'))", r"h\.off")
case(
    "file-off-negative-counts",
    "g.SurfaceMesh.from_file(write('n.off', 'OFF\\n-3 1 0\\n' + TRI + '3 0 1 2\\n'))",
    r"n\.off",
)
case("file-off-lying-header", "g.SurfaceMesh.from_file(write('l.off', 'OFF\\n2000000000 1 0\\n' + TRI + '3 0 1 2\\n'))",
     r"claims 2000000000 vertices")  # fmt: skip
case("file-off-huge-faces", "g.SurfaceMesh.from_file(write('f.off', 'OFF\\n3 2000000000 0\\n' + TRI + '3 0 1 2\\n'))",
     r"2000000000")  # fmt: skip
case("file-off-short", "g.SurfaceMesh.from_file(write('s.off', 'OFF\\n3 1 0\\n0 0 0\\n1 0 0\\n'))", r"s\.off")
case(
    "file-off-bad-index",
    "g.SurfaceMesh.from_file(write('b.off', 'OFF\\n3 1 0\\n' + TRI + '3 0 1 7\\n'))",
    r"b\.off|vertex 7|7",
)
case(
    "file-off-polygon-size",
    "g.SurfaceMesh.from_file(write('p.off', 'OFF\\n3 1 0\\n' + TRI + '999999999 0 1 2\\n'))",
    r"p\.off",
)
case("file-off-nan", "g.SurfaceMesh.from_file(write('x.off', 'OFF\\n3 1 0\\n0 0 0\\nnan 0 0\\n0 1 0\\n3 0 1 2\\n'))",
     r"non-finite|x\.off")  # fmt: skip
case(
    "file-obj-index-0",
    "g.SurfaceMesh.from_file(write('z.obj', 'v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 0 1 2\\n'))",
    r"z\.obj|index 0|0",
)
case("file-obj-index-huge", "g.SurfaceMesh.from_file(write('h.obj', 'v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1 2 99999999999\\n'))",
     r"h\.obj")  # fmt: skip
case(
    "file-obj-relative-past",
    "g.SurfaceMesh.from_file(write('r.obj', 'v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf -1 -2 -9\\n'))",
    r"r\.obj",
)
case("file-obj-no-faces", "g.SurfaceMesh.from_file(write('v.obj', 'v 0 0 0\\nv 1 0 0\\n'))", r"v\.obj|no triangles")
case("file-stl-truncated", "g.SurfaceMesh.from_file(write('t.stl', b'\\0' * 80 + (1000).to_bytes(4, 'little') + b'\\0' * 60))",
     r"t\.stl")  # fmt: skip
case("file-stl-noise", "g.SurfaceMesh.from_file(write('r.stl', bytes(range(256)) * 3))", r"no triangles could be read")
case("file-stl-ascii-broken", "g.SurfaceMesh.from_file(write('a.stl', 'solid x\\nfacet normal 0 0 1\\nouter loop\\nvertex 0 0\\n'))",
     r"a\.stl")  # fmt: skip
case("file-moebius", "g.SurfaceMesh.from_file(DATA + '/meshes/moebius.obj')", r"one-sided|no flipping|orient")
case("file-write-extension", "grid.write(tmp + '/out.xyz')", r"\.xyz|extension|format")
case("file-write-folder", "grid.write(tmp + '/no/such/folder/out.off')", r"out\.off|cannot")

# --- BREP strings -------------------------------------------------------------------------------------------
case("brep-empty", "g.SurfaceMesh.from_brep('')", r"BREP")
case("brep-garbage", "g.SurfaceMesh.from_brep('DBRep_DrawableShape\\ngarbage')", r"BREP")
case("brep-truncated", "g.SurfaceMesh.from_brep(BREP[: len(BREP) // 2])", r"BREP")
case("brep-face-index", "g.SurfaceMesh.from_brep(BREP, face_index=5)", r"face_index.*5|5.*face_index")
case("brep-face-index-negative", "g.SurfaceMesh.from_brep(BREP, face_index=-1)", r"face_index")
case("brep-faces-out-of-range", "g.SurfaceMesh.from_brep(BREP, faces=[0, 7])", r"faces.*7|7.*faces")
case("brep-faces-repeated", "g.SurfaceMesh.from_brep(BREP, faces=[0, 0])", r"faces")
numbers("brep-edge", "g.SurfaceMesh.from_brep(BREP, max_edge_length={v})", "max_edge_length", ["nan", "neg", "inf"])
numbers("brep-deflection", "g.SurfaceMesh.from_brep(BREP, deflection={v})", "deflection", ["nan", "neg", "inf"])
case("brep-edge-tiny", "g.SurfaceMesh.from_brep(BREP, max_edge_length=1e-6)", r"max_edge_length|max_vertices")
case("brep-max-vertices", "g.SurfaceMesh.from_brep(BREP, max_vertices=0)", r"max_vertices")
case(
    "brep-token-not-a-number", "g.SurfaceMesh.from_brep(FUZZ_BREP)", r"BREP string: it is malformed \(near line 37\)"
)  # looped for ever
case("brep-count-garbage", "g.brep_face_count('nothing')", r"BREP")
case("continued-garbage", "g.continued_face_brep('nothing', 1.0)", r"BREP")
numbers("continued-margin", "g.continued_face_brep(BREP, {v})", "margin", ["nan", "neg", "inf"])
case("continued-continuity", "g.continued_face_brep(BREP, 1.0, continuity=7)", r"continuity")
case("continued-face-index", "g.continued_face_brep(BREP, 1.0, face_index=3)", r"face_index")

# --- mesh queries -------------------------------------------------------------------------------------------
case("vertex-negative", "grid.is_boundary_vertex(-1)", r"out of range|-1")
case("vertex-huge", "grid.is_boundary_vertex(10**9)", r"out of range|1000000000")
case("position-face", "grid.position(grid.n_faces, (1/3, 1/3, 1/3))", r"face")
case("position-face-negative", "grid.position(-1, (1/3, 1/3, 1/3))", r"face")
case("position-bary-nan", "grid.position(0, (np.nan, 0.5, 0.5))", r"barycentric")
case("position-bary-sum", "grid.position(0, (0.5, 0.5, 0.5))", r"barycentric")
case("position-bary-negative", "grid.position(0, (-0.5, 1.0, 0.5))", r"barycentric")
case("closest-nan", "grid.closest_point((np.nan, 0, 0))", r"point.*finite|finite.*point|nan")
case("closest-far", "grid.closest_point((1e160, 0, 0))", r"too far from the mesh")
case("closest-shape", "grid.closest_point((1.0, 2.0))", r"point", TypeError)
case("curvature-smoothing", "grid.curvature(smoothing_passes=-1)", r"smoothing_passes")
case("curvature-smoothing-huge", "grid.curvature(smoothing_passes=10**9)", r"smoothing_passes")
case("chart-of-face", "faced.chart_of([faced.n_faces])", r"face")
case("parameters-no-chart", "grid.parameters([0], [[1/3, 1/3, 1/3]])", r"parameters|exact|chart")
case("exact-face", "faced.exact_positions([faced.n_faces + 3], [[1/3, 1/3, 1/3]])", r"face")
case("exact-rows", "faced.exact_positions([0, 1], [[1/3, 1/3, 1/3]])", r"barycentric|rows")
case("gauss-k-rows", "g.gaussian_curvature_at(grid, [0, 1], [[1/3, 1/3, 1/3]])", r"barycentric|rows")
case("gauss-k-face", "g.gaussian_curvature_at(grid, [999], [[1/3, 1/3, 1/3]])", r"face")
case("gauss-k-float-face", "g.gaussian_curvature_at(grid, np.array([0.7]), [[1/3, 1/3, 1/3]])", r"integers")
case("gauss-k-int64-wrap", "g.gaussian_curvature_at(grid, np.array([2**31 + 1], dtype=np.int64), [[1/3, 1/3, 1/3]])",
     r"range of indices")  # fmt: skip

# --- tracing ------------------------------------------------------------------------------------------------
case("trace-mesh-none", "g.trace_geodesic(None, P, D)", r"mesh", TypeError)
case("trace-start-string", "g.trace_geodesic(grid, 'here', D)", r"start|3D point")
case("trace-start-nan", "g.trace_geodesic(grid, (np.nan, 0.5, 0), D)", r"start|finite")
case("trace-start-short", "g.trace_geodesic(grid, (0.5, 0.5), D)", r"start|3D point")
case("trace-start-face", "g.trace_geodesic(grid, (999, (1/3, 1/3, 1/3)), D)", r"out of range|999")
case("trace-start-bary-sum", "g.trace_geodesic(grid, (0, (0.9, 0.9, 0.9)), D)", r"barycentric")
case("trace-start-bary-nan", "g.trace_geodesic(grid, (0, (np.nan, 0.5, 0.5)), D)", r"barycentric")
case("trace-start-far", "g.trace_geodesic(grid, (1e160, 0, 0), D)", r"too far")
case("trace-direction-zero", "g.trace_geodesic(grid, P, (0, 0, 0))", r"direction")
case("trace-direction-nan", "g.trace_geodesic(grid, P, (np.nan, 0, 0))", r"direction")
case("trace-direction-normal", "g.trace_geodesic(grid, P, (0, 0, 1))", r"normal to the surface")
numbers("trace-length", "g.trace_geodesic(grid, P, D, length={v})", "length", ["nan", "neg", "zero"])
case("trace-max-steps", "g.trace_geodesic(grid, P, D, max_steps=-1)", r"max_steps")
numbers("trace-vertex-tolerance", "g.trace_geodesic(grid, P, D, vertex_tolerance={v})", "vertex_tolerance",
        ["nan", "neg", "huge"])  # fmt: skip
case("traces-rows", "g.trace_geodesics(grid, [0, 1], [[1/3, 1/3, 1/3]], [[1, 0, 0]])", r"barycentric|rows")
case("traces-directions-rows", "g.trace_geodesics(grid, [0], [[1/3, 1/3, 1/3]], [[1, 0, 0], [0, 1, 0]])", r"directions")
case("traces-face", "g.trace_geodesics(grid, [999], [[1/3, 1/3, 1/3]], [[1, 0, 0]])", r"face")
case("traces-threads", "g.trace_geodesics(grid, [0], [[1/3, 1/3, 1/3]], [[1, 0, 0]], threads=-2)", r"threads")
case("traces-threads-huge", "g.trace_geodesics(grid, [0], [[1/3, 1/3, 1/3]], [[1, 0, 0]], threads=100000)", r"threads")
numbers(
    "traces-length",
    "g.trace_geodesics(grid, [0], [[1/3, 1/3, 1/3]], [[1, 0, 0]], length={v})",
    "length",
    ["nan", "neg"],
)
case("traces-direction-zero", "g.trace_geodesics(grid, [0], [[1/3, 1/3, 1/3]], [[0, 0, 0]])", r"direction")

# --- heat method, shortest paths, transport, frames ------------------------------------------------------------
case("heat-none", "g.HeatDistanceSolver(None)", r"got None")
numbers("heat-time-factor", "g.HeatDistanceSolver(grid, time_factor={v})", "time_factor", ["nan", "neg", "zero", "inf"])
case("heat-refinements-negative", "g.HeatDistanceSolver(grid, refinements=-2)", r"refinements .*got -2")
case("heat-refinements-huge", "g.HeatDistanceSolver(big, refinements=4)", r"refinements = 2")
case("heat-vertices-empty", "heat.from_vertices([])", r"vertices|source")
case("heat-vertices-range", "heat.from_vertices([0, 10**6])", r"out of range|1000000")
case("heat-vertices-negative", "heat.from_vertices([-1])", r"out of range|-1")
case("heat-points-rows", "heat.from_points([0, 1], [[1/3, 1/3, 1/3]])", r"barycentric|rows")
case("heat-points-face", "heat.from_points([999], [[1/3, 1/3, 1/3]])", r"face")
case("heat-points-bary", "heat.from_points([0], [[2.0, -0.5, -0.5]])", r"barycentric")
case("distance-field-heat-none", "g.distance_field(None, [0], [[1/3, 1/3, 1/3]], 0.2)", r"heat", TypeError)
numbers("distance-field-width", "g.distance_field(heat, [0], [[1/3, 1/3, 1/3]], {v})", "width", ["nan", "neg", "zero"])
case("shortest-none", "g.ShortestPathSolver(None)", r"got None")
case("shortest-a-nan", "sp.solve((np.nan, 0, 0), (0.5, 0.5, 0))", r"\ba\b|finite")
case("shortest-b-face", "sp.solve((0.5, 0.5, 0), (999, (1/3, 1/3, 1/3)))", r"out of range|999")
case("shortest-b-string", "sp.solve((0.5, 0.5, 0), 'there')", r"\bb\b|3D point")
case(
    "shortest-disconnected",
    "g.ShortestPathSolver(two).solve((0.5, 0.5, 0), (5.5, 0.5, 0))",
    r"connected|component|no path",
)
case("join-one-point", "g.join_with_shortest_paths(grid, [0], [[1/3, 1/3, 1/3]])", r"two|points")
case("join-rows", "g.join_with_shortest_paths(grid, [0, 1], [[1/3, 1/3, 1/3]])", r"barycentric|rows")
case("transport-vector-nan", "g.transport(grid, CF, CB, (np.nan, 0, 0))", r"vector")
case("transport-vector-zero", "g.transport(grid, CF, CB, (0, 0, 0))", r"vector")
case("transport-face", "g.transport(grid, [0, 999], [[1/3, 1/3, 1/3]] * 2, (1, 0, 0))", r"face")
numbers("darboux-spacing", "g.darboux_frame(grid, CF, CB, spacing={v})", "spacing", ["nan", "neg", "inf"])
case("darboux-spacing-tiny", "g.darboux_frame(sphere, SF, SB, spacing=1e-9)", r"choose a spacing of at least")
case("darboux-one-point", "g.darboux_frame(grid, CF[:1], CB[:1])", r"two|points|curve")
case("jacobi-target-nan", "g.jacobi_field(grid, CF, CB, target=[np.nan])", r"target")
case("jacobi-target-negative", "g.jacobi_field(grid, CF, CB, target=[-1.0])", r"target")
case("jacobi-one-point", "g.jacobi_field(grid, CF[:1], CB[:1])", r"two|points|curve")

# --- patterns -----------------------------------------------------------------------------------------------
numbers("pt-width", "g.parallel_transport_pattern(grid, P, D, {v})", "width", ["nan", "neg", "zero", "inf"])
case("pt-width-too-wide", "g.parallel_transport_pattern(sphere, (1.0, 0, 0), (0, 1.0, 0), 100.0)", r"no two curves fit")
numbers("pt-angle", "g.parallel_transport_pattern(grid, P, D, 0.2, angle={v})", "angle", ["nan", "neg", "zero", "inf"])
case("pt-angle-degrees", "g.parallel_transport_pattern(grid, P, D, 0.2, angle=90.0)", r"angle.*radians")
numbers(
    "pt-max-length",
    "g.parallel_transport_pattern(grid, P, D, 0.2, max_length={v})",
    "max_length",
    ["nan", "neg", "zero"],
)
case("pt-direction-zero", "g.parallel_transport_pattern(grid, P, (0, 0, 0), 0.2)", r"direction")
case("pt-start-none", "g.parallel_transport_pattern(grid, None, D, 0.2)", r"start|3D point")
numbers("evo-width", "g.evolution_pattern(grid, P, D, {v})", "width", ["nan", "neg", "zero", "inf"])
case("evo-side", "g.evolution_pattern(grid, P, D, 0.2, side=5)", r"side")
numbers("evo-max-length", "g.evolution_pattern(grid, P, D, 0.2, max_length={v})", "max_length", ["nan", "neg"])
case("evo-max-curves", "g.evolution_pattern(grid, P, D, 0.2, max_curves=-1)", r"max_curves")
case("evo-max-curves-huge", "g.evolution_pattern(grid, P, D, 0.2, max_curves=10**9)", r"max_curves")
numbers("evo-residual", "g.evolution_pattern(grid, P, D, 0.2, max_residual={v})", "max_residual", ["nan", "neg", "inf"])
numbers("pw-width", "g.piecewise_evolution_pattern(grid, P, D, {v})", "width", ["nan", "neg", "zero"])
numbers(
    "pw-tolerance", "g.piecewise_evolution_pattern(grid, P, D, 0.2, tolerance={v})", "tolerance", ["nan", "neg", "inf"]
)
numbers("pw-min-piece", "g.piecewise_evolution_pattern(grid, P, D, 0.2, min_piece_length={v})", "min_piece_length",
        ["nan", "neg", "inf"])  # fmt: skip
numbers(
    "pw-alignment", "g.piecewise_evolution_pattern(grid, P, D, 0.2, alignment={v})", "alignment", ["nan", "neg", "inf"]
)
case("pw-side", "g.piecewise_evolution_pattern(grid, P, D, 0.2, side=-7)", r"side")
case("pw-max-rows", "g.piecewise_evolution_pattern(grid, P, D, 0.2, max_rows=0)", r"max_rows")
numbers("fit-max-length", "g.fit_geodesic(grid, PTS, max_length={v})", "max_length", ["nan", "neg", "zero"])
case("fit-one-point", "g.fit_geodesic(grid, PTS[:1])", r"points")
case(
    "fit-nan-point",
    "g.fit_geodesic(grid, np.array([[0.1, 0.1, 0], [np.nan, 0.5, 0], [0.9, 0.9, 0]]))",
    r"points|finite",
)
case("fit-far", "g.fit_geodesic(grid, PTS * 1e160)", r"too far")
case("fit-shape", "g.fit_geodesic(grid, np.zeros((3, 2)))", r"points", TypeError)
numbers("random-width", "g.random_field(grid, {v})", "width", ["nan", "neg", "zero", "inf"])
case("random-seed-negative", "g.random_field(grid, 0.2, seed=-1)", r"seed", (TypeError, ValueError))
numbers("direction-field-width", "g.direction_field(grid, P, D, {v})", "width", ["nan", "neg", "zero"])
case("direction-field-zero", "g.direction_field(grid, P, (0, 0, 0), 0.2)", r"direction")
numbers("ls-width", "g.level_set_pattern(grid, PHI, {v}, max_iterations=2)", "width", ["nan", "neg", "zero", "inf"])
numbers(
    "ls-lambda", "g.level_set_pattern(grid, PHI, 0.25, lambda_={v}, max_iterations=2)", "lambda_", ["nan", "neg", "inf"]
)
numbers("ls-nu", "g.level_set_pattern(grid, PHI, 0.25, nu={v}, max_iterations=2)", "nu", ["nan", "neg", "inf"])
numbers("ls-time-limit", "g.level_set_pattern(grid, PHI, 0.25, time_limit={v})", "time_limit", ["nan", "neg"])
case("ls-max-iterations", "g.level_set_pattern(grid, PHI, 0.25, max_iterations=-1)", r"max_iterations")
case("ls-solver", "g.level_set_pattern(grid, PHI, 0.25, solver='newton')", r"solver.*newton|newton.*solver")
case("ls-phi-length", "g.level_set_pattern(grid, PHI[:-1], 0.25)", r"phi0")
case("ls-phi-nan", "g.level_set_pattern(grid, np.full(grid.n_vertices, np.nan), 0.25)", r"phi0")
case("ls-phi-inf", "g.level_set_pattern(grid, np.where(np.arange(grid.n_vertices) == 3, np.inf, PHI), 0.25)", r"phi0")
case(
    "ls-phi-constant", "g.level_set_pattern(grid, np.zeros(grid.n_vertices), 0.25, max_iterations=2)", r"phi0|constant"
)
case("ls-progress-not-callable", "g.level_set_pattern(grid, PHI, 0.25, max_iterations=2, progress=5)", r"progress")
case(
    "ls-progress-none",
    "g.level_set_pattern(grid, PHI, 0.25, max_iterations=3, progress=lambda f: None)",
    r"return True to go on",
)
case(
    "ls-progress-str",
    "g.level_set_pattern(grid, PHI, 0.25, max_iterations=3, progress=lambda f: 'yes')",
    r"return True to go on",
)
case("ls-progress-raises", "g.level_set_pattern(grid, PHI, 0.25, max_iterations=3, progress=lambda f: 1 / 0)", r"division",
     ZeroDivisionError)  # fmt: skip
for solver in ("lbfgs", "bobyqa"):
    case("ls-progress-raises-" + solver,
         "g.level_set_pattern(grid, PHI, 0.25, solver=%r, max_iterations=5, progress=lambda f: [][1])" % solver,
         r"index", IndexError)  # fmt: skip
    case("ls-progress-interrupt-" + solver,
         "g.level_set_pattern(grid, PHI, 0.25, solver=%r, max_iterations=5, progress=interrupt)" % solver,
         r"", KeyboardInterrupt)  # fmt: skip
case("web-phi-one", "g.geodesic_web(grid, [PHI], 0.25)", r"phi0")
case("web-phi-length", "g.geodesic_web(grid, [PHI, PHI[:-2]], 0.25)", r"phi0")
numbers("web-width", "g.geodesic_web(grid, [PHI, PHI2], {v}, max_iterations=2)", "width", ["nan", "neg", "zero"])
numbers(
    "web-angle", "g.geodesic_web(grid, [PHI, PHI2], 0.25, angle={v}, max_iterations=2)", "angle", ["nan", "neg", "zero"]
)
case("web-angle-degrees", "g.geodesic_web(grid, [PHI, PHI2], 0.25, angle=60.0)", r"radians .*got 60 rad")
numbers("web-angle-weight", "g.geodesic_web(grid, [PHI, PHI2], 0.25, angle_weight={v}, max_iterations=2)", "angle_weight",
        ["nan", "neg", "inf"])  # fmt: skip
numbers(
    "web-lambda", "g.geodesic_web(grid, [PHI, PHI2], 0.25, lambda_={v}, max_iterations=2)", "lambda_", ["nan", "neg"]
)
numbers("web-nu", "g.geodesic_web(grid, [PHI, PHI2], 0.25, nu={v}, max_iterations=2)", "nu", ["nan", "neg"])
case("web-max-iterations", "g.geodesic_web(grid, [PHI, PHI2], 0.25, max_iterations=-5)", r"max_iterations")
case(
    "web-progress-raises",
    "g.geodesic_web(grid, [PHI, PHI2], 0.25, max_iterations=3, progress=lambda f: {}['k'])",
    r"k",
    KeyError,
)
case(
    "web-progress-none",
    "g.geodesic_web(grid, [PHI, PHI2], 0.25, max_iterations=3, progress=lambda f: None)",
    r"return True to go on",
)
numbers("seg-width", "g.segmented_level_set(grid, D, {v}, max_iterations=2)", "width", ["nan", "neg", "zero"])
numbers(
    "seg-tolerance",
    "g.segmented_level_set(grid, D, 0.25, tolerance={v}, max_iterations=2)",
    "tolerance",
    ["nan", "neg"],
)
numbers("seg-residual", "g.segmented_level_set(grid, D, 0.25, residual_tolerance={v}, max_iterations=2)", "residual_tolerance",
        ["nan", "neg"])  # fmt: skip
numbers("seg-lambda", "g.segmented_level_set(grid, D, 0.25, lambda_={v}, max_iterations=2)", "lambda_", ["nan", "neg"])
case("seg-direction-zero", "g.segmented_level_set(grid, (0, 0, 0), 0.25)", r"direction")
case("seg-direction-nan", "g.segmented_level_set(grid, (np.nan, 1, 0), 0.25)", r"direction")
case("seg-progress-raises", "g.segmented_level_set(grid, D, 0.25, max_iterations=3, progress=lambda f: int('x'))", r"invalid literal",
     ValueError)  # fmt: skip
case("seg-max-iterations", "g.segmented_level_set(grid, D, 0.25, max_iterations=-1)", r"max_iterations")
case("seg-coarse-not-a-mesh", "g.segmented_level_set(grid, D, 0.25, coarse=3)", r"coarse", TypeError)
case("decimate-too-few", "grid.decimated(2)", r"decimated mesh.s vertices")
case("decimate-bad-progress", "grid.decimated(10, progress=3)", r"progress must be a callable")
case("seg-coarse-start-above-neg", "g.segmented_level_set(grid, D, 0.25, coarse_start_above=-1)", r"coarse_start_above")

# --- panels -------------------------------------------------------------------------------------------------
for fn in ("binormal_panels", "tangent_developable_panels"):
    short = fn.split("_")[0]
    numbers(short + "-width", "g.%s(grid, CURVES, {v})" % fn, "width", ["nan", "neg", "zero", "inf"])
    numbers(
        short + "-min-ruling", "g.%s(grid, CURVES, 0.2, min_ruling_angle={v})" % fn, "min_ruling_angle", ["nan", "neg"]
    )
    case(
        short + "-min-ruling-degrees",
        "g.%s(grid, CURVES, 0.2, min_ruling_angle=30.0)" % fn,
        r"min_ruling_angle.*radians",
    )
    numbers(short + "-spacing", "g.%s(grid, CURVES, 0.2, spacing={v})" % fn, "spacing", ["nan", "neg", "inf"])
    case(short + "-curve-type", "g.%s(grid, [1, 2], 0.2)" % fn, r"curves|MeshCurve", (TypeError, ValueError))
    case(short + "-curve-face", "g.%s(grid, [g.MeshCurve([0, 999], np.full((2, 3), 1 / 3))], 0.2)" % fn, r"face|999")
    case(short + "-curve-bary", "g.%s(grid, [g.MeshCurve([0, 1], np.full((2, 3), 0.9))], 0.2)" % fn, r"barycentric")
    case(short + "-other-mesh", "g.%s(grid, SPHERE_CURVES, 0.2)" % fn, r"face|mesh|out of range")
case("border-rows-width", "g.border_rows(grid, CURVES, float('nan'))", r"width.*nan")
case("border-rows-max-rows", "g.border_rows(grid, CURVES, 0.2, max_rows=-1)", r"max_rows")
case("border-rows-max-rows-huge", "g.border_rows(grid, CURVES, 0.2, max_rows=10**8)", r"max_rows")
case("panel-rows", "g.Panel(C3, C3[:2], C3)", r"same number of rows")
case("panel-nan", "g.Panel(C3, C3 + [0, np.nan, 0], C3)", r"finite")
case("panel-inf", "g.Panel(C3, C3, C3 + [np.inf, 0, 0])", r"finite")
case("panel-huge", "g.Panel(C3, C3 + [0, 1, 0], C3 + [1e308, 0, 0])", r"within 1e50 of the origin")  # fuzz_panels
case(
    "panel-s-length",
    "g.Panel(C3, C3 + [0, 1, 0], C3 - [0, 1, 0], s=np.array([0.0, 1.0]))",
    r"one arc length per centre point",
)
case(
    "panel-s-decreasing",
    "g.Panel(C3, C3 + [0, 1, 0], C3 - [0, 1, 0], s=np.array([2.0, 1.0, 0.0]))",
    r"\bs\b|arc length",
)
case(
    "panel-s-nan",
    "g.Panel(C3, C3 + [0, 1, 0], C3 - [0, 1, 0], s=np.array([0.0, np.nan, 2.0]))",
    r"\bs\b|arc length|finite",
)
case(
    "panel-full-rows",
    "g.Panel(C3, C3 + [0, 1, 0], C3 - [0, 1, 0], full_left=C3[:2], full_right=C3[:2])",
    r"one row per centre point",
)
case("panel-one-row", "g.Panel(C3[:1], C3[:1] + [0, 1, 0], C3[:1])", r"two|rows|rulings")
case("panel-shape", "g.Panel(np.zeros((3, 2)), C3, C3)", r"centre", TypeError)
case("panel-gap-none", "g.panel_gap(PANEL, None)", r"\bb\b", TypeError)
case("panel-gap-dict", "g.panel_gap({'centre': C3}, PANEL)", r"\ba\b", TypeError)
case("surface-distance-none", "g.panel_surface_distance(grid, None)", r"panel", TypeError)
case("surface-distance-far", "g.panel_surface_distance(grid, far_panel())", r"within 1e50 of the origin")
case("unroll-none", "g.unroll_panel(None)", r"panel", TypeError)
case("unroll-degenerate", "g.unroll_panel(g.Panel(C3, C3, C3))", r"width|degenerate|zero")
case("trim-far", "g.trim_to_boundary(grid, far_panel())", r"within 1e50 of the origin")

# --- calls without an object or with the wrong one ---------------------------------------------------------
case("new-mesh", "g.SurfaceMesh.__new__(g.SurfaceMesh)", r"", TypeError)
case("new-heat", "g.HeatDistanceSolver.__new__(g.HeatDistanceSolver)", r"", TypeError)
case("new-panel", "g.Panel.__new__(g.Panel)", r"", TypeError)
case("mesh-as-heat", "g.distance_field(grid, [0], [[1/3, 1/3, 1/3]], 0.2)", r"heat", TypeError)
case("result-read-only", "setattr(g.unroll_panel(PANEL), 'length', 0.0)", r"", AttributeError)


def context(tmp=None):
    """The namespace the cases run in."""
    import numpy as np

    import geopat as g

    tmp = tmp or tempfile.mkdtemp(prefix="geopat-bad-")

    def write(name, content):
        path = os.path.join(tmp, name)
        with open(path, "wb") as f:
            f.write(content.encode() if isinstance(content, str) else content)
        return path

    grid = g.make_grid(8, 8, 1.0, 1.0)
    sphere = g.make_icosphere(1.0, 3)
    trace = g.trace_geodesic(grid, (0.05, 0.5, 0.0), (1.0, 0.1, 0.0))
    other = g.trace_geodesic(grid, (0.05, 0.3, 0.0), (1.0, 0.1, 0.0))
    strace = g.trace_geodesic(sphere, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), length=2.0)
    curve = g.MeshCurve(trace.faces, trace.barycentric)
    two = g.SurfaceMesh(np.vstack([grid.vertices, grid.vertices + [5.0, 0, 0]]),
                        np.vstack([grid.faces, grid.faces + grid.n_vertices]))  # fmt: skip
    with open(os.path.join(DATA, "faces", "OCC22968-cylface.brep")) as f:
        brep = f.read()
    with open(os.path.join(HERE, "..", "fuzz", "regressions", "brep", "edge_curve_token_not_a_number"), "rb") as f:
        fuzz_brep = f.read()[1:].decode()  # the harness's first byte picks the face
    c3 = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])
    panel = g.Panel(c3, c3 + [0, 1, 0], c3 - [0, 1, 0])

    def interrupt(_f):
        raise KeyboardInterrupt

    return {
        "g": g, "geopat": g, "np": np, "tmp": tmp, "write": write, "DATA": DATA,
        "V3": np.eye(3), "F3": np.array([[0, 1, 2]]), "V4": np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]]),
        "TRI": "0 0 0\n1 0 0\n0 1 0\n", "grid": grid, "sphere": sphere, "two": two,
        "big": g.make_icosphere(1.0, 6), "faced": g.SurfaceMesh.from_brep(brep), "BREP": brep, "FUZZ_BREP": fuzz_brep,
        "P": (0.5, 0.5, 0.0), "D": (1.0, 0.2, 0.0), "CF": trace.faces, "CB": trace.barycentric,
        "SF": strace.faces[:50], "SB": strace.barycentric[:50],
        "PTS": np.array([[0.1, 0.1, 0.0], [0.5, 0.45, 0.0], [0.9, 0.9, 0.0]]),
        "PHI": g.random_field(grid, 0.25, seed=1), "PHI2": g.random_field(grid, 0.25, seed=2),
        "CURVES": [curve, g.MeshCurve(other.faces, other.barycentric)],
        "SPHERE_CURVES": [g.MeshCurve(strace.faces, strace.barycentric)],
        "C3": c3, "PANEL": panel,
        "far_panel": lambda: g.Panel(c3 + [1e160, 0, 0], c3 + [1e160, 1, 0], c3 + [1e160, -1, 0]),
        "heat": g.HeatDistanceSolver(grid), "sp": g.ShortestPathSolver(grid), "interrupt": interrupt,
    }  # fmt: skip


def check(c, namespace):
    """None when the case raised what it must; otherwise what went wrong, in a line."""
    import re

    try:
        exec(c.code, dict(namespace))
    except BaseException as e:  # noqa: BLE001 - KeyboardInterrupt is one of the expected errors
        if not isinstance(e, c.error):
            return "raised %s: %s" % (type(e).__name__, str(e)[:300])
        if not re.search(c.match, str(e), re.S):
            return "message does not match %r: %s" % (c.match, str(e)[:300])
        return None
    return "returned without an error"


def _probe(argv):
    """Each case in a process of its own: crashes and hangs show as such."""
    import argparse
    import subprocess

    ap = argparse.ArgumentParser()
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("-k", default="")
    args = ap.parse_args(argv)
    mod = os.environ.get("GEOPAT_MOD", os.path.join(ROOT, "build", "Mod", "GeodesicPatterns"))
    bad = 0
    for c in CASES:
        if args.k not in c.id:
            continue
        code = "import sys; sys.path[:0] = [%r, %r]\nimport bad_inputs as b\nc = [c for c in b.CASES if c.id == %r][0]\n" \
               "r = b.check(c, b.context())\nprint(r or 'ok')\n" % (mod, HERE, c.id)  # fmt: skip
        try:
            p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=args.timeout)
            out = p.stdout.strip().splitlines()[-1] if p.returncode == 0 and p.stdout.strip() else "exit %d: %s" % (
                p.returncode, p.stderr.strip()[-300:])  # fmt: skip
        except subprocess.TimeoutExpired:
            out = "hung (over %g s)" % args.timeout
        if out != "ok":
            bad += 1
            print("%-36s %s" % (c.id, out), flush=True)
    print("%d cases, %d not as they must be" % (len([c for c in CASES if args.k in c.id]), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(_probe(sys.argv[1:]))
