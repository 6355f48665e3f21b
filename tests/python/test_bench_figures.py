"""`make bench` writes its tables into docs/figures.md between markers (scripts/bench_figures.py):
the section is replaced, not added again, the rest of the file is kept, and an empty run writes
nothing."""

import os
import subprocess
import sys

import pytest
from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bench_figures  # noqa: E402


def test_the_bench_section_is_replaced_and_the_rest_kept():
    doc = "# Measured figures\n\nBy hand: 1.8 s (`time make demo`).\n"
    once = bench_figures.written(doc, "== tracer ==\n6.9 M/s\n", when="2026-12-22", machine="x86_64, 2 cores")
    assert once.startswith(doc.rstrip()) and "6.9 M/s" in once
    assert "## The last `make bench` (2026-12-22, x86_64, 2 cores)" in once
    twice = bench_figures.written(once + "\nAfter: kept.\n", "== tracer ==\n7.1 M/s\n", when="2026-12-23")
    assert "7.1 M/s" in twice and "6.9 M/s" not in twice and twice.count(bench_figures.BEGIN) == 1
    assert twice.endswith("After: kept.\n") and "By hand: 1.8 s" in twice


def test_an_empty_bench_log_writes_nothing(tmp_path):
    log, doc = tmp_path / "bench.txt", tmp_path / "figures.md"
    log.write_text("")
    doc.write_text("# Measured figures\n")
    run = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "bench_figures.py"), str(log), str(doc)])
    assert run.returncode != 0 and doc.read_text() == "# Measured figures\n"


def test_the_docs_figures_hold_at_most_one_bench_section():
    text = open(os.path.join(ROOT, "docs", "figures.md"), encoding="utf-8").read()
    assert text.count(bench_figures.BEGIN) <= 1 and text.count(bench_figures.BEGIN) == text.count(bench_figures.END)


if __name__ == "__main__":
    pytest.main([__file__])
