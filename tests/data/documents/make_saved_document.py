"""Writes a document of every headless kind of workbench object, as FreeCAD of the release it runs
on saves it: the saved-documents test opens it on every FreeCAD the project supports and checks
that it recomputes to the numbers saved in it. tests/data/documents/saved_by_freecad_1.0.FCStd was
written in the Debian 13 root (FreeCAD 1.0.0) with

    scripts/debian-root.sh trixie bash -c 'GEOPAT_MOD=$PWD/build-trixie/Mod/GeodesicPatterns \\
        python3 tests/data/documents/make_saved_document.py tests/data/documents/saved_by_freecad_1.0.FCStd'
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
MOD = os.environ.get("GEOPAT_MOD", os.path.join(ROOT, "build", "Mod", "GeodesicPatterns"))
sys.path[:0] = ["/usr/lib/freecad-python3/lib", MOD]

import FreeCAD as App  # noqa: E402

from freecad.geodesic_patterns import api  # noqa: E402

doc = App.newDocument("Saved")
roof = api.make_example_roof(doc)
api.make_geodesic(roof, "Face1", uv=(0.3, 0.5), angle=20, length=20000)
api.make_shortest_geodesic(roof, "Face1", uv_a=(0.1, 0.2), uv_b=(0.9, 0.7))
pat = api.make_pattern(roof, "Face1", width=2500, method="parallel transport")
pat.MaxEdgeLength = 600
api.make_web(roof, "Face1", width=5000, families=2).MaxEdgeLength = 800
pan = api.make_panels(pat)
flat = api.make_flat_panels(pan)
api.make_admissibility(pan, "Timber", thickness=24)
api.make_nesting(flat, kerf=5)
doc.recompute()
bad = [o.Label for o in doc.Objects if "Invalid" in o.State or "Error" in o.State]
if bad:
    raise SystemExit("not saved: %s failed" % bad)
doc.saveAs(os.path.abspath(sys.argv[1]))
print("saved %s: %d objects, FreeCAD %s" % (sys.argv[1], len(doc.Objects), ".".join(App.Version()[:3])))
