"""Triangle meshes in and out of FreeCAD's mesh kernel through binary PLY files, with numpy: the
kernel's own reader and writer run in C++, where a Python list of 400k points or facets holds
the GIL for 0.6-1.0 s (the window stalls meanwhile, when the list is made off the main thread).

Only what a triangle mesh needs: little-endian binary, a vertex element with x, y, z among its
scalar properties, a face element of one list property with three corners each."""

import contextlib
import os
import tempfile

import numpy

_TYPES = {
    "char": "i1",
    "int8": "i1",
    "uchar": "u1",
    "uint8": "u1",
    "short": "<i2",
    "int16": "<i2",
    "ushort": "<u2",
    "uint16": "<u2",
    "int": "<i4",
    "int32": "<i4",
    "uint": "<u4",
    "uint32": "<u4",
    "float": "<f4",
    "float32": "<f4",
    "double": "<f8",
    "float64": "<f8",
}


def write(path, V, F):
    """Writes points V (n x 3) as single precision and triangles F (m x 3 indices into V)."""
    V = numpy.asarray(V, dtype="<f4").reshape(-1, 3)
    F = numpy.asarray(F).reshape(-1, 3)
    if len(F) and not (0 <= F.min() and F.max() < len(V)):
        raise ValueError("a triangle's corner is not one of the %d points" % len(V))
    faces = numpy.zeros(len(F), dtype=[("count", "u1"), ("corners", "<i4", 3)])
    faces["count"], faces["corners"] = 3, F
    header = (
        "ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(V), len(F))
    )
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(V.tobytes())
        f.write(faces.tobytes())


def read(path):
    """(V, F): the points (n x 3, float64) and triangles (m x 3, int64) of a binary PLY; a
    ValueError for anything else (ASCII, big-endian, polygons, other elements)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError("%s is not a PLY file" % path)
    elements, body = [], data.index(b"\n", end) + 1
    for line in data[:end].decode("ascii", "replace").splitlines()[1:]:
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format":
            if words[1:] != ["binary_little_endian", "1.0"]:
                raise ValueError("PLY format %s: only binary_little_endian 1.0 is read" % " ".join(words[1:]))
        elif words[0] == "element":
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            elements[-1][2].append(words[1:])
        else:
            raise ValueError("PLY header line %r not understood" % line)
    if [e[0] for e in elements] != ["vertex", "face"]:
        raise ValueError("PLY elements %s: a vertex and a face element are read" % [e[0] for e in elements])
    (_, n, vprops), (_, m, fprops) = elements
    try:
        vertex = numpy.dtype([(p[1], _TYPES[p[0]]) for p in vprops])
        if len(fprops) != 1 or fprops[0][0] != "list":
            raise KeyError(str(fprops))
        face = numpy.dtype([("count", _TYPES[fprops[0][1]]), ("corners", _TYPES[fprops[0][2]], 3)])
    except (KeyError, IndexError, TypeError) as e:
        raise ValueError("PLY properties not read: %s" % e) from None
    if not {"x", "y", "z"} <= set(vertex.names or ()):
        raise ValueError("the PLY vertices have no x, y, z")
    if len(data) < body + n * vertex.itemsize + m * face.itemsize:
        raise ValueError("%s is shorter than its header says" % path)
    points = numpy.frombuffer(data, dtype=vertex, count=n, offset=body)
    facets = numpy.frombuffer(data, dtype=face, count=m, offset=body + n * vertex.itemsize)
    if m and not numpy.all(facets["count"] == 3):
        raise ValueError("the PLY faces are not all triangles")
    V = numpy.stack([points["x"], points["y"], points["z"]], axis=1).astype(float)
    return V, facets["corners"].astype(numpy.int64)


@contextlib.contextmanager
def _temporary_path():
    """The path of a new empty .ply file, removed afterwards."""
    fd, path = tempfile.mkstemp(suffix=".ply", prefix="geopat-")
    os.close(fd)
    try:
        yield path
    finally:
        os.remove(path)


def to_freecad(V, F):
    """A FreeCAD Mesh.Mesh of points V (n x 3) and triangles F (m x 3 indices into V), its facets
    in F's order (single precision, as the kernel keeps): Mesh.Mesh(list) holds the GIL while it
    parses the list (1.0 s for 250k triangles), its PLY reader 0.14 s at 400k (a binary STL,
    whose points it must merge, 0.20 s)."""
    import Mesh

    with _temporary_path() as path:
        write(path, V, F)
        return Mesh.Mesh(path)


def from_freecad(mesh):
    """(V, F) of a FreeCAD Mesh.Mesh, as its Topology gives them (the points through its
    Placement, in double precision; the kernel keeps single precision), read through a PLY
    that its own writer makes: 0.10-0.13 s at 400k triangles against Topology's 0.5-0.65 s."""
    plain = mesh.copy()
    matrix = plain.Placement.toMatrix()
    plain.Placement = type(plain.Placement)()  # (the writer would apply it in single precision)
    with _temporary_path() as path:
        plain.write(path)
        V, F = read(path)
    if len(V) != mesh.CountPoints or len(F) != mesh.CountFacets:
        raise ValueError("the PLY has %d points, %d facets, not the mesh's" % (len(V), len(F)))
    A = numpy.array(matrix.A, dtype=float).reshape(4, 4)
    return V @ A[:3, :3].T + A[:3, 3], F
