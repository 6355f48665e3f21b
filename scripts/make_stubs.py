"""Writes the type stubs of the compiled module geopat (geopat.pyi) from the module itself: every
function, class, property, enum and constant with its signature and docstring, as pybind11 wrote
them, so that IDEs, mypy and readers of help() see the core's API without the binary.

    python3 scripts/make_stubs.py build/Mod/GeodesicPatterns [OUT.pyi]

Without OUT it prints the stubs. The annotations are pybind11's, put in the form every pybind11
version agrees on: an array of any shape or dtype is ``numpy.ndarray`` (2.x writes
``numpy.ndarray[numpy.float64[m, 3]]``, 3.x ``typing.Annotated[numpy.typing.NDArray[...], ...]``),
typing's containers are the builtins' (``list[...]``), and the module's own names are bare.
Defaults are written as ``...``, as stubs do. tests/python/test_stubs.py checks that
bindings/geopat.pyi is what this writes, and that mypy accepts the API's example against it."""

import inspect
import re
import sys

HEADER = '''"""Type stubs of the compiled core module geopat, written by scripts/make_stubs.py from the module
(do not edit: run `make stubs`)."""

from typing import Any, Callable, ClassVar, Iterator, Optional, Union, overload

import numpy
'''


def _matching(text, start):
    """The index just past the bracket that closes the one at text[start]."""
    depth = 0
    for i in range(start, len(text)):
        if text[i] == "[":
            depth += 1
        elif text[i] == "]":
            depth -= 1
            if depth == 0:
                return i + 1
    raise ValueError("unbalanced brackets in %r" % text)


def _arrays(text):
    """Every array annotation as numpy.ndarray."""
    for head in ("typing.Annotated[numpy.typing.NDArray", "Annotated[numpy.typing.NDArray", "numpy.ndarray["):
        while True:
            i = text.find(head)
            if i < 0:
                break
            if head.startswith("numpy.ndarray"):
                end = _matching(text, i + len("numpy.ndarray"))
            else:
                end = _matching(text, text.index("[", i))
            text = text[:i] + "numpy.ndarray" + text[end:]
    return text


def annotation(text):
    """pybind11's annotation in the stubs' form."""
    text = _arrays(text.strip())
    text = re.sub(r"\b(?:typing\.|collections\.abc\.)", "", text)
    for old, new in (("List[", "list["), ("Tuple[", "tuple["), ("Dict[", "dict["), ("Set[", "set[")):
        text = text.replace(old, new)
    text = re.sub(r"\bgeopat\.", "", text)
    text = re.sub(r"numpy\.typing\.NDArray\b", "numpy.ndarray", text)
    return text


def _split_top(text, sep=","):
    """text split at the separators outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, None, ""
    for ch in text:
        if quote:
            cur += ch
            if ch == quote:
                quote = None
            continue
        if ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append(cur)
            cur = ""
            continue
        cur += ch
    if cur.strip():
        parts.append(cur)
    return [p.strip() for p in parts]


SIGNATURE = re.compile(r"^(?:\d+\. )?(\w+)\((.*)\)(?: -> (.+))?$")


def signatures(doc, name):
    """[(parameters, return annotation)] of every overload a pybind11 docstring lists, and the
    docstring's own text (what follows the signatures)."""
    lines = (doc or "").splitlines()
    found, text = [], []
    for line in lines:
        m = SIGNATURE.match(line.strip())
        if m and m.group(1) == name:
            params = []
            for p in _split_top(m.group(2)):
                pname, _, rest = p.partition(":")
                ann, has_default, _default = rest.partition("=")
                params.append("%s: %s%s" % (pname.strip(), annotation(ann), " = ..." if has_default else ""))
            found.append((params, annotation(m.group(3) or "None")))
        elif line.strip() != "Overloaded function.":
            text.append(line)
    body = "\n".join(text).strip()
    return found, body


def _docstring(text, indent):
    if not text:
        return ""
    text = text.replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
    pad = " " * indent
    inner = "\n".join((pad + line) if line else "" for line in text.splitlines())
    return '%s"""\n%s\n%s"""\n' % (pad, inner, pad)


