"""How a feature links to its base (a face, faces of one object, a whole shape or a Mesh object)
and to points on it: selection names (plain, path or mapped), the linked surface, a start given
as (u, v) or a 3D point, and the (u, v) properties a feature keeps its points in."""

from ..compute.surfaces import MeshSurface, ShellSurface, as_surface
from .base import add_property


def sub_names(sub_name):
    """The sub-element list of a link from a make_* argument: "Face2", ["Face1", "Face2"], or
    None / [] (the whole shape, or a mesh)."""
    if sub_name is None:
        return []
    if isinstance(sub_name, str):
        return [sub_name] if sub_name else []
    return [str(s) for s in sub_name]


def face_name(sub, shape=None):
    """The plain name ("Face3") of a sub-element name as a selection or a link may hand it: plain
    ("Face3"), behind a subobject path ("Body.Pad.Face3"), or, from FreeCAD 1.0 on, a mapped
    (topological) name with or without its plain one (";#7:1;:G0;XTR;:H11a:8,F.Face3"); a mapped
    name alone is looked up in ``shape``. None when it names no face."""
    import re

    last = sub.rsplit(".", 1)[-1] if "." in sub else sub
    if re.fullmatch(r"Face[0-9]+", last):
        return last
    if sub.startswith(";") and shape is not None and hasattr(shape, "getElementName"):
        try:
            plain = shape.getElementName(sub.rsplit(".", 1)[0] if "." in sub else sub)
        except Exception:
            return None
        if isinstance(plain, str) and re.fullmatch(r"Face[0-9]+", plain):
            return plain
    return None


def linked_surface(link):
    """The surface (compute.surfaces) named by a Face link, an App::PropertyLinkSub value
    (object, [sub-elements]): one face, several faces of the object's shape (a shell, joined
    along their shared edges; the first one holds the start parameters), no sub-element for the
    whole shape, or a Mesh object (its triangles as they are)."""
    if not link:
        raise ValueError("no face is linked: set the Face property to a face of a Part object or to a mesh")
    obj, subs = link
    if obj is None:
        raise ValueError("the linked object is missing: relink the Face property")
    subs = [s for s in subs if s]
    if not hasattr(obj, "Shape"):
        mesh = getattr(obj, "Mesh", None)
        if mesh is not None and hasattr(mesh, "Topology"):
            return MeshSurface(mesh, validate=False)  # its core mesh made by its tessellation, off the main thread
        raise ValueError("%s has neither a shape nor a mesh: link a Part, PartDesign or Mesh object" % obj.Label)
    shape = obj.Shape
    if not subs:
        return as_surface(shape)
    faces = []
    for sub in subs:
        name = face_name(sub, shape)
        if name is None:
            raise ValueError("'%s' is not a face: link faces such as Face1 of %s" % (sub, obj.Label))
        try:
            faces.append(shape.getElement(name))
        except Exception:
            raise ValueError("%s has no %s any more: relink the Face property" % (obj.Label, sub))
    if len(faces) == 1:
        return as_surface(faces[0])
    return ShellSurface(faces, shape=shape)


def base_surface(base, sub_name):
    """(surface, link value) for a make_* call's base object and sub-element name(s)."""
    if base is None or not (hasattr(base, "Shape") or hasattr(base, "Mesh")):
        raise ValueError("base must be a Part, PartDesign or Mesh object")
    subs = [] if not hasattr(base, "Shape") else sub_names(sub_name)
    link = (base, subs)
    return linked_surface(link), link


def start_uv(surface, uv, point, what="start", default=True, name="uv"):
    """Start parameters from uv, or from a 3D point on the base; without either the base's own
    (``default``) or a refusal: (u, v) on one face or a mesh, (u, v, k) on face k of a shell
    (k = 0 when uv gives two)."""
    if point is not None and uv is not None:
        raise ValueError("give the %s as uv or as point, not both" % what)
    if point is not None:
        uv = surface.uv_of_point(point)
    if uv is None:
        if not default:
            raise ValueError("give the %s point (uv or point)" % what)
        uv = surface.default_uv()
    uv = tuple(uv)
    faces = len(getattr(surface, "faces", ())) or 1
    if len(uv) not in (2, 3) or (len(uv) == 3 and faces == 1 and uv[2] != 0):
        raise ValueError(
            "%s, the %s, must be (u, v)%s (got %r)"
            % (name, what, " or (u, v, k) on face k of the %d selected faces" % faces if faces > 1 else "", uv)
        )
    k = uv[2] if len(uv) == 3 else 0
    if isinstance(k, bool) or not float(k).is_integer() or not 0 <= k < faces:
        raise ValueError(
            "%s, the %s: face k = %r of the selection does not exist: give a whole number from 0 to %d "
            "(the %d selected faces, in the order given)" % (name, what, k, faces - 1, faces)
        )
    u, v = float(uv[0]), float(uv[1])
    return (u, v) if faces == 1 else (u, v, int(k))


def add_uv_properties(obj, prefix, group, what):
    """StartU, StartV and StartFace (prefix "Start"): parameters of a point of the base."""
    add_property(
        obj,
        "App::PropertyFloat",
        prefix + "U",
        group,
        "Surface parameter u of the %s (on a mesh: mm along its longest extent from its centre)" % what,
    )
    add_property(
        obj,
        "App::PropertyFloat",
        prefix + "V",
        group,
        "Surface parameter v of the %s (on a mesh: mm across its longest extent)" % what,
    )
    add_property(
        obj,
        "App::PropertyInteger",
        prefix + "Face",
        group,
        "Shells of several faces: the face of the selection (0: the first) the %s lies on" % what,
        0,
    )


def base_key(link):
    """The base of a Face link as text ("Roof:Face1+Face2"), or None without one."""
    if not link or link[0] is None:
        return None
    return "%s:%s" % (link[0].Name, "+".join(link[1] or []))


def base_label(link):
    """The base of a Face link as the user reads it: Roof.Face1, Roof.Face1+Face2, Scan (a mesh)."""
    base, subs = link
    if base is None:
        return "-"
    return "%s.%s" % (base.Label, "+".join(subs)) if subs else base.Label


def uv_property(obj, prefix):
    """(u, v, face) of the parameters named by prefix ("Start", "Source", "End")."""
    return (getattr(obj, prefix + "U"), getattr(obj, prefix + "V"), getattr(obj, prefix + "Face", 0))


def set_uv_property(obj, prefix, uv):
    setattr(obj, prefix + "U", float(uv[0]))
    setattr(obj, prefix + "V", float(uv[1]))
    setattr(obj, prefix + "Face", int(uv[2]) if len(uv) > 2 else 0)


def new_face_feature(feature_class, base, sub_name, uv, doc, name, point=None):
    """A new Part::FeaturePython with `feature_class` on the base (face `sub_name` of `base`, a
    list of faces, the whole shape or a mesh), and the source parameters (uv, or a 3D point on
    the base; default: the base's middle)."""
    surface, link = base_surface(base, sub_name)
    uv = start_uv(surface, uv, point, "source")
    obj = (doc or base.Document).addObject("Part::FeaturePython", name)
    feature_class(obj)
    obj.Face = link
    return obj, uv
