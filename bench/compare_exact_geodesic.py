"""Shortest paths and heat distances against exact polyhedral geodesic distances.

The exact distances come from pygeodesic (Kirsanov's implementation of the exact algorithm of
Mitchell, Mount and Papadimitriou), installed by `make bench` in a throwaway virtual environment;
it is not a dependency of the project. Prints the relative errors of geopat's shortest paths and
heat-method distances on cutty.off and on a sphere.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.environ.get("GEOPAT_MOD", "build/Mod/GeodesicPatterns"))
import geopat  # noqa: E402

try:
    import pygeodesic.geodesic as pgd
except ImportError:  # pragma: no cover - depends on the benchmark environment
    pgd = None


def report(name, mesh, sources, rng):
    V = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    F = np.ascontiguousarray(mesh.faces, dtype=np.int32)
    exact_solver = pgd.PyGeodesicAlgorithmExact(V, F)
    paths = geopat.ShortestPathSolver(mesh)
    heat = geopat.HeatDistanceSolver(mesh)
    sp_err, heat_err = [], []
    for s in sources:
        exact, _ = exact_solver.geodesicDistances(np.array([int(s)]), None)
        h = heat.from_vertices([int(s)])
        targets = rng.choice(mesh.n_vertices, 60, replace=False)
        for t in targets:
            if exact[t] < 3 * mesh.mean_edge_length():
                continue
            r = paths.solve(tuple(V[s]), tuple(V[t]))
            sp_err.append(abs(r.length - exact[t]) / exact[t])
            heat_err.append(abs(h[t] - exact[t]) / exact[t])
    sp_err, heat_err = np.array(sp_err), np.array(heat_err)
    print(
        "%-22s %7d %9.2e %9.2e %9.2e %9.2e"
        % (name, len(sp_err), sp_err.mean(), sp_err.max(), heat_err.mean(), heat_err.max())
    )


def main():
    if pgd is None:
        print("pygeodesic is not installed here: no exact reference (make bench installs it in a venv)")
        return
    rng = np.random.default_rng(3)
    print(
        "%-22s %7s %9s %9s %9s %9s" % ("mesh (vs exact MMP)", "pairs", "path mean", "path max", "heat mean", "heat max")
    )
    cutty = geopat.SurfaceMesh.from_file(os.path.join(os.path.dirname(__file__), "..", "tests", "data", "cutty.off"))
    report("cutty.off (1,272 v)", cutty, rng.choice(cutty.n_vertices, 5, replace=False), rng)
    sphere = geopat.make_icosphere(10.0, 5)
    report("icosphere (20,480 f)", sphere, rng.choice(sphere.n_vertices, 3, replace=False), rng)
    print("relative errors of geopat's shortest paths and heat distances (defaults: t = h^2, one refinement)")


if __name__ == "__main__":
    main()
