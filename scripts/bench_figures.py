"""Writes what `make bench` printed into docs/figures.md, between its markers, dated and with the
command, so that the benchmark tables in the docs are the last run's and not copied by hand:

    python3 scripts/bench_figures.py BENCH_LOG docs/figures.md

`make bench` runs it on its own output (out/bench/bench.txt). The rest of figures.md, the
measurements made by tests and by hand with their own commands, is left as it is."""

import datetime
import os
import platform
import sys

BEGIN = "<!-- make bench: begin (written by scripts/bench_figures.py; do not edit) -->"
END = "<!-- make bench: end -->"


def section(log, when=None, machine=None):
    """The markdown of one bench run: a dated heading, the command, and the tables as printed."""
    when = when or datetime.date.today().isoformat()
    machine = machine or "%s, %d cores" % (platform.machine(), os.cpu_count() or 1)
    text = log.replace("```", "'''").rstrip()
    return "%s\n\n## The last `make bench` (%s, %s)\n\n```\n%s\n```\n\n%s" % (BEGIN, when, machine, text, END)


def written(doc, log, when=None, machine=None):
    """doc with its bench section replaced by (or, the first time, added as) this run's."""
    new = section(log, when, machine)
    if BEGIN in doc and END in doc:
        head, rest = doc.split(BEGIN, 1)
        return head + new + rest.split(END, 1)[1]
    return doc.rstrip() + "\n\n" + new + "\n"


def main(argv):
    log_path, doc_path = argv[1], argv[2]
    log = open(log_path, encoding="utf-8").read()
    if not log.strip():
        raise SystemExit("bench_figures: %s is empty: nothing written" % log_path)
    doc = open(doc_path, encoding="utf-8").read()
    with open(doc_path, "w", encoding="utf-8") as f:
        f.write(written(doc, log))
    print("bench_figures: the tables of %s written into %s" % (log_path, doc_path))


if __name__ == "__main__":
    main(sys.argv)
