"""Shortest geodesics against geometry-central (potpourri3d's EdgeFlipGeodesicSolver, FlipOut) in
the same run, on unit icospheres of 82k to 1.3M triangles, with the length of each against the
exact great-circle arc.

Run by `make bench` with a throwaway virtual environment's Python that has potpourri3d installed;
potpourri3d is not a dependency of the project. Both get the same mesh and the same two vertices,
about 2 radians apart (not antipodal: there every great circle is shortest). Each time is the
building (the mesh from the arrays and the solver) and one path, each timed, the best of two runs.
"""

import time

import numpy as np
from baseline import best_of, geopat, pp3d


def polyline_length(P):
    return float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())


def main():
    print(
        "%-14s %9s %-24s %9s %9s %12s %9s"
        % ("shortest path", "triangles", "solver", "build_s", "path_s", "length/arc-1", "ratio")
    )
    for level in (6, 7, 8):
        sphere = geopat.make_icosphere(1.0, level)
        V, F = sphere.vertices, sphere.faces
        a = int(np.argmax(V @ np.array([0.3, 0.2, 0.93])))
        target = np.array([np.sin(2.0), 0.0, np.cos(2.0)])
        b = int(np.argmax(V @ target))
        arc = float(np.arccos(np.clip(V[a] @ V[b], -1, 1)))
        rows = []
        if pp3d is not None:

            def theirs():
                t0 = time.perf_counter()
                solver = pp3d.EdgeFlipGeodesicSolver(V, F)
                t1 = time.perf_counter()
                path = solver.find_geodesic_path(v_start=a, v_end=b)
                return t1 - t0, time.perf_counter() - t1, polyline_length(path)

            _, (tb, tp, length) = best_of(2, theirs)
            rows.append(("potpourri3d %s" % getattr(pp3d, "__version__", ""), tb, tp, length))

        def ours():
            t0 = time.perf_counter()
            mesh = geopat.SurfaceMesh(V, F)  # from the arrays, as potpourri3d gets them
            solver = geopat.ShortestPathSolver(mesh)
            t1 = time.perf_counter()
            path = solver.solve(V[a], V[b])
            return t1 - t0, time.perf_counter() - t1, path.length

        _, (tb, tp, length) = best_of(2, ours)
        rows.append(("geopat", tb, tp, length))
        base = rows[0][1] + rows[0][2]
        for name, tb, tp, length in rows:
            print(
                "%-14s %9d %-24s %9.3f %9.3f %12.3e %9.2f"
                % ("icosphere-%d" % level, len(F), name, tb, tp, length / arc - 1, (tb + tp) / base)
            )
    print(
        "ratio: (build + path) over the first row's, same run. length/arc - 1: against the exact great-circle arc\n"
        "between the two vertices (both paths are polyhedral geodesics on the inscribed mesh, a little shorter)."
    )


if __name__ == "__main__":
    main()
