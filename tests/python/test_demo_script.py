"""`make demo` cannot hide its failure: a stage that raises ends freecadcmd with status 1 and that
stage's own error, printed once (freecadcmd runs a script that raised on import a second time, as
__main__, and used to report only the second run's error)."""

import os
import shutil
import subprocess

import pytest
from conftest import MOD, ROOT


@pytest.mark.skipif(shutil.which("freecadcmd") is None, reason="freecadcmd is not installed")
def test_a_failed_stage_ends_the_demo_with_its_own_error(tmp_path):
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("a file where the demo's output folder should be")
    # the workbench of this build in a user folder of the test's own, where FreeCAD looks for it
    home = tmp_path / "home"
    (home / "Mod").mkdir(parents=True)
    os.symlink(MOD, str(home / "Mod" / "GeodesicPatterns"))
    env = dict(os.environ, GEOPAT_DEMO_OUT=str(blocker / "demo"), FREECAD_USER_HOME=str(home))
    run = subprocess.run(
        ["freecadcmd", os.path.join(ROOT, "scripts", "demo.py")],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    out = run.stdout + run.stderr
    assert run.returncode == 1, out
    assert out.count("demo failed:") == 1, out
    assert "NotADirectoryError" in out, out
    assert "ModuleNotFoundError" not in out, out  # (the build's workbench was found: the stage's error, not an import's)
