"""How each stage's cost grows with the mesh, on the example roof (40 m x 30 m, W = 1.5 m) at three
tessellations up to about a million triangles (`make bench`, "scaling" table).

Each size runs in a process of its own (this script calls itself with --size), the chain as a
user runs it: tessellation, 200 straightest geodesics of 20 m, the heat method (factorisation
and one distance), one shortest path corner to corner, a pattern by parallel transport, by
evolution, by piecewise evolution, by the level-set method (10 Gauss-Newton iterations: the
cost of an iteration is what grows; its number does not, see the level-set table) and by the
segmented level set (the geodesic vector field to its default stop, from its coarse start, its
segmentation, and 10 iterations of each patch's level set), binormal
panels trimmed to the border, their developments, nesting and the shop drawings. For each stage:
the wall time, and how far the process's peak memory rose during it (the high-water mark,
ru_maxrss: a stage that needs less than an earlier one shows 0). The growth exponent is the
slope of log(time) over log(triangles) between the smallest and the largest size.

Usage: python3 bench/scaling.py [edge lengths in mm, default 400 130 50]
"""

import json
import math
import os
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MOD = os.environ.get("GEOPAT_MOD", os.path.join(ROOT, "build", "Mod", "GeodesicPatterns"))
FREECAD_LIB = "/usr/lib/freecad-python3/lib"
WIDTH = 1500.0


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def one_size(edge):
    sys.path[:0] = [MOD, FREECAD_LIB]
    import FreeCAD as App  # noqa: F401
    import numpy as np

    import geopat
    from freecad.geodesic_patterns import api
    from freecad.geodesic_patterns.compute.surfaces import as_surface

    rows = []

    def recomputed(obj):  # obj alone (a document recompute would take every object still touched)
        def run():
            obj.recompute()
            obj.purgeTouched()

        return run

    def stage(name, fn):
        before = peak_mb()
        t0 = time.perf_counter()
        out = fn()
        rows.append((name, time.perf_counter() - t0, peak_mb() - before))
        return out

    doc = App.newDocument("Scaling")
    roof = api.make_example_roof(doc)
    doc.recompute()
    face = roof.Shape.Face1
    mesh = stage("tessellation", lambda: as_surface(face).tessellate(edge, 0.0))
    triangles = mesh.n_faces
    rng = np.random.default_rng(1)
    n = 200
    faces = rng.integers(0, triangles, n)
    bary = np.full((n, 3), 1.0 / 3)
    dirs = np.cross(mesh.face_normals()[faces], rng.normal(size=(n, 3)))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    stage("200 geodesics of 20 m", lambda: geopat.trace_geodesics(mesh, faces, bary, dirs, length=20000.0))
    V = mesh.vertices
    a, b = int(np.argmin(V.sum(axis=1))), int(np.argmax(V.sum(axis=1)))

    stage("heat method (factor + 1 solve)", lambda: geopat.HeatDistanceSolver(mesh).from_vertices([a]))
    stage("shortest path corner to corner", lambda: geopat.ShortestPathSolver(mesh).solve(V[a], V[b]))
    pats = {}
    for method in ("parallel transport", "evolution", "piecewise evolution", "level set", "segmented level set"):
        p = api.make_pattern(roof, "Face1", width=WIDTH, method=method, name="P_" + method.replace(" ", "_"))
        p.MaxEdgeLength = edge
        if method in ("level set", "segmented level set"):
            p.MaxIterations = 10
        label = (
            "pattern: "
            + method
            + {"level set": " (10 its)", "segmented level set": " (10 its a patch)"}.get(method, "")
        )
        stage(label, recomputed(p))
        if "Invalid" in p.State or "Error" in p.State:
            raise RuntimeError("%s failed at %g mm" % (label, edge))
        pats[method] = p
    pan = api.make_panels(pats["parallel transport"])
    pan.TrimToBoundary = True
    stage("binormal panels, trimmed", recomputed(pan))
    flat = api.make_flat_panels(pan)
    stage("developments (unrolling)", recomputed(flat))
    nest = api.make_nesting(flat)
    stage("nesting", recomputed(nest))

    def drawings():
        api.make_shop_drawings(flat, project="Scaling", nesting=nest)
        doc.recompute()

    stage("shop drawings", drawings)
    for o in (pan, flat, nest):
        if "Invalid" in o.State or "Error" in o.State:
            raise RuntimeError("%s failed at %g mm" % (o.Label, edge))
    return {"edge": edge, "triangles": triangles, "planks": pan.Panels, "rows": rows, "peak_mb": peak_mb()}


def main(edges):
    results = []
    for edge in edges:
        env = dict(os.environ, PYTHONPATH=os.pathsep.join([MOD, FREECAD_LIB]))
        out = subprocess.run(
            [sys.executable, os.path.abspath(__file__), "--size", str(edge)],
            capture_output=True,
            text=True,
            env=env,
            cwd=ROOT,
        )
        line = [ln for ln in out.stdout.splitlines() if ln.startswith("{")]
        if out.returncode != 0 or not line:
            print("edge %g mm: failed\n%s" % (edge, out.stderr[-2000:]))
            return 1
        results.append(json.loads(line[-1]))
    print(
        "scaling on the example roof, W = 1.5 m: seconds (peak memory rise, MB) at "
        + ", ".join("%g mm (%d triangles, %d planks)" % (r["edge"], r["triangles"], r["planks"]) for r in results)
    )
    head = "%-46s" % "stage" + "".join("%22s" % ("%d tri" % r["triangles"]) for r in results) + "%10s" % "exponent"
    print(head)
    n0, n1 = results[0]["triangles"], results[-1]["triangles"]
    for i, (name, _t, _m) in enumerate(results[0]["rows"]):
        cells = "".join("%14.3f (%5.0f)" % (r["rows"][i][1], r["rows"][i][2]) for r in results)
        t0, t1 = results[0]["rows"][i][1], results[-1]["rows"][i][1]
        k = math.log(max(t1, 1e-6) / max(t0, 1e-6)) / math.log(n1 / n0)
        print("%-46s%s%10.2f" % (name, cells, k))
    print("process peak memory: " + ", ".join("%.0f MB" % r["peak_mb"] for r in results))
    print(
        "exponent: log(t_largest / t_smallest) / log(n_largest / n_smallest); about 1 is linear, 1.1 n log n.\n"
        "nesting and drawings depend on the planks, not on the triangles (the same planks at every size)."
    )
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--size":
        print(json.dumps(one_size(float(sys.argv[2]))))
        sys.exit(0)
    sys.exit(main([float(x) for x in sys.argv[1:]] or [400.0, 130.0, 50.0]))
