"""Tracer speed against geometry-central (potpourri3d's GeodesicTracer) in the same run.

Run by `make bench` with a throwaway virtual environment's Python that has potpourri3d
installed; potpourri3d is not a dependency of the project. Both tracers get the same mesh
(a 160k-triangle torus), the same starts, directions and lengths, and both return the path
to numpy, so the figures compare like with like.
"""

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.environ.get("GEOPAT_MOD", "build/Mod/GeodesicPatterns"))
import geopat  # noqa: E402

try:
    import potpourri3d as pp3d
except ImportError:  # pragma: no cover - depends on the benchmark environment
    pp3d = None


def main():
    mesh = geopat.make_torus(3.0, 1.0, 400, 200)
    V, F = mesh.vertices, mesh.faces
    rng = np.random.default_rng(42)
    n, length = 2000, 40.0
    faces = rng.integers(0, mesh.n_faces, n).astype(np.int32)
    ab = rng.random((n, 2))
    flip = ab.sum(axis=1) > 1
    ab[flip] = 1 - ab[flip]
    bary = np.column_stack([1 - ab.sum(axis=1), ab])
    normals = mesh.face_normals()[faces]
    rand = rng.normal(size=(n, 3))
    dirs = np.cross(normals, rand)
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]

    rows = []
    geopat.trace_geodesics(mesh, faces[:50], bary[:50], dirs[:50], length=length, threads=1)  # warm up
    for threads in (1, 0):
        t0 = time.perf_counter()
        res = geopat.trace_geodesics(mesh, faces, bary, dirs, length=length, threads=threads)
        dt = time.perf_counter() - t0
        crossings = sum(r.crossings for r in res)
        rows.append(("geopat, %s thread(s)" % (threads or os.cpu_count()), crossings, dt))
    if pp3d is not None:
        tracer = pp3d.GeodesicTracer(V, F)
        tracer.trace_geodesic_from_face(int(faces[0]), bary[0], dirs[0] * length)  # warm up
        t0 = time.perf_counter()
        crossings = 0
        for i in range(n):
            path = tracer.trace_geodesic_from_face(int(faces[i]), bary[i], dirs[i] * length)
            crossings += len(path) - 2  # start and end are not crossings
        dt = time.perf_counter() - t0
        rows.append(("potpourri3d %s (baseline)" % getattr(pp3d, "__version__", ""), crossings, dt))
    base = rows[-1][1] / rows[-1][2] if pp3d is not None else None
    print("%-32s %11s %9s %14s %9s" % ("tracer, 160k-triangle torus", "crossings", "seconds", "crossings/s", "ratio"))
    for name, c, dt in rows:
        ratio = "%.2f" % ((c / dt) / base) if base else "-"
        print("%-32s %11d %9.3f %14.3e %9s" % (name, c, dt, c / dt, ratio))
    if base is None:
        print("potpourri3d is not installed here: no baseline (make bench installs it in a venv)")
        return
    # accuracy: both tracers on a 20k-face sphere, largest distance from the great circle's plane
    R = 10.0
    sphere = geopat.make_icosphere(R, 5)
    tr = pp3d.GeodesicTracer(sphere.vertices, sphere.faces)
    worst = [0.0, 0.0]
    for i in range(20):
        f = int(rng.integers(0, sphere.n_faces))
        b = np.array([0.2, 0.3, 0.5])
        p0 = sphere.position(f, b)
        d = np.cross(sphere.face_normals()[f], rng.normal(size=3))
        d /= np.linalg.norm(d)
        pn = np.cross(p0, d)
        pn /= np.linalg.norm(pn)
        ours = geopat.trace_geodesic(sphere, (f, b), d, length=R).points
        theirs = tr.trace_geodesic_from_face(f, b, d * R)
        worst[0] = max(worst[0], np.abs(ours @ pn).max())
        worst[1] = max(worst[1], np.abs(theirs @ pn).max())
    print(
        "sphere R = 10, 20,480 faces, one radian: deviation from the great circle geopat %.6e R, "
        "potpourri3d %.6e R" % (worst[0] / R, worst[1] / R)
    )


if __name__ == "__main__":
    main()
