#!/usr/bin/env bash
# Runs the comparisons against other libraries in a throwaway virtual environment:
# potpourri3d (geometry-central's tracer, heat method and FlipOut shortest paths) for speed, pygeodesic (exact MMP geodesic distance)
# for accuracy. Neither is a dependency of the project; without PyPI they are skipped.
set -u
VENV=${GEOPAT_BENCH_VENV:-/tmp/geopat-bench-venv}
PY=$(command -v python3)
if [ ! -x "$VENV/bin/python" ]; then
  "$PY" -m venv "$VENV" >/dev/null 2>&1 || true
fi
if [ -x "$VENV/bin/python" ] && ! "$VENV/bin/python" -c "import potpourri3d, pygeodesic.geodesic" >/dev/null 2>&1; then
  "$VENV/bin/pip" install -q "potpourri3d==1.4.0" "pygeodesic==0.1.11" >/dev/null 2>&1 || true
  # numpy < 2 last: the module is built with Debian's pybind11 2.10, which predates numpy 2
  "$VENV/bin/pip" install -q "numpy<2" >/dev/null 2>&1 || true
fi
RUN=/usr/bin/python3
[ -x "$VENV/bin/python" ] && RUN="$VENV/bin/python"
"$RUN" bench/compare_potpourri3d.py
echo
"$RUN" bench/compare_heat.py
echo
"$RUN" bench/compare_shortest.py
echo
"$RUN" bench/compare_exact_geodesic.py
