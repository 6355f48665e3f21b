"""Heat-method distance against geometry-central (potpourri3d's MeshHeatMethodDistanceSolver) in
the same run, on icospheres of 20k to 1.3M triangles, with the accuracy of each against the exact
great-circle distance.

Run by `make bench` with a throwaway virtual environment's Python that has potpourri3d installed;
potpourri3d is not a dependency of the project. Both get the same mesh and the same source vertex;
each time is its factorisation plus one distance solve, the best of two runs.
"""

import numpy as np
from baseline import best_of, geopat, pp3d


def main():
    print(
        "%-14s %9s %-26s %9s %11s %9s" % ("heat method", "triangles", "solver", "seconds", "mean error", "time ratio")
    )
    for level in (5, 6, 7, 8):
        m = geopat.make_icosphere(1.0, level)
        V, F = m.vertices, m.faces
        exact = np.arccos(np.clip(V @ V[0], -1.0, 1.0))

        def error(d):
            return "%.3f %%" % (100 * np.mean(np.abs(d - exact)) / np.pi)

        rows = []
        if pp3d is not None:
            t, d = best_of(2, lambda: pp3d.MeshHeatMethodDistanceSolver(V, F).compute_distance(0))
            rows.append(("potpourri3d 1.4.0", t, error(d)))
        for refinements in (0, 1):
            if m.n_faces * 4**refinements > 4_000_000:
                continue
            t, d = best_of(2, lambda: geopat.HeatDistanceSolver(m, refinements=refinements).from_vertices([0]))
            rows.append(("geopat, %d refinement%s" % (refinements, "" if refinements == 1 else "s"), t, error(d)))
        base = rows[0][1]
        for name, t, err in rows:
            print("%-14s %9d %-26s %9.3f %11s %9.2f" % ("icosphere-%d" % level, m.n_faces, name, t, err, t / base))
    if pp3d is None:
        print("potpourri3d is not installed here: no baseline (make bench installs it in a venv)")
    print("ratio: against the first row of the same mesh, same run; error: mean |d - exact| / (pi R)")


if __name__ == "__main__":
    main()
