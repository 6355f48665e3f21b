"""The compiled core from Python, without FreeCAD: arrays in and out, errors, threads."""

import math
import os

import numpy as np
import pytest
from conftest import DATA, RESOURCES, SANITIZED

import geopat


def quad():
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    F = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
    return V, F


def test_mesh_from_arrays_round_trips():
    V, F = quad()
    m = geopat.SurfaceMesh(V, F)
    assert (m.n_vertices, m.n_faces, m.n_edges, m.n_components) == (4, 2, 5, 1)
    np.testing.assert_array_equal(m.vertices, V)
    np.testing.assert_array_equal(m.faces, F)
    assert m.total_area() == pytest.approx(1.0)
    assert m.boundary_loops() == [[0, 1, 2, 3]] or sorted(m.boundary_loops()[0]) == [0, 1, 2, 3]


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda V, F: (V[:0], F), "no vertices"),
        (lambda V, F: (V, F[:0]), "no triangles"),
        (lambda V, F: (np.where(np.arange(12).reshape(4, 3) == 4, np.nan, V), F), "vertex 1 has a non-finite"),
        (lambda V, F: (V, np.array([[0, 1, 2], [0, 2, 9]])), "refers to vertex 9"),
        (lambda V, F: (V, np.array([[0, 1, 2], [0, 2, 2]])), "repeats a vertex"),
        (lambda V, F: (V, np.array([[0, 1, 2], [0, 3, 2]])), "orientation is inconsistent"),
    ],
)
def test_validation_errors_are_value_errors(mutate, message):
    V, F = mutate(*quad())
    with pytest.raises(ValueError, match=message):
        geopat.SurfaceMesh(V, F)


