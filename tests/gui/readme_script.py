"""Runs the Python API's example (docs/api.md) inside a real FreeCAD window (under Xvfb: its
export_pages needs the GUI), in a scratch folder with the repository's tests/ beside it, and
writes whether it ran (or its traceback) and what it made to $GEOPAT_GUI_OUT/result.json.
Launched by test_readme_examples.py."""

import json
import os
import time
import traceback

import FreeCAD as App
from PySide import QtCore

OUT = os.environ["GEOPAT_GUI_OUT"]
result = {}


def run():
    try:
        os.chdir(os.environ["GEOPAT_README_DIR"])
        with open(os.environ["GEOPAT_README_CODE"]) as f:
            code = f.read()
        scope = {"__name__": "__readme__"}
        t0 = time.time()
        exec(compile(code, "docs/api.md", "exec"), scope)
        result["seconds"] = time.time() - t0
        result["ok"] = True
        result["invalid"] = [o.Name for d in App.listDocuments().values() for o in d.Objects if "Invalid" in o.State]
        result["files"] = sorted(os.path.relpath(os.path.join(r, f), "out") for r, _d, fs in os.walk("out") for f in fs)
        k = scope.get("k")
        result["curvature"] = [k.MinCurvature, k.MaxCurvature, k.SaddleFraction] if k is not None else None
    except Exception:
        result["error"] = traceback.format_exc()
    with open(os.path.join(OUT, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    os._exit(0)


QtCore.QTimer.singleShot(500, run)
