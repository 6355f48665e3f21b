"""The Python API's example (docs/api.md) runs as printed, in FreeCAD's GUI under Xvfb since it
exports the drawings' pages, and the figures its comments quote are the ones it gets. (The
README's short taste is run by tests/python/test_readme.py.)"""

import os
import re

import pytest
from gui_runner import HERE, OUT, ROOT, gui_environment, run_in_freecad


def api_example():
    """The first python block of docs/api.md."""
    text = open(os.path.join(ROOT, "docs", "api.md"), encoding="utf-8").read()
    return re.search(r"```python\n(.*?)```", text, re.S).group(1)


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    work = tmp_path_factory.mktemp("readme")
    os.symlink(os.path.join(ROOT, "tests"), work / "tests")
    code = work / "example.py"
    code.write_text(api_example())
    env = gui_environment(os.path.join(OUT, "readme"))
    env.update(GEOPAT_README_DIR=str(work), GEOPAT_README_CODE=str(code))
    return run_in_freecad(os.path.join(HERE, "readme_script.py"), env, timeout=900)


def test_the_api_example_runs_as_printed(ran):
    assert ran.get("ok"), ran.get("error")
    assert ran["invalid"] == []
    # what it writes: the DXF, the schedule, the sheets, the workshop's folder, the laths
    for f in ("panels.dxf", "schedule.csv", "laths/laths.dxf", "laths/laths.csv", "shop/panels.dxf"):
        assert f in ran["files"], ran["files"]
    assert any(f.startswith("sheets/") and f.endswith(".pdf") for f in ran["files"])


def test_the_curvature_figures_the_example_quotes(ran):
    lo, hi, saddle = ran["curvature"]
    assert "%.2g" % lo == "-0.00057" and "%.2g" % hi == "0.0027" and round(100 * saddle) == 58
