"""Materials and the admissibility of panels (thesis section 5.2; DESIGN.md "Stress").

A plank of width d and thickness h bent onto a developable strip along a curve whose reference
surface has Gaussian curvature K:
  rho = 1 / sqrt(|K|)          radius of Gaussian curvature (rho_min from |K|max along the panel)
  eps = 1/2 (d / 2 rho)^2      strain of the plank's edge fibres
  d_max = 2 rho_min C, C = sqrt(2 sigma_max / E)   the tensile limit of the width (Tab. 2)
  sigma_b = E kappa h / 2      bending stress, kappa the curvature of the plank's centreline
  tau = G h theta              shear stress from the twist rate theta (the centreline's geodesic
                               torsion; it is not bounded by sqrt|K|: a helix on a cylinder twists
                               at sin a cos a / R where K = 0)
The combined check takes the edge fibre's normal stress E eps + sigma_b with the shear by von
Mises: utilisation = max(sqrt((E eps + sigma_b)^2 + 3 tau^2) / sigma_max, tau / tau_max); the
admissible width is the widest plank this allows (at most d_max; zero when the thickness alone fails).
"""

import math
import os
from dataclasses import dataclass, field

import numpy as np

import geopat

from .. import RESOURCES
from .resources import layered_entries, user_file

MATERIALS_FILE = os.path.join(RESOURCES, "materials", "materials.json")


def user_materials_file():
    """Where a user's own materials file is looked for (same format as the bundled one)."""
    return user_file("materials.json")


@dataclass(frozen=True)
class Material:
    """A material of the admissibility check: moduli and admissible stresses in N/mm2, typical
    thicknesses in mm, and where the values come from."""

    name: str
    E: float
    G: float
    sigma_max: float
    tau_max: float
    thicknesses: tuple = ()
    source: str = ""


def load_materials(path=None):
    """The material table: the bundled one, updated by the user's file and by ``path`` when given
    (entries with the same name replace the bundled ones): a dict from name to Material. Each
    entry of a file: E, G, sigma_max, tau_max (N/mm2), thicknesses (mm), source."""
    table = {}
    for p, name, m in layered_entries(MATERIALS_FILE, user_materials_file(), path, "materials", "materials file"):
        missing = [k for k in ("E", "G", "sigma_max", "tau_max") if k not in m]
        if missing:
            raise ValueError("material %r in %r lacks %s" % (name, p, ", ".join(missing)))
        try:
            values = [float(m[k]) for k in ("E", "G", "sigma_max", "tau_max")]
            thicknesses = tuple(float(t) for t in m.get("thicknesses", ()))
        except (TypeError, ValueError):
            raise ValueError("material %r in %r: E, G, sigma_max, tau_max and thicknesses must be numbers" % (name, p))
        if not all(v > 0 and math.isfinite(v) for v in values + list(thicknesses)):
            raise ValueError("material %r in %r: E, G, sigma_max, tau_max and thicknesses must be positive" % (name, p))
        table[name] = Material(name, *values, thicknesses=thicknesses, source=str(m.get("source", "")))
    return table


def material_constant(m):
    """C = sqrt(2 sigma_max / E): the tensile limit is d / 2 rho <= C."""
    return math.sqrt(2.0 * m.sigma_max / m.E)


def strain(d, rho):
    """Edge-fibre strain of a plank of width d bent to a radius of Gaussian curvature rho."""
    return 0.5 * (d / (2.0 * rho)) ** 2


def max_width(rho_min, m):
    """The tensile limit of the width, d_max = 2 rho_min C."""
    return 2.0 * rho_min * material_constant(m)


def panel_geometry(panel, mesh):
    """Along a panel (a geopat.Panel, model units): |K| of the reference surface at its centre
    points, the curvature kappa of its centreline and its twist rate theta (the turning rate of
    the strip's normal about the centreline), as numpy arrays."""
    C = panel.centre
    # the whole rulings (a border cut may leave a ruling a point, which has no direction)
    L, R = (panel.full_left, panel.full_right) if panel.trimmed else (panel.left, panel.right)
    if panel.trimmed:
        # the stations a border cut put in between two rulings lie in their planar quad: their
        # differences over a sliver of a quad would be noise, not curvature or twist
        s = np.asarray(panel.s)
        gaps = np.diff(s)
        least = 0.3 * float(np.median(gaps[gaps > 0])) if np.any(gaps > 0) else 0.0
        keep = [0]
        for i in range(1, len(s)):
            if s[i] - s[keep[-1]] >= least or i == len(s) - 1:
                keep.append(i)
        if len(keep) > 2 and s[keep[-1]] - s[keep[-2]] < least:
            del keep[-2]
        C, L, R = np.asarray(C)[keep], np.asarray(L)[keep], np.asarray(R)[keep]
    faces, bary = [], []
    for q in C:
        f, b = mesh.closest_point(q)
        faces.append(f)
        bary.append(b)
    K = np.abs(geopat.gaussian_curvature_at(mesh, np.asarray(faces, dtype=np.int32), np.asarray(bary)))
    n = len(C)
    idx = np.arange(n)
    nxt, prv = np.minimum(idx + 1, n - 1), np.maximum(idx - 1, 0)
    ds = np.linalg.norm(C[nxt] - C[prv], axis=1)
    T = (C[nxt] - C[prv]) / ds[:, None]
    r = L - R
    N = np.cross(T, r)
    N /= np.linalg.norm(N, axis=1)[:, None]
    dT = T[nxt] - T[prv]
    dN = N[nxt] - N[prv]
    span = np.linalg.norm(C[nxt] - C[prv], axis=1)
    kappa = np.abs(np.einsum("ij,ij->i", dT, N)) / np.maximum(span, 1e-300)
    U = np.cross(N, T)
    theta = np.abs(np.einsum("ij,ij->i", dN, U)) / np.maximum(span, 1e-300)
    # the one-sided ends repeat their neighbours
    if n >= 3:
        kappa[0], kappa[-1] = kappa[1], kappa[-2]
        theta[0], theta[-1] = theta[1], theta[-2]
    return K, kappa, theta


