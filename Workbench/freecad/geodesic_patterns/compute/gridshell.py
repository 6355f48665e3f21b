"""What a timber gridshell workshop needs from a geodesic web: every lath (a curve of one family,
a level of its field) flat, with the nodes marked where it crosses the laths of the other
families; the lengths between nodes, node IDs and crossing angles. A lath along a geodesic is
bent about its weak axis only and lies flat as a straight strip of its length, the nodes at
their arc lengths along the curve; how far the curve is from a geodesic is measured, as the
bow of its development (the curve rolled out flat by its geodesic turning angles: the lateral
bending the lath would need). Headless: numpy only."""

import math
import os
from dataclasses import dataclass

import numpy as np

from .outlines import nearest_along
from .workshop import new_dxf, refuse_overwrite

FAMILY_LETTERS = "ABC"


@dataclass(frozen=True)
class LathNode:
    """A node on a lath: its ID, where it lies along the lath (mm from the lath's start, on the
    flat lath), its crossing angle (degrees, in [0, 90]) and the lath it crosses there."""

    node: str
    s: float
    angle: float
    crossing: str


@dataclass(frozen=True)
class Lath:
    """A lath: its ID (family letter and level number, a piece number after a dot when the level
    has several), family, level value, its length (the curve's, on the surface), its centreline
    on the surface (N x 3), its bow (mm: the largest distance of its development from the
    chord of its ends) and its nodes in order along it."""

    id: str
    family: int
    level: int
    length: float
    points: object
    bow: float
    nodes: tuple

    @property
    def between_nodes(self):
        """Lengths from the start to the first node, between the nodes, and from the last to the end."""
        s = [0.0] + [n.s for n in self.nodes] + [self.length]
        return [b - a for a, b in zip(s, s[1:])]


@dataclass(frozen=True)
class WebNode:
    """A node of the gridshell: its ID, its point on the surface (x, y, z), its crossing angle
    (degrees) and the two laths that cross there."""

    id: str
    point: tuple
    angle: float
    laths: tuple


@dataclass(frozen=True)
class Gridshell:
    """The laths and nodes of a geodesic web; ``node_gap``: the largest distance of a node from
    the laths it is put on (mm; both lie on the same mesh, so round-off); ``border_nodes``: the
    web's nodes left out because a curve through them is a sliver at the border (under three
    points: no lath)."""

    laths: tuple
    nodes: tuple
    lath_width: float
    node_gap: float = 0.0
    border_nodes: int = 0

    @property
    def total_length(self):
        return sum(lath.length for lath in self.laths)

    @property
    def max_bow(self):
        return max((lath.bow for lath in self.laths), default=0.0)

    def schedule_rows(self):
        """One row a lath: ID, family, length, nodes, the lengths between them, and each node as
        ID@position(angle)."""
        rows = []
        for lath in self.laths:
            rows.append(
                [
                    lath.id,
                    FAMILY_LETTERS[lath.family],
                    "%.1f" % lath.length,
                    "%.1f" % lath.bow,
                    str(len(lath.nodes)),
                    " ".join("%.1f" % d for d in lath.between_nodes),
                    " ".join("%s@%.1f(%.1f)" % (n.node, n.s, n.angle) for n in lath.nodes),
                ]
            )
        return rows

    def node_rows(self):
        """One row a node: ID, x, y, z (mm), crossing angle (degrees), the two laths."""
        return [
            [n.id, "%.1f" % n.point[0], "%.1f" % n.point[1], "%.1f" % n.point[2], "%.2f" % n.angle, " ".join(n.laths)]
            for n in self.nodes
        ]


LATH_HEADER = ["Lath", "Family", "Length mm", "Bow mm", "Nodes", "Between nodes mm", "Nodes at mm (angle deg)"]
NODE_HEADER = ["Node", "x mm", "y mm", "z mm", "Angle deg", "Laths"]


