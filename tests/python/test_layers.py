"""The Python package keeps its floors: compute/ (headless: Part, Mesh, geopat) below features/
(document objects) below gui/ (view providers, commands, task panels), and api.py a façade on
top that nothing in the package imports. No import circles, no importlib. Read from the source
with ast, so the test needs nothing imported."""

import ast
import os

from conftest import MOD

PACKAGE = os.path.join(MOD, "freecad", "geodesic_patterns")
NAME = "freecad.geodesic_patterns"
# modules kept at their old paths for saved documents and scripts: each is the module it names
SHIMS = {
    "panels": "compute.panels",
    "fabrication": "compute.fabrication",
    "export": "compute.export",
    "examples": "compute.examples",
    "drawings": "features.drawings",
    "compute.export": "compute.workshop",  # (the three modules it was split into, merged)
}
# the one way down-to-up: FreeCAD restoring a GUI document saved by 0.1.0 asks features.<module>
# for its view providers, which legacy hands over from gui.view_providers
COMPAT_EDGE = ("legacy", "gui.view_providers")


def modules():
    out = {}
    for root, _dirs, files in os.walk(PACKAGE):
        for f in files:
            if f.endswith(".py"):
                path = os.path.join(root, f)
                rel = os.path.relpath(path, PACKAGE)[:-3].replace(os.sep, ".")
                name = rel[: -len(".__init__")] if rel.endswith(".__init__") else ("" if rel == "__init__" else rel)
                out[name] = path
    return out


def imports_of(name, path):
    """(imported module relative to the package or an outside module name, line) for every import."""
    tree = ast.parse(open(path).read())
    package = name.split(".")[:-1] if not path.endswith("__init__.py") else name.split(".")
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                found.append((a.name, node.lineno))
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                base = node.module or ""
                if base.startswith(NAME):
                    base = base[len(NAME) + 1 :]
                    found += [((base + "." + a.name).strip(".") if not base else base, node.lineno) for a in node.names]
                else:
                    found.append((base, node.lineno))
                continue
            parts = [p for p in package if p]
            if node.level > 1:
                parts = parts[: len(parts) - (node.level - 1)]
            base = ".".join(parts + ([node.module] if node.module else []))
            for a in node.names:
                candidate = (base + "." + a.name).strip(".")
                found.append((candidate if candidate in modules() else base, node.lineno))
    return found


def floor(name):
    if name.startswith("compute"):
        return 0
    if name.startswith("features"):
        return 1
    if name.startswith("gui") or name == "init_gui":
        return 2
    if name == "api":
        return 3
    return None  # the package's __init__ and the shims


def test_each_floor_imports_only_the_floors_below():
    mods = modules()
    bad = []
    for name, path in mods.items():
        f = floor(name)
        for target, line in imports_of(name, path):
            if target in ("FreeCADGui", "PySide", "PySide2") or target.startswith("PySide"):
                if f is not None and f < 2:
                    bad.append("%s:%d imports %s (the GUI) below the gui floor" % (name, line, target))
                continue
            if target == "importlib" or target.startswith("importlib."):
                bad.append("%s:%d uses importlib" % (name, line))
            if target not in mods:
                continue
            t = floor(SHIMS.get(target, target))
            if (name, target) == COMPAT_EDGE:
                continue
            if target == "api":
                bad.append("%s:%d imports api, the façade" % (name, line))
            elif f is not None and t is not None and t > f:
                bad.append("%s:%d imports %s from a floor above" % (name, line, target))
            elif name.startswith(("compute", "features", "gui")) and target in SHIMS:
                bad.append("%s:%d imports the old path %s (use %s)" % (name, line, target, SHIMS[target]))
    assert not bad, "\n".join(bad)


def test_no_import_circles():
    mods = modules()
    graph = {n: set() for n in mods}
    for name, path in mods.items():
        for target, _line in imports_of(name, path):
            if target in mods and target != name and (name, target) != COMPAT_EDGE:
                graph[name].add(SHIMS.get(target, target))
    seen, stack, cycles = set(), [], []

    def visit(n):
        if n in stack:
            cycles.append(stack[stack.index(n) :] + [n])
            return
        if n in seen:
            return
        seen.add(n)
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            visit(m)
        stack.pop()

    for n in sorted(graph):
        visit(n)
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles)


def test_the_floors_test_can_fail():
    """The checks see imports inside functions and resolve relative imports (so a circle hidden
    in a function, as features -> api -> features was, would be found)."""
    found = imports_of("features.geodesic", os.path.join(PACKAGE, "features", "geodesic.py"))
    assert any(t == "compute.geodesics" for t, _ in found)
    found = imports_of("legacy", os.path.join(PACKAGE, "legacy.py"))
    assert any(t == "gui.view_providers" for t, _ in found)  # the compat edge, inside a function


def test_the_version_is_written_once():
    """package.xml holds it; the core module and the package read it from there."""
    import re

    import freecad.geodesic_patterns as package
    import geopat

    with open(os.path.join(MOD, "package.xml")) as f:
        version = re.search(r"<version>([0-9.]+)</version>", f.read()).group(1)
    assert geopat.__version__ == version
    assert package.__version__ == version


# properties whose presence is asked of an object already known (a document saved before the
# property existed), not to decide what the object is
OPTIONAL_PROPERTIES = {"Coverage", "MaxCurvature"}


def identity_by_property_name(path):
    """(line, property) of every hasattr(x, "Name") with a capitalised name: FreeCAD property
    names are capitalised; asking for one is asking what an object is."""
    found = []
    for node in ast.walk(ast.parse(open(path).read())):
        if (
            isinstance(node, ast.Call)
            and getattr(node.func, "id", None) == "hasattr"
            and len(node.args) == 2
            and isinstance(node.args[1], ast.Constant)
            and isinstance(node.args[1].value, str)
            and node.args[1].value[:1].isupper()
            and node.args[1].value not in OPTIONAL_PROPERTIES
        ):
            found.append((node.lineno, node.args[1].value))
    return found