@dataclass(frozen=True)
class PanelCheck:
    """The admissibility of one panel (N/mm2, mm, 1/mm2): the largest |K| along it and its radius
    of Gaussian curvature, the edge strain, the tensile limit of the width d_max and the widest
    plank the combined check allows d_allow, the centreline's largest curvature and twist rate,
    the stresses, the utilisation and the verdict."""

    K_max: float
    rho_min: float
    strain: float
    d_max: float
    d_allow: float
    kappa_max: float
    theta_max: float
    sigma_t: float
    sigma_b: float
    tau: float
    utilisation: float
    admissible: bool
    id: str = ""
    width: float = 0.0


def admissibility(K, kappa, theta, width, thickness, m, panel_id=""):
    """The check of one panel (|K|, kappa, theta along it; width d and thickness h in mm, the
    Material m): a PanelCheck (admissible when width, tensile, bending and shear are all within
    the limits)."""
    k_max = float(np.max(K)) if len(K) else 0.0
    rho_min = 1.0 / math.sqrt(k_max) if k_max > 0 else math.inf
    eps = strain(width, rho_min) if math.isfinite(rho_min) else 0.0
    d_max = max_width(rho_min, m)
    sigma_t = m.E * eps
    kappa_max, theta_max = float(np.max(kappa, initial=0.0)), float(np.max(theta, initial=0.0))
    sigma_b = m.E * kappa_max * thickness / 2.0
    tau = m.G * thickness * theta_max
    combined = math.sqrt((sigma_t + sigma_b) ** 2 + 3.0 * tau**2) / m.sigma_max
    util = max(combined, tau / m.tau_max)
    # the widest plank the combined check allows: the edge stress left for E eps after bending and shear
    room = math.sqrt(max(0.0, m.sigma_max**2 - 3.0 * tau**2)) - sigma_b
    if tau > m.tau_max or room <= 0:
        d_allow = 0.0  # no width passes: the thickness (bending, shear) fails on its own
    else:
        d_allow = min(d_max, 2.0 * rho_min * math.sqrt(2.0 * room / m.E)) if math.isfinite(rho_min) else math.inf
    return PanelCheck(
        K_max=k_max,
        rho_min=rho_min,
        strain=eps,
        d_max=d_max,
        d_allow=d_allow,
        kappa_max=kappa_max,
        theta_max=theta_max,
        sigma_t=sigma_t,
        sigma_b=sigma_b,
        tau=tau,
        utilisation=util,
        admissible=util <= 1.0 and width <= d_max,
        id=panel_id,
        width=float(width),
    )


@dataclass(frozen=True)
class AdmissibilityResult:
    """The PanelCheck of every panel, and the whole design's figures."""

    rows: tuple  # PanelCheck per panel
    material: str
    thickness: float
    failing: tuple = field(init=False)

    def __post_init__(self):
        object.__setattr__(self, "failing", tuple(r.id for r in self.rows if not r.admissible))

    @property
    def admissible(self):
        return not self.failing

    @property
    def max_utilisation(self):
        return max((r.utilisation for r in self.rows), default=0.0)

    @property
    def admissible_width(self):
        return min((r.d_allow for r in self.rows), default=math.inf)

    def table(self):
        """The thesis' Tab. 2 and the stresses, as rows of strings (header first)."""
        head = [
            "Panel",
            "Material",
            "Width mm",
            "|K|max 1/m2",
            "rho_min m",
            "d_max mm",
            "Admissible",
            "Admissible width mm",
            "Strain per mille",
            "sigma_t N/mm2",
            "sigma_b N/mm2",
            "tau N/mm2",
            "Utilisation",
        ]
        out = [head]
        for r in self.rows:
            out.append(
                [
                    r.id,
                    self.material,
                    "%.1f" % r.width,
                    "%.4g" % (r.K_max * 1e6),
                    "%.2f" % (r.rho_min / 1000.0),
                    "%.1f" % r.d_max,
                    "yes" if r.admissible else "no",
                    "%.1f" % r.d_allow,
                    "%.4g" % (1000.0 * r.strain),
                    "%.2f" % r.sigma_t,
                    "%.2f" % r.sigma_b,
                    "%.3f" % r.tau,
                    "%.3f" % r.utilisation,
                ]
            )
        return out


def check_panels(panels_result, mesh, material_name, thickness=None, materials=None):
    """The admissibility of every panel of an api/panels PanelsResult on ``mesh``."""
    materials = materials or load_materials()
    if material_name not in materials:
        raise ValueError("unknown material %r: use one of %s" % (material_name, ", ".join(sorted(materials))))
    m = materials[material_name]
    h = float(thickness or (m.thicknesses or (10.0,))[0])
    if not h > 0:
        raise ValueError("the plank thickness must be positive (got %r)" % (thickness,))
    rows = []
    for pid, p, f in zip(panels_result.ids, panels_result.panels, panels_result.flats):
        K, kappa, theta = panel_geometry(p, mesh)
        rows.append(admissibility(K, kappa, theta, float(f.max_width), h, m, pid))
    return AdmissibilityResult(tuple(rows), material_name, h)