def test_bad_calls_raise_and_do_not_crash():
    m = geopat.make_grid(3, 3, 1.0, 1.0)
    with pytest.raises(ValueError, match="out of range"):
        geopat.trace_geodesic(m, (99, (1.0, 0.0, 0.0)), (1.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="normal to the surface"):
        geopat.trace_geodesic(m, (0.5, 0.5, 0.0), (0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="length must be positive"):
        geopat.trace_geodesic(m, (0.5, 0.5, 0.0), (1.0, 0.0, 0.0), length=-1.0)
    with pytest.raises(ValueError, match="3D point"):
        geopat.trace_geodesic(m, "here", (1.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="BREP"):
        geopat.SurfaceMesh.from_brep("not a brep")
    with pytest.raises(ValueError, match="cannot open"):
        geopat.SurfaceMesh.from_file("/nonexistent.off")
    with pytest.raises(TypeError):
        geopat.SurfaceMesh(np.zeros((4, 2)), np.zeros((1, 3), dtype=np.int32))
    # the interpreter is still fine
    assert geopat.trace_geodesic(m, (0.5, 0.5, 0.0), (1.0, 0.0, 0.0)).stop == "boundary"


def test_trace_on_plane_is_straight_and_reports_stop():
    m = geopat.make_grid(10, 10, 10.0, 10.0)
    t = geopat.trace_geodesic(m, (1.0, 1.0, 0.0), (1.0, 1.0, 0.0))
    assert t.stop == "boundary"
    assert np.abs(t.points[:, 0] - t.points[:, 1]).max() < 1e-9
    assert t.length == pytest.approx(9 * math.sqrt(2), abs=1e-9)
    assert (t.vertices >= 0).sum() >= 9
    t = geopat.trace_geodesic(m, (2.0, 3.0, 0.0), (1.0, 0.0, 0.0), length=4.0)
    assert t.stop == "length" and t.length == pytest.approx(4.0)
    np.testing.assert_allclose(t.points[-1], [6.0, 3.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(t.final_direction, [1.0, 0.0, 0.0], atol=1e-12)


def test_batch_matches_single_and_runs_threads():
    m = geopat.make_icosphere(5.0, 4)
    rng = np.random.default_rng(0)
    n = 64
    faces = rng.integers(0, m.n_faces, n).astype(np.int32)
    bary = np.full((n, 3), 1.0 / 3)
    dirs = np.cross(m.face_normals()[faces], rng.normal(size=(n, 3)))
    many = geopat.trace_geodesics(m, faces, bary, dirs, length=20.0, threads=2)
    for i in (0, 17, 63):
        one = geopat.trace_geodesic(m, (int(faces[i]), bary[i]), dirs[i], length=20.0)
        np.testing.assert_allclose(many[i].points, one.points)
    assert all(t.stop == "length" for t in many)
    with pytest.raises(ValueError, match="same length"):
        geopat.trace_geodesics(m, faces, bary[:3], dirs)


def test_cutty_from_file():
    m = geopat.SurfaceMesh.from_file(os.path.join(DATA, "cutty.off"))
    assert m.n_vertices == 1272
    c = m.curvature()
    assert c.d1.shape == c.d2.shape == (1272, 3) and c.mean.shape == (1272,)
    assert c.gaussian.shape == (1272,)
    assert np.all(c.k1 >= c.k2)


def test_brep_mesh_maps_back_to_exact_surface():
    brep = open(os.path.join(RESOURCES, "examples", "roof.brep")).read()
    assert geopat.brep_face_count(brep) == 1
    m = geopat.SurfaceMesh.from_brep(brep, max_edge_length=800.0)
    assert m.has_parameters and m.has_exact_surface
    angles = m.corner_angles()
    assert (angles.min(axis=1) >= math.radians(20)).mean() >= 0.99
    faces = np.arange(0, m.n_faces, 7, dtype=np.int32)
    bary = np.tile([0.2, 0.3, 0.5], (len(faces), 1))
    uv = m.parameters(faces, bary)
    X = m.exact_positions(faces, bary)
    P = np.array([m.position(int(f), b) for f, b in zip(faces, bary)])
    assert np.linalg.norm(X - P, axis=1).max() < 0.05 * 800
    assert uv.shape == (len(faces), 2)
    assert m.vertex_parameters().shape == (m.n_vertices, 2)


def test_shortest_paths_transport_frames_jacobi_heat():
    R = 10.0
    m = geopat.make_icosphere(R, 4)
    sp = geopat.ShortestPathSolver(m)
    r = sp.solve((R, 0.0, 0.0), (0.0, R, 0.0))
    assert r.length == pytest.approx(R * math.pi / 2, rel=2e-3)
    assert r.points.shape[1] == 3 and len(r.faces) == len(r.points)
    with pytest.raises(ValueError, match="coincide"):
        sp.solve((R, 0.0, 0.0), (R, 0.0, 0.0))
    # transport around a geodesic triangle (an octant, turned off the mesh's symmetry lines):
    # the rotation once around is the enclosed area / R² = pi / 2
    c, s_ = math.cos(0.3), math.sin(0.3)
    rot = np.array([[c, -s_, 0], [s_, c, 0], [0, 0, 1]]) @ np.array([[1, 0, 0], [0, c, -s_], [0, s_, c]])
    corners = [rot @ p for p in np.eye(3) * R]
    cf = np.array([m.closest_point(p)[0] for p in corners], dtype=np.int32)
    cb = np.array([m.closest_point(p)[1] for p in corners])
    faces, bary = geopat.join_with_shortest_paths(m, cf, cb, closed=True)
    normal = m.face_normals()[faces[0]]
    v0 = np.cross(normal, [0.3, 0.5, 0.7])
    vecs, hol, closed = geopat.transport(m, faces, bary, v0)
    assert closed and vecs.shape == (len(faces), 3)
    assert hol == pytest.approx(math.pi / 2, rel=0.03)
    t = geopat.trace_geodesic(m, (R, 0.0, 0.0), (0.0, 0.6, 0.8), length=10.0)
    fr = geopat.darboux_frame(m, t.faces, t.barycentric, spacing=1.0)
    assert np.abs(fr.geodesic_curvature[2:-2]).max() < 0.05 / R
    assert fr.normal_curvature[2:-2] == pytest.approx(1 / R, rel=0.05)
    J = geopat.jacobi_field(m, t.faces, t.barycentric)
    np.testing.assert_allclose(J.w1, np.cos(J.s / R), atol=0.03)
    h = geopat.HeatDistanceSolver(m)
    d = h.from_vertices([0])
    p0 = m.vertices[0]
    exact = R * np.arctan2(np.linalg.norm(np.cross(p0, m.vertices), axis=1), m.vertices @ p0)
    far = exact > 3 * m.mean_edge_length()
    assert np.mean(np.abs(d[far] - exact[far]) / exact[far]) < 0.01
    d2 = h.from_points(t.faces, t.barycentric)
    assert d2.shape == (m.n_vertices,) and d2.min() == pytest.approx(0.0, abs=1e-6)


@pytest.mark.parametrize("solver", ["lbfgs", "bobyqa"])
def test_an_error_in_a_progress_callback_is_raised_not_swallowed(solver):
    """nlopt turns an exception in the objective into a bare failure; the core keeps it and raises
    it after the optimisation (before, the call returned 'converged')."""
    m = geopat.make_grid(12, 12, 1.0, 1.0)
    phi = geopat.random_field(m, 0.2)

    def progress(fraction):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        geopat.level_set_pattern(m, phi, 0.2, solver=solver, max_iterations=20, progress=progress)
    # a callback that returns False still cancels
    with pytest.raises(geopat.Cancelled):
        geopat.level_set_pattern(m, phi, 0.2, solver=solver, max_iterations=20, progress=lambda f: False)


def test_solvers_on_no_mesh_out_of_range_vertices_and_huge_primitives_are_refused():
    """These crashed the interpreter (a null mesh dereferenced, an unchecked index, n m overflowing)."""
    with pytest.raises(ValueError, match="got None"):
        geopat.HeatDistanceSolver(None)
    with pytest.raises(ValueError, match="got None"):
        geopat.ShortestPathSolver(None)
    m = geopat.make_grid(3, 3, 1.0, 1.0)
    for v in (-1, 10**9):
        with pytest.raises(ValueError, match="out of range"):
            m.is_boundary_vertex(v)
    assert m.is_boundary_vertex(0)
    with pytest.raises(ValueError, match="fewer divisions"):
        geopat.make_torus(3, 1, 60000, 60000)
    with pytest.raises(ValueError, match="fewer divisions"):
        geopat.make_grid(100000, 100000, 1.0, 1.0)


def test_nan_and_negative_weights_are_refused_naming_the_parameter():
    m = geopat.make_grid(8, 8, 1.0, 1.0)
    phi = geopat.random_field(m, 0.25)
    for kw, name in (({"lambda_": float("nan")}, "lambda_"), ({"nu": -1.0}, "nu")):
        with pytest.raises(ValueError, match=name + r" must lie in \[0, inf\) \(got"):
            geopat.level_set_pattern(m, phi, 0.25, max_iterations=2, **kw)
    start = (0, (1 / 3, 1 / 3, 1 / 3))
    with pytest.raises(ValueError, match=r"alignment must lie in \[0, inf\) \(got nan"):
        geopat.piecewise_evolution_pattern(m, start, (1.0, 0.0, 0.0), 0.25, alignment=float("nan"))


def test_a_point_too_far_away_is_refused_not_read_as_face_minus_one():
    m = geopat.make_grid(4, 4, 1.0, 1.0)
    with pytest.raises(ValueError, match="too far from the mesh"):
        m.closest_point((1e160, 0.0, 0.0))
    with pytest.raises(ValueError, match="too far from the mesh"):
        geopat.fit_geodesic(m, np.array([[1e160, 0.0, 0.0], [2e160, 0.0, 0.0], [3e160, 1.0, 0.0]]), 10.0)
    f, _b = m.closest_point((0.5, 0.5, 10.0))
    assert 0 <= f < m.n_faces


def test_a_progress_callback_must_return_a_bool():
    m = geopat.make_grid(8, 8, 1.0, 1.0)
    phi = geopat.random_field(m, 0.25)
    seen = []
    r = geopat.level_set_pattern(m, phi, 0.25, max_iterations=3, progress=lambda f: seen.append(f) or True)
    assert seen and r.iterations >= 1
    for bad in (lambda f: None, lambda f: "yes"):
        with pytest.raises(ValueError, match="return True to go on"):
            geopat.level_set_pattern(m, phi, 0.25, max_iterations=3, progress=bad)


def test_index_arrays_are_integers_within_range_never_rounded_or_wrapped():
    m = geopat.make_grid(4, 4, 1.0, 1.0)
    bary = np.array([[0.2, 0.3, 0.5]])
    for faces in (np.array([1]), np.array([1], dtype=np.int64), np.array([1], dtype=np.uint16), [1]):
        assert geopat.gaussian_curvature_at(m, faces, bary).shape == (1,)
    with pytest.raises(ValueError, match="must hold integers"):
        geopat.gaussian_curvature_at(m, np.array([0.7]), bary)
    with pytest.raises(ValueError, match="beyond the range of indices"):
        geopat.gaussian_curvature_at(m, np.array([2**31 + 1], dtype=np.int64), bary)
    with pytest.raises(ValueError, match="must hold integers"):
        geopat.SurfaceMesh(np.eye(3), np.array([[0.0, 1.0, 2.0]]))
    with pytest.raises(ValueError, match="3 columns"):
        geopat.SurfaceMesh(np.eye(3), np.array([[0, 1, 2, 0]]))
    assert geopat.SurfaceMesh(np.eye(3), np.array([[0, 1, 2]], dtype=np.int64)).n_faces == 1


def test_mesh_files_are_read_as_written_and_lying_headers_refused(tmp_path):
    tri = "0 0 0\n1 0 0\n0 1 0\n"
    plain = tmp_path / "t.off"
    plain.write_text("OFF\n3 1 0\n" + tri + "3 0 1 2\n")
    coff = tmp_path / "c.off"  # colours after every vertex and face
    coff.write_text("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 9 9 9\n")
    noff = tmp_path / "n.off"  # normals after every vertex
    noff.write_text("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n")
    ref = geopat.SurfaceMesh.from_file(str(plain))
    for f in (coff, noff):
        got = geopat.SurfaceMesh.from_file(str(f))
        np.testing.assert_array_equal(got.vertices, ref.vertices)
        np.testing.assert_array_equal(got.faces, ref.faces)
    huge = tmp_path / "huge.off"  # 60 bytes that claim two billion vertices
    huge.write_text("OFF\n2000000000 1 0\n" + tri + "3 0 1 2\n")
    with pytest.raises(ValueError, match="claims 2000000000 vertices"):
        geopat.SurfaceMesh.from_file(str(huge))
    noise = tmp_path / "noise.stl"
    noise.write_bytes(bytes(range(256)) * 3)
    with pytest.raises(ValueError, match="no triangles could be read"):
        geopat.SurfaceMesh.from_file(str(noise))


def test_work_is_bounded_before_it_starts():
    sphere = geopat.make_icosphere(1.0, 3)  # closed: an unbounded trace never ends by itself
    t = geopat.trace_geodesic(sphere, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    assert t.stop == "step_limit" and len(t.points) <= max(100000, 20 * sphere.n_faces) + 2
    with pytest.raises(ValueError, match="max_steps must be positive"):
        geopat.trace_geodesic(sphere, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), max_steps=-1)
    # a huge finite length round a closed surface (found by fuzz_trace: 10 million crossings recorded)
    t2 = geopat.trace_geodesic(sphere, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), length=5e303)
    assert t2.stop == "step_limit" and len(t2.points) <= 2_000_000 + 2
    faces, bary = t.faces[:50], t.barycentric[:50]
    with pytest.raises(ValueError, match="choose a spacing of at least"):
        geopat.darboux_frame(sphere, faces, bary, spacing=1e-9)
    big = geopat.make_icosphere(1.0, 6)  # 81,920 triangles: four refinements would be 21 million
    with pytest.raises(ValueError, match="use refinements = 2"):
        geopat.HeatDistanceSolver(big, refinements=4)
    with pytest.raises(ValueError, match="no two curves fit"):
        geopat.parallel_transport_pattern(sphere, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 100.0)


def test_angles_of_the_core_are_radians_and_messages_say_so():
    m = geopat.make_grid(8, 8, 1.0, 1.0)
    phi = [geopat.random_field(m, 0.25, seed=s) for s in (1, 2)]
    with pytest.raises(ValueError, match=r"radians .*got 60 rad \(3437"):
        geopat.geodesic_web(m, phi, 0.25, angle=60.0)
    with pytest.raises(ValueError, match="min_ruling_angle must lie in .* radians"):
        geopat.binormal_panels(m, [], 0.5, min_ruling_angle=30.0)


def test_panels_made_in_python_are_checked_and_measured_exactly():
    centre = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])
    panel = geopat.Panel(centre, centre + [0, 1, 0], centre - [0, 1, 0])
    np.testing.assert_allclose(panel.s, [0.0, 1.0, 2.0])
    np.testing.assert_allclose(panel.ruling_angle, math.pi / 2)
    assert not panel.trimmed and len(panel) == 3
    # two flat strips 2 wide whose facing edges are 1 apart: the gap is 1, no overlap
    other = geopat.Panel(centre + [0, 3, 0], centre + [0, 4, 0], centre + [0, 2, 0])
    gap = geopat.panel_gap(panel, other)
    assert gap.max_gap == pytest.approx(1.0) and gap.max_overlap == 0.0
    flat = geopat.unroll_panel(panel)
    assert flat.length == pytest.approx(2.0) and flat.min_width == pytest.approx(2.0)
    assert flat.gaussian_curvature == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="one arc length per centre point"):
        geopat.Panel(centre, centre + [0, 1, 0], centre - [0, 1, 0], s=np.array([0.0, 1.0]))
    with pytest.raises(ValueError, match="one row per centre point"):
        geopat.Panel(centre, centre + [0, 1, 0], centre - [0, 1, 0], full_left=centre[:2], full_right=centre[:2])
    with pytest.raises(ValueError, match="same number of rows"):
        geopat.Panel(centre, centre[:2], centre)
    with pytest.raises(ValueError, match="finite"):
        geopat.Panel(centre, centre + [0, float("nan"), 0], centre)
    # results cannot be changed from Python
    with pytest.raises(AttributeError):
        flat.length = 0.0


def test_objects_made_by_new_without_their_constructor_are_refused_not_crashed():
    """pybind11 2.10 hands out raw storage for cls.__new__(cls) (a crash on first use): every class
    of geopat constructs in __new__, so a bare __new__ raises TypeError; construction is unchanged."""
    classes = [c for c in vars(geopat).values() if isinstance(c, type) and c.__module__ == "geopat"]
    classes = [c for c in classes if not issubclass(c, BaseException) and not hasattr(c, "__members__")]
    assert len(classes) >= 25
    for cls in classes:
        with pytest.raises(TypeError):
            cls.__new__(cls)
    m = geopat.SurfaceMesh(np.eye(3), [[0, 1, 2]])
    assert m.n_faces == 1 and geopat.MeshCurve([0, 0], np.full((2, 3), 1 / 3)).faces.tolist() == [0, 0]
    assert isinstance(geopat.HeatDistanceSolver(m), geopat.HeatDistanceSolver)


def test_a_failed_construction_leaves_no_half_made_object_in_its_traceback():
    """The raw storage of an object whose constructor raised was a local of the traceback's frames
    (pytest printed its repr from uninitialised memory, seen under ASan): it is dropped."""
    with pytest.raises(ValueError) as info:
        geopat.SurfaceMesh(np.zeros((0, 3)), [[0, 1, 2]])
    tb = info.value.__traceback__
    while tb is not None:
        assert not any(isinstance(v, geopat.SurfaceMesh) for v in tb.tb_frame.f_locals.values())
        tb = tb.tb_next


@pytest.mark.parametrize("scale", [1e150, 1e-150, 2e50, 1e-51])
def test_a_mesh_beyond_the_range_of_the_arithmetic_is_refused_with_its_scale(scale):
    m = geopat.make_grid(3, 3, 1.0, 1.0)
    with pytest.raises(ValueError, match="rescale the mesh"):
        geopat.SurfaceMesh(m.vertices * scale, m.faces)
    # a tiny face beside a far vertex (found by fuzz_mesh_arrays: accepted with zero area)
    V = np.vstack([np.eye(3) * 1e-300, [[1.0, 1.0, 1.0]]])
    with pytest.raises(ValueError, match="below the core's smallest face"):
        geopat.SurfaceMesh(V, [[0, 1, 2]])


def _measures(s):
    """Results of the main computations on a sphere and a plane scaled by s, in units of s."""
    sphere = geopat.make_icosphere(1.0, 3)
    sphere = geopat.SurfaceMesh(sphere.vertices * s, sphere.faces)
    grid = geopat.make_grid(8, 8, 1.0, 1.0)
    grid = geopat.SurfaceMesh(grid.vertices * s, grid.faces)
    start, direction = np.array([0.5, 0.5, 0.0]) * s, (1.0, 0.2, 0.0)
    trace = geopat.trace_geodesic(grid, np.array([0.1, 0.1, 0.0]) * s, (1.0, 0.3, 0.0))
    panels = geopat.binormal_panels(grid, [geopat.MeshCurve(trace.faces, trace.barycentric)], 0.2 * s)
    pt = geopat.parallel_transport_pattern(grid, start, direction, 0.2 * s)
    ev = geopat.evolution_pattern(grid, start, direction, 0.2 * s)
    phi = geopat.random_field(grid, 0.25 * s)
    a, b = np.array([1.0, 0.0, 0.0]) * s, np.array([0.0, 0.6, 0.8]) * s
    return {
        "area": sphere.total_area() / s**2,
        "gaussian curvature": float(np.median(sphere.curvature().gaussian)) * s**2,
        "heat distance": float(geopat.HeatDistanceSolver(sphere).from_vertices([0]).max()) / s,
        "shortest path": geopat.ShortestPathSolver(sphere).solve(a, b).length / s,
        "trace": geopat.trace_geodesic(sphere, a, (0.0, 1.0, 0.0), length=np.pi * s).length / s,
        "closest point": float(sphere.position(*sphere.closest_point(a * 2)) @ a) / s**2,
        "transport curves": len(pt.curves),
        "transport spacing": float(np.mean(pt.spacing[0].width)) / s,
        "evolution curves": len(ev.pattern.curves),
        "level-set energy": geopat.level_set_pattern(grid, phi, 0.25 * s, max_iterations=5).final.total,
        "plank length": sum(geopat.unroll_panel(p).length for p in panels.panels) / s,
    }


def test_results_scale_with_the_mesh_across_the_range_the_core_accepts():
    """From 1e-50 to 1e50 every result is the unit mesh's, scaled: no absolute tolerance, no
    overflow or underflow (before: a pattern at 1e-18 hung, the heat method gave 0 at 1e+-60)."""
    unit = _measures(1.0)
    for s in (1e-50, 1e-20, 1e-3, 1e3, 1e20, 1e50):
        got = _measures(s)
        for name, value in unit.items():
            assert got[name] == pytest.approx(value, rel=1e-6), "%s at scale %g: %r against %r" % (
                name,
                s,
                got[name],
                value,
            )


class _StopAt:
    """A progress callback that says stop from its n-th ask on; late(): how long after that first
    no the caller got back. (Counted in asks, not seconds: a stop placed at a fraction of a build
    timed earlier came after the end of a later, quicker build when the machine's load fell.)"""

    def __init__(self, n):
        import time

        self.clock, self.n, self.asks, self.said_no = time.perf_counter, max(1, n), 0, None

    def __call__(self, f):
        self.asks += 1
        if self.asks < self.n:
            return True
        self.said_no = self.said_no or self.clock()
        return False

    def late(self):
        return self.clock() - self.said_no


def test_a_tessellation_and_a_mesh_s_construction_cancel_within_50_ms_of_being_told():
    """They report no fraction: the core asks progress(-1) about every 50 ms (issue 13: Cancel
    within 0.5 s). The roof at 100 mm (about 260k triangles) takes about 0.6 s."""
    import time

    brep = open(os.path.join(RESOURCES, "examples", "roof.brep")).read()
    asked = []

    def go_on(f):
        asked.append(f)
        return True

    t0 = time.perf_counter()
    m = geopat.SurfaceMesh.from_brep(brep, max_edge_length=100.0, progress=go_on)
    full = time.perf_counter() - t0
    assert m.n_faces > 200_000 and asked and set(asked) == {-1.0}
    assert len(asked) >= full / 0.05 / 3  # about every 50 ms
    stop = _StopAt(min(3, len(asked) // 2))  # (asked about every 50 ms: a third of the way or sooner)
    with pytest.raises(geopat.Cancelled, match="tessellation cancelled"):
        geopat.SurfaceMesh.from_brep(brep, max_edge_length=100.0, progress=stop)
    late = stop.late()
    print(
        "tessellation of %d triangles %.2f s, asked %d times; cancelled %.3f s after the answer"
        % (m.n_faces, full, len(asked), late)
    )
    assert late < 0.05 or SANITIZED
    with pytest.raises(geopat.Cancelled, match="building the mesh cancelled"):
        geopat.SurfaceMesh(m.vertices, m.faces, progress=lambda f: False)
    with pytest.raises(ValueError, match="progress must be a callable"):
        geopat.SurfaceMesh.from_brep(brep, max_edge_length=800.0, progress=3)


def _asked_through(make):
    """make(progress) with a progress that goes on: (seconds, the times of the asks)."""
    import time

    asked = []

    def go_on(f):
        assert f == -1.0
        asked.append(time.perf_counter())
        return True

    t0 = time.perf_counter()
    make(go_on)
    t1 = time.perf_counter()
    return t1 - t0, [t0] + asked + [t1]


def test_the_heat_method_s_factorisations_cancel_within_50_ms_and_leave_a_clean_exit():
    """CHOLMOD's factorisations never check for Cancel: they run on a thread of their own while
    the constructor asks progress(-1) every 50 ms (before, none was asked in them: 0.9 s at 260k
    triangles). A cancelled one runs on in the background; the next solver waits for it, and the
    interpreter, exiting right after a Cancel, waits for it too and exits cleanly."""
    import subprocess
    import sys

    brep = open(os.path.join(RESOURCES, "examples", "roof.brep")).read()
    m = geopat.SurfaceMesh.from_brep(brep, max_edge_length=100.0)
    full, times = _asked_through(lambda p: geopat.HeatDistanceSolver(m, progress=p))
    gaps = np.diff(times)
    print(
        "heat solver on %d triangles: %.2f s, asked %d times, largest gap %.3f s"
        % (m.n_faces, full, len(times) - 2, gaps.max())
    )
    assert m.n_faces > 200_000 and len(times) > 2
    if not SANITIZED:  # (there the Debug build's assembly loops alone took 0.47 s between asks)
        assert gaps.max() < 0.2 and len(times) - 2 >= full / 0.05 / 3
    # the first four asks come before the first factorisation; from the fifth on it asks from inside
    # it (about 0.4 s at 256k triangles: 8 asks): the sixth stops inside a factorisation
    stop = _StopAt(min(6, (len(times) - 2) // 2))
    with pytest.raises(geopat.Cancelled, match="heat method's factorisation cancelled"):
        geopat.HeatDistanceSolver(m, progress=stop)
    assert stop.late() < 0.05 or SANITIZED
    d = geopat.HeatDistanceSolver(m, progress=lambda f: True).from_vertices([0])
    assert np.array_equal(d, geopat.HeatDistanceSolver(m).from_vertices([0]))
    script = (
        "import sys; sys.path.insert(0, %r); import geopat\n"
        "m = geopat.SurfaceMesh.from_brep(open(%r).read(), max_edge_length=100.0)\n"
        "asks = []\n"
        "try:\n"
        "    geopat.HeatDistanceSolver(m, progress=lambda f: asks.append(f) or len(asks) < 8)\n"
        "except geopat.Cancelled:\n"
        "    print('cancelled')\n"
    ) % (os.path.dirname(geopat.__file__), os.path.join(RESOURCES, "examples", "roof.brep"))
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "cancelled", done.stderr


def test_the_segmented_level_set_reports_both_stages_and_cancels_in_the_patches():
    """The field to 0.3, then the patches' level sets (before, the patches' stage reported
    nothing and could not be cancelled)."""
    m = geopat.make_saddle(1.0, 0.5, 30)
    told = []

    def go_on(f):
        told.append(f)
        return True

    r = geopat.segmented_level_set(m, (1, 0.3, 0), 0.25, max_iterations=30, progress=go_on)
    assert len(r.patches) >= 1
    fractions = [f for f in told if f >= 0]
    assert fractions == sorted(fractions) and 0 <= fractions[0] <= 0.3 and 0.3 in fractions
    assert any(f > 0.3 for f in fractions)  # the patches' level sets report
    # the field's own fraction moves towards its stop (it was iteration / 200: about 0.03)
    assert max(f for f in fractions if f < 0.3) > 0.15

    def stop_in_the_patches(f):
        return f <= 0.3

    with pytest.raises(geopat.Cancelled):
        geopat.segmented_level_set(m, (1, 0.3, 0), 0.25, max_iterations=30, progress=stop_in_the_patches)
