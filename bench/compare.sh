#!/usr/bin/env bash
# Runs bench/compare_potpourri3d.py in a throwaway virtual environment that has potpourri3d
# (geometry-central's tracer). potpourri3d is not a dependency of the project; without PyPI
# the comparison is skipped and only geopat's figures are printed.
set -u
VENV=${GEOPAT_BENCH_VENV:-/tmp/geopat-bench-venv}
PY=$(command -v python3)
if [ ! -x "$VENV/bin/python" ]; then
  "$PY" -m venv "$VENV" >/dev/null 2>&1 || true
fi
if [ -x "$VENV/bin/python" ] && ! "$VENV/bin/python" -c "import potpourri3d" >/dev/null 2>&1; then
  # numpy < 2: the module is built with Debian's pybind11 2.10, which predates numpy 2.
  "$VENV/bin/pip" install -q "potpourri3d==1.4.0" "numpy<2" >/dev/null 2>&1 || true
fi
if [ -x "$VENV/bin/python" ] && "$VENV/bin/python" -c "import potpourri3d" >/dev/null 2>&1; then
  exec "$VENV/bin/python" bench/compare_potpourri3d.py
fi
exec /usr/bin/python3 bench/compare_potpourri3d.py
