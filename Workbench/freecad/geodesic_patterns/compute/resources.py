"""The workbench's JSON tables (materials, stock boards): the bundled file, then the user's own
in FreeCAD's user data folder, then a file given by the user, each later one's entries replacing
the earlier ones of the same name."""

import json
import os


def user_file(name):
    """Where a user's own table ``name`` (e.g. "materials.json") is looked for."""
    try:
        import FreeCAD as App

        return os.path.join(App.getUserAppDataDir(), "GeodesicPatterns", name)
    except Exception:
        return os.path.join(os.path.expanduser("~"), ".GeodesicPatterns", name)


def layered_entries(bundled, user, given, key, what):
    """(file, name, entry) of every entry under ``key`` of the files that exist, in order
    (``given`` must exist); ``what`` names the table in messages ("materials file")."""
    for p in (bundled, user, given):
        if not p or not os.path.exists(p):
            if p == given and given:
                raise ValueError("%s %r does not exist" % (what, given))
            continue
        with open(p) as f:
            try:
                data = json.load(f)
            except ValueError as e:
                raise ValueError("%s %r is not valid JSON: %s" % (what, p, e))
        table = data.get(key) if isinstance(data, dict) else None
        if not isinstance(table, dict):
            found = "no %r table" % key if table is None else "a %r that is a %s" % (key, type(table).__name__)
            raise ValueError(
                '%s %r has %s: write it as {"%s": {"a name": {...}, ...}}, an entry per name' % (what, p, found, key)
            )
        for name, entry in table.items():
            yield p, name, entry