def gridshell(web, lath_width):
    """The laths and nodes of a patterns.WebResult, each lath ``lath_width`` wide (mm)."""
    if not (isinstance(lath_width, (int, float)) and math.isfinite(lath_width) and lath_width > 0):
        raise ValueError("the lath width must be a positive length in mm (got %r)" % (lath_width,))
    core, mesh = web.core, web.mesh
    fields = core.fields
    raw = []  # (id, family, level value, MeshCurve)
    for fam, (levels, values) in enumerate(zip(fields.levels, fields.level_values)):
        for i, (curves, k) in enumerate(zip(levels, values)):
            pieces = [c for c in curves if len(c) >= 3]  # (shorter: slivers at the border, no lath)
            for j, c in enumerate(pieces):
                lid = "%s%02d" % (FAMILY_LETTERS[fam], i + 1) + (".%d" % (j + 1) if len(pieces) > 1 else "")
                raw.append((lid, fam, int(k), c))
    if not raw:
        raise ValueError("the web has no curves to make laths of: check its width and source")
    polylines, bows = [], []
    for _, _, _, c in raw:
        pts = np.asarray(mesh.exact_positions(c.faces, c.barycentric))
        polylines.append((pts, np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])))
        bows.append(bow(development(mesh, c.faces, c.barycentric)))
    # the nodes, on the two laths of their levels (the nearer piece when a level has several)
    nf, nb = core.node_points
    points = np.asarray(mesh.exact_positions(nf, nb)) if len(nf) else np.zeros((0, 3))
    by_level = {}
    for idx, (_, fam, k, _) in enumerate(raw):
        by_level.setdefault((fam, k), []).append(idx)
    found_on, far = {}, 0.0  # per node: ((lath index, s), (lath index, s)); the farthest from its lath
    for n, (node, p) in enumerate(zip(core.nodes, points)):
        ends = []
        for fam, k in ((node.family_a, node.level_a), (node.family_b, node.level_b)):
            best = None
            for idx in by_level.get((fam, k), ()):
                s, d = nearest_along(polylines[idx][0], polylines[idx][1], p)
                if best is None or d < best[2]:
                    best = (idx, s, d)
            if best is None:
                break  # its level there is a sliver at the border: no lath, no node
            ends.append(best)
        if len(ends) < 2:
            continue
        far = max(far, ends[0][2], ends[1][2])
        found_on[n] = (ends[0][:2], ends[1][:2])
    if not found_on and len(points):
        raise ValueError("no node of the web lies on two laths: check the web's width")
    # node IDs in order of the first family's laths, then along them
    order = sorted(found_on, key=lambda n: (found_on[n][0][0], found_on[n][0][1]))
    node_id = {n: "N%03d" % (r + 1) for r, n in enumerate(order)}
    on_lath = [[] for _ in raw]
    nodes = []
    for n in order:
        (ia, sa), (ib, sb) = found_on[n]
        angle = math.degrees(core.nodes[n].angle)
        on_lath[ia].append(LathNode(node_id[n], sa, angle, raw[ib][0]))
        on_lath[ib].append(LathNode(node_id[n], sb, angle, raw[ia][0]))
        nodes.append(WebNode(node_id[n], tuple(float(v) for v in points[n]), angle, (raw[ia][0], raw[ib][0])))
    laths = tuple(
        Lath(
            lid,
            fam,
            k,
            float(polylines[i][1][-1]),
            polylines[i][0],
            bows[i],
            tuple(sorted(on_lath[i], key=lambda q: q.s)),
        )
        for i, (lid, fam, k, _) in enumerate(raw)
    )
    return Gridshell(laths, tuple(nodes), float(lath_width), far, len(points) - len(found_on))


def _signed_angle(n, a, b):
    """The angle from a to b about the unit normal n (both in the plane normal to n)."""
    return math.atan2(float(np.dot(n, np.cross(a, b))), float(np.dot(a, b)))


