"""What the comparison scripts share: the built module, potpourri3d when the benchmark's virtual
environment has it (None otherwise), and best-of-n timing."""

import os
import sys
import time

sys.path.insert(0, os.environ.get("GEOPAT_MOD", "build/Mod/GeodesicPatterns"))
import geopat  # noqa: E402,F401  (re-exported)

try:
    import potpourri3d as pp3d
except ImportError:  # pragma: no cover - depends on the benchmark environment
    pp3d = None


def best_of(n, f):
    """The least wall time of n calls of f, and the last call's result."""
    best, out = float("inf"), None
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out