# FreeCAD's own objects asked for their kernel attributes (a base is a Part or a Mesh object)
KERNEL_ATTRIBUTES = {"Shape", "Mesh", "Topology", "CountFacets", "Faces", "Label", "ViewObject", "Face"}


def test_objects_are_recognised_by_their_proxy_s_type_only():
    found = {}
    for name, path in modules().items():
        hits = [(n, p) for n, p in identity_by_property_name(path) if p not in KERNEL_ATTRIBUTES]
        if hits:
            found[name] = hits
    assert found == {}, "recognise workbench objects with features.kinds (their proxy's TYPE): %s" % found


def test_the_identity_test_can_fail(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text('def f(o):\n    return hasattr(o, "SpacingCV")\n')
    assert identity_by_property_name(str(bad)) == [(2, "SpacingCV")]


def test_every_proxy_s_type_is_a_kind():
    import re

    from freecad.geodesic_patterns.features import kinds

    types = set()
    for _name, path in modules().items():
        types |= set(re.findall(r"^\s+TYPE = kinds\.(\w+)$", open(path).read(), re.M))
    assert {getattr(kinds, t) for t in types} == set(kinds.NAMES)


# the C++ core's floors: an area includes its own headers and those of the areas below it only.
# OpenCASCADE's side (occ: tessellation, a face's exact surface, BREP input) sits on mesh/,
# beside the geodesics; mesh/ never includes occ/ (ExactSurface and MeshCurve are mesh/'s).
CPP_FLOORS = {
    "core": {"core"},
    "mesh": {"core", "mesh"},
    "occ": {"core", "mesh", "occ"},
    "geodesic": {"core", "mesh", "geodesic"},
    "pattern": {"core", "mesh", "geodesic", "pattern"},
    "panel": {"core", "mesh", "geodesic", "pattern", "panel"},
}


def cpp_includes(root):
    """{area: {(included area, file, line)}} of the core's headers and sources under root."""
    import re

    found = {}
    for top in ("include/geopat", "src"):
        for area in sorted(os.listdir(os.path.join(root, top))):
            folder = os.path.join(root, top, area)
            for dirpath, _dirs, files in os.walk(folder):
                for f in files:
                    path = os.path.join(dirpath, f)
                    for n, line in enumerate(open(path, encoding="utf-8"), 1):
                        m = re.match(r'\s*#\s*include\s+["<]geopat/(\w+)/', line)
                        if m:
                            found.setdefault(area, set()).add((m.group(1), os.path.relpath(path, root), n))
    return found


def test_the_cpp_floors_include_one_way():
    from conftest import ROOT

    found = cpp_includes(os.path.join(ROOT, "cpp_core"))
    assert set(found) <= set(CPP_FLOORS), set(found) - set(CPP_FLOORS)
    wrong = sorted(
        (f, n, area, inc) for area, incs in found.items() for inc, f, n in incs if inc not in CPP_FLOORS[area]
    )
    assert wrong == [], "includes against the floors (file, line, area, included area): %s" % wrong
    assert any(inc == "mesh" for inc, _f, _n in found["occ"])  # (the test reads what it should)


def test_the_cpp_floors_test_can_fail(tmp_path):
    (tmp_path / "include" / "geopat" / "mesh").mkdir(parents=True)
    (tmp_path / "src").mkdir()
    (tmp_path / "include" / "geopat" / "mesh" / "bad.h").write_text('#include "geopat/occ/tessellate.h"\n')
    found = cpp_includes(str(tmp_path))
    assert found == {"mesh": {("occ", "include/geopat/mesh/bad.h", 1)}}


def test_only_the_old_paths_and_the_gui_s_start_import_legacy():
    importers = sorted(
        name for name, path in modules().items() if any(t == "legacy" for t, _l in imports_of(name, path))
    )
    assert importers == sorted(["init_gui"] + list(SHIMS)), importers


def test_the_old_paths_are_the_modules_that_replaced_them():
    import importlib

    from freecad.geodesic_patterns.compute import nesting, outlines, workshop

    for old, new in SHIMS.items():
        module = importlib.import_module("freecad.geodesic_patterns." + old)
        if old.endswith("export"):
            assert module.flat_outline is outlines.flat_outline and module.nest is nesting.nest
            assert module.write_dxf is workshop.write_dxf and module._row_extents is outlines.row_extents
        else:
            assert module is importlib.import_module("freecad.geodesic_patterns." + new)


def test_results_are_read_one_link_away():
    """Each feature hands on its own result (FlatPanels what it laid out): nothing reaches two links
    upstream for a proxy's result."""
    import re

    found = {
        name: re.findall(r"\w+(?:\.Source){2,}\.Proxy\.\w+", open(path).read()) for name, path in modules().items()
    }
    assert {n: f for n, f in found.items() if f} == {}


def test_the_api_s_make_functions_are_the_creators():
    """One place validates, adds the object and sets its proxy and view provider: api.make_*; no
    create_* forwards to them."""
    found = {
        name: [n.name for n in ast.parse(open(path).read()).body if isinstance(n, ast.FunctionDef)]
        for name, path in modules().items()
    }
    forwards = {n: [f for f in fs if f.startswith("create_")] for n, fs in found.items()}
    assert {n: fs for n, fs in forwards.items() if fs} == {}
    assert sum(f.startswith("make_") for f in found["api"]) >= 12
