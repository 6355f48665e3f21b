"""The type stubs of geopat (bindings/geopat.pyi, shipped beside the module) are current: what
scripts/make_stubs.py writes from the built module; and the core's example in docs/api.md runs
as printed and passes mypy against them (a wrong call in it does not)."""

import os
import re
import subprocess
import sys

import pytest
from conftest import MOD, ROOT

STUBS = os.path.join(ROOT, "bindings", "geopat.pyi")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import make_stubs  # noqa: E402


def core_example():
    """The python block after "The core alone" in docs/api.md."""
    text = open(os.path.join(ROOT, "docs", "api.md"), encoding="utf-8").read()
    return re.search(r"```python\n(.*?)```", text[text.index("The core alone") :], re.S).group(1)


def outline(text):
    """Each def and class of a stub file with its parameters' names: what every pybind11 version
    writes alike (their annotations differ in form)."""
    names = []
    for line in text.splitlines():
        m = re.match(r"(\s*)(?:def (\w+)\((.*)\)|class (\w+))", line)
        if m:
            params = [p.split(":")[0].split("=")[0].strip() for p in make_stubs._split_top(m.group(3) or "")]
            names.append((len(m.group(1)), m.group(2) or m.group(4), tuple(params)))
    return names


def _pybind11_2_style():
    import geopat

    return "numpy.ndarray[numpy.float64" in (geopat.SurfaceMesh.__init__.__doc__ or "")


def test_the_stubs_are_current():
    import geopat

    written = make_stubs.stubs(geopat)
    committed = open(STUBS, encoding="utf-8").read()
    assert outline(written) == outline(committed), "run `make stubs`: bindings/geopat.pyi is not the module's"
    if not _pybind11_2_style():
        pytest.skip(
            "pybind11 3 writes other annotations: names and parameters compared (written with Debian 12's pybind11)"
        )
    assert written == committed, "run `make stubs`: bindings/geopat.pyi is not what scripts/make_stubs.py writes"


def test_the_stubs_are_shipped_beside_the_module():
    assert open(os.path.join(MOD, "geopat.pyi"), encoding="utf-8").read() == open(STUBS, encoding="utf-8").read()


def test_the_stubs_name_every_public_name_of_the_module():
    import geopat

    top = {name for depth, name, _p in outline(open(STUBS, encoding="utf-8").read()) if depth == 0}
    constants = set(re.findall(r"^(\w+): ", open(STUBS, encoding="utf-8").read(), re.M))
    public = {n for n in dir(geopat) if not n.startswith("_")}
    assert public == (top | constants) - {"__version__"}


def test_the_core_example_runs_as_printed():
    scope = {"__name__": "__api_core__"}
    exec(compile(core_example(), "docs/api.md (the core alone)", "exec"), scope)
    assert scope["t"].stop == "length" or str(scope["t"].stop).endswith("length")
    assert abs(scope["flat"].length_error) < 1e-9 and scope["td"].panels


def _mypy(tmp_path, code):
    pytest.importorskip("mypy")
    (tmp_path / "example.py").write_text(code)
    env = dict(os.environ, MYPYPATH=MOD)
    return subprocess.run(
        [sys.executable, "-m", "mypy", "--no-error-summary", "--follow-imports=silent"]
        + ["--cache-dir", str(tmp_path / "cache"), str(tmp_path / "example.py")],
        capture_output=True,
        text=True,
        env=env,
        cwd=str(tmp_path),
    )


def test_mypy_accepts_the_core_example_against_the_stubs(tmp_path):
    done = _mypy(tmp_path, core_example())
    assert done.returncode == 0, done.stdout + done.stderr


def test_mypy_refuses_a_wrong_call_against_the_stubs(tmp_path):
    done = _mypy(tmp_path, "import geopat\n\nm = geopat.make_icosphere(1.0, 2)\nm.trace(3)\ngeopat.unroll_panel(m)\n")
    assert done.returncode == 1
    assert '"SurfaceMesh" has no attribute "trace"' in done.stdout
    assert 'Argument 1 to "unroll_panel" has incompatible type "SurfaceMesh"; expected "Panel"' in done.stdout