def _function(name, obj, indent, method=False, static=False):
    sigs, body = signatures(obj.__doc__, name)
    if not sigs:
        raise ValueError("no signature in the docstring of %s" % name)
    pad = " " * indent
    out = ""
    for params, ret in sigs:
        if method and not static and params and params[0].startswith("self"):
            params = ["self"] + params[1:]
        deco = ""
        if len(sigs) > 1:
            deco += pad + "@overload\n"
        if static:
            deco += pad + "@staticmethod\n"
        out += "%s%sdef %s(%s) -> %s:\n" % (deco, pad, name, ", ".join(params), ret)
        out += _docstring(body, indent + 4) if body else ""
        out += "%s    ...\n" % pad
    return out


def _property(name, prop, indent):
    pad = " " * indent
    fget_doc = getattr(prop.fget, "__doc__", "") or ""
    m = re.search(r"\) -> (.+)$", fget_doc.splitlines()[0] if fget_doc else "")
    ret = annotation(m.group(1)) if m else "Any"
    doc = prop.__doc__ if prop.__doc__ and prop.__doc__ != fget_doc else ""
    out = "%s@property\n%sdef %s(self) -> %s:\n" % (pad, pad, name, ret)
    out += _docstring(doc.strip(), indent + 4) if doc else ""
    return out + "%s    ...\n" % pad


def _is_enum(cls):
    return hasattr(cls, "__members__") and isinstance(getattr(cls, "__members__"), dict)


def _class(name, cls):
    if issubclass(cls, BaseException):
        base = cls.__mro__[1].__name__
        return "class %s(%s):\n%s    ...\n" % (name, base, _docstring((cls.__doc__ or "").strip(), 4))
    out = "class %s:\n" % name
    own_doc = cls.__doc__ if cls.__doc__ and not cls.__doc__.startswith(name + "(") else ""
    out += _docstring(own_doc.strip(), 4) if _is_enum(cls) is False and own_doc else ""
    if _is_enum(cls):
        members = list(cls.__members__)
        text = (cls.__doc__ or "").split("\n\nMembers:")[0].strip()
        out += _docstring(text, 4) if text else ""
        for m in members:
            out += "    %s: ClassVar[%s]\n" % (m, name)
        out += "    __members__: ClassVar[dict[str, %s]]\n" % name
        out += "    def __init__(self, value: int) -> None: ...\n"
        out += "    def __int__(self) -> int: ...\n"
        out += "    def __index__(self) -> int: ...\n"
        out += "    def __eq__(self, other: object) -> bool: ...\n"
        out += "    def __hash__(self) -> int: ...\n"
        out += "    @property\n    def name(self) -> str: ...\n"
        out += "    @property\n    def value(self) -> int: ...\n"
        return out
    members = []
    for attr, value in cls.__dict__.items():
        if attr.startswith("__") and attr not in ("__init__", "__iter__", "__len__", "__getitem__"):
            continue
        if attr.startswith("_") and not attr.startswith("__"):
            continue
        members.append((attr, value))
    body = ""
    for attr, value in sorted(members, key=lambda kv: (kv[0] != "__init__", kv[0])):
        if isinstance(value, property):
            body += _property(attr, value, 4)
        elif isinstance(value, staticmethod):
            body += _function(attr, value.__func__, 4, method=True, static=True)
        elif callable(value):
            if attr.startswith("__") and not signatures(value.__doc__, attr)[0]:
                continue  # (a result class: no constructor of its own; pybind11 refuses one)
            static = type(value).__name__ == "builtin_function_or_method"
            body += _function(attr, value, 4, method=True, static=static)
    return out + (body or "    ...\n")


def stubs(module):
    out = HEADER + "\n__version__: str\n"
    names = sorted(n for n in dir(module) if not n.startswith("_"))
    constants = [n for n in names if isinstance(getattr(module, n), (int, float, str))]
    for n in constants:
        out += "%s: %s\n" % (n, type(getattr(module, n)).__name__)
    classes = [n for n in names if inspect.isclass(getattr(module, n))]
    for n in classes:
        out += "\n\n" + _class(n, getattr(module, n))
    functions = [n for n in names if n not in classes and n not in constants and callable(getattr(module, n))]
    for n in functions:
        out += "\n\n" + _function(n, getattr(module, n), 0)
    return out


def main(argv):
    sys.path.insert(0, argv[1])
    import geopat

    text = stubs(geopat)
    if len(argv) > 2:
        with open(argv[2], "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main(sys.argv)