def development(mesh, faces, bary):
    """The planar development of a curve on the mesh (points by face and barycentric
    coordinates): the mesh unfolded along it into the plane. Its segments keep their lengths; at
    a point where it crosses from one triangle into the next it turns by the difference of the
    angles it makes with their shared edge (0 for a curve straight across the edge, which the
    unfolding keeps straight), inside a triangle by the angle between its segments, and where it
    passes through a vertex (rare for a level curve) by the angle between its segments in the
    plane of the two triangles' mean normal. A geodesic of the mesh develops straight. Returns
    the planar points (N x 2), starting at the origin along +x."""
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    Nf = np.asarray(mesh.face_normals())
    faces, bary = np.asarray(faces), np.asarray(bary)
    P = np.einsum("ij,ijk->ik", bary, V[F[faces]])
    seg = np.diff(P, axis=0)
    lengths = np.linalg.norm(seg, axis=1)
    tol = 1e-9 * max(1.0, float(np.abs(V).max()))

    def holds(f, q):  # the point q lies on triangle f
        A, B, C = V[F[f]]
        n = Nf[f]
        if abs(float(np.dot(q - A, n))) > tol:
            return False
        return all(
            _signed_angle(n, Y - X, q - X) >= -1e-9 or np.linalg.norm(q - X) <= tol for X, Y in ((A, B), (B, C), (C, A))
        )

    def segment_face(k):
        for f in (faces[k], faces[k + 1]):
            if holds(f, P[k]) and holds(f, P[k + 1]):
                return int(f)
        return int(faces[k])

    seg_face = [segment_face(k) for k in range(len(seg))]
    phi = np.zeros(len(seg))
    for i in range(1, len(seg)):
        a, b, fa, fb = seg[i - 1], seg[i], seg_face[i - 1], seg_face[i]
        shared = sorted(set(F[fa]) & set(F[fb]))
        if fa == fb:
            turn = _signed_angle(Nf[fa], a, b)
        elif len(shared) == 2:
            e = V[shared[1]] - V[shared[0]]
            turn = _signed_angle(Nf[fb], e, b) - _signed_angle(Nf[fa], e, a)
        else:  # through a vertex: the angle between the segments, in the mean plane of the two triangles
            n = Nf[fa] + Nf[fb]
            n = n / np.linalg.norm(n)
            turn = _signed_angle(n, a - np.dot(a, n) * n, b - np.dot(b, n) * n)
        phi[i] = phi[i - 1] + turn
    steps = lengths[:, None] * np.column_stack([np.cos(phi), np.sin(phi)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def bow(points):
    """The largest distance (mm) of a planar polyline from the chord of its ends."""
    c = np.asarray(points)
    chord = c[-1] - c[0]
    n = np.linalg.norm(chord)
    if n == 0:
        return float(np.linalg.norm(c - c[0], axis=1).max())
    return float((np.abs(chord[0] * (c[:, 1] - c[0, 1]) - chord[1] * (c[:, 0] - c[0, 0])) / n).max())


def lath_outline(lath, width):
    """The flat lath's outline: a strip of its length and ``width``, from x = 0, centred on y = 0."""
    h = 0.5 * width
    return np.array([(0.0, -h), (lath.length, -h), (lath.length, h), (0.0, h)])


def lath_files(folder):
    """The files the laths' export writes into ``folder``: the DXF and the schedule."""
    return [os.path.join(folder, "laths.dxf"), os.path.join(folder, "laths.csv")]


def write_lath_dxf(path, shell, overwrite=False, text_height=None):
    """The flat laths as DXF, one above the other: each outline (a closed LWPOLYLINE, its length
    by the lath's width) on CUT, its centreline and a line across it at every node on MARK, its ID
    and every node's ID and crossing angle on TEXT. Returns [path]."""
    refuse_overwrite([path], overwrite)
    d = new_dxf()
    msp = d.modelspace()
    h = text_height or 0.4 * shell.lath_width
    y = 0.0
    w = shell.lath_width
    for lath in shell.laths:
        outline = lath_outline(lath, w)
        dy = y + 0.5 * w
        msp.add_lwpolyline([(float(a), float(b) + dy) for a, b in outline], close=True, dxfattribs={"layer": "CUT"})
        msp.add_line((0.0, dy), (lath.length, dy), dxfattribs={"layer": "MARK"})
        for node in lath.nodes:
            msp.add_line((node.s, dy - 0.5 * w), (node.s, dy + 0.5 * w), dxfattribs={"layer": "MARK"})
            msp.add_text(
                "%s %.1f" % (node.node, node.angle),
                dxfattribs={"layer": "TEXT", "height": 0.5 * h, "insert": (node.s + 0.2 * h, dy + 0.5 * w + 0.2 * h)},
            )
        msp.add_text(lath.id, dxfattribs={"layer": "TEXT", "height": h, "insert": (-4.0 * h, y + 0.1 * h)})
        y += w + 3.0 * h
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    d.saveas(path)
    return [path]


def write_lath_schedule(path, shell, overwrite=False):
    """The laths' schedule (LATH_HEADER) and, after an empty line, the nodes' (NODE_HEADER), as
    CSV. Returns [path]."""
    import csv

    refuse_overwrite([path], overwrite)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(LATH_HEADER)
        w.writerows(shell.schedule_rows())
        w.writerow([])
        w.writerow(NODE_HEADER)
        w.writerows(shell.node_rows())
    return [path]
