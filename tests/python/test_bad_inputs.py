"""The bad-input corpus (bad_inputs.py) through every entry point of `geopat`: each call raises the
exception it must, with a message that names the parameter (and its value where it matters); none
crashes, hangs or returns a doubtful answer. Run bad_inputs.py itself to run each case in a process
of its own."""

import faulthandler

import pytest
from bad_inputs import CASES, check, context


@pytest.fixture(scope="module")
def namespace(tmp_path_factory):
    return context(str(tmp_path_factory.mktemp("bad")))


def test_the_corpus_covers_every_entry_point_with_over_200_cases():
    import geopat

    assert len(CASES) >= 200
    code = "\n".join(c.code for c in CASES)
    public = [n for n, o in vars(geopat).items() if callable(o) and not n.startswith("_") and not isinstance(o, type)]
    public += [
        "SurfaceMesh(",
        "from_file",
        "from_brep",
        "HeatDistanceSolver(",
        "ShortestPathSolver(",
        "Panel(",
        "MeshCurve(",
    ]
    missing = [n for n in public if n not in code]
    assert not missing, "entry points without a bad-input case: %s" % missing


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_is_refused_naming_the_parameter(case, namespace):
    faulthandler.dump_traceback_later(120, exit=True)  # a hang fails the run with a traceback
    try:
        assert check(case, namespace) is None, check(case, namespace)
    finally:
        faulthandler.cancel_dump_traceback_later()
