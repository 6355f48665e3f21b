// The mesh of a face that fills its parameter rectangle: an arc-length and curvature adapted grid.
#include "occ_parts.h"

#include <Geom_Surface.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
RawMesh gridMesh(const Handle(Geom_Surface) & S, double u0, double u1, double v0, double v1, const EdgeSizing& e,
                 const TessellationOptions& opt) {
  const int np = 97;
  std::vector<double> us(np), vs(np);
  for (int i = 0; i < np; ++i) {
    us[i] = u0 + (u1 - u0) * i / (np - 1);
    vs[i] = v0 + (v1 - v0) * i / (np - 1);
  }
  std::vector<Eigen::Vector3d> probe(np * np);
  std::vector<double> ku(np * np, 0.0), kv(np * np, 0.0);  // normal curvature along u and v
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) {
      gp_Pnt p;
      gp_Vec su, sv, suu, svv, suv;
      S->D2(us[i], vs[j], p, su, sv, suu, svv, suv);
      probe[j * np + i] = toEigen(p);
      const gp_Vec n = su.Crossed(sv);
      const double nn = n.Magnitude();
      if (nn > 0) {
        if (su.SquareMagnitude() > 0) ku[j * np + i] = std::abs(suu.Dot(n) / nn) / su.SquareMagnitude();
        if (sv.SquareMagnitude() > 0) kv[j * np + i] = std::abs(svv.Dot(n) / nn) / sv.SquareMagnitude();
      }
    }
  // cumulative number of cells needed along u (the worst row of each interval) and along v:
  // by the local edge length, and by the turning of the probe polyline (a feature sharper than
  // the probes, whose curvature the samples miss, still turns the chords around it)
  auto turning = [&](int a, int b, int c) {
    const Eigen::Vector3d d0 = probe[b] - probe[a], d1 = probe[c] - probe[b];
    return d0.norm() > 0 && d1.norm() > 0 ? std::atan2(d0.cross(d1).norm(), d0.dot(d1)) : 0.0;
  };
  const double theta = e.maxTurningAngle > 0 ? e.maxTurningAngle : 1.0;
  std::vector<double> cu(np, 0.0), cv(np, 0.0);
  for (int i = 1; i < np; ++i) {
    double need = 0;
    for (int j = 0; j < np; ++j) {
      const int r = j * np;
      const double ds = (probe[r + i] - probe[r + i - 1]).norm();
      const double k = std::max(ku[r + i], ku[r + i - 1]);
      const double turn = 0.5 * ((i >= 2 ? turning(r + i - 2, r + i - 1, r + i) : 0.0) +
                                 (i + 1 < np ? turning(r + i - 1, r + i, r + i + 1) : 0.0));
      need = std::max({need, ds / e.at(k), turn / theta});
    }
    cu[i] = cu[i - 1] + need;
  }
  for (int j = 1; j < np; ++j) {
    double need = 0;
    for (int i = 0; i < np; ++i) {
      const double ds = (probe[j * np + i] - probe[(j - 1) * np + i]).norm();
      const double k = std::max(kv[j * np + i], kv[(j - 1) * np + i]);
      const double turn = 0.5 * ((j >= 2 ? turning((j - 2) * np + i, (j - 1) * np + i, j * np + i) : 0.0) +
                                 (j + 1 < np ? turning((j - 1) * np + i, j * np + i, (j + 1) * np + i) : 0.0));
      need = std::max({need, ds / e.at(k), turn / theta});
    }
    cv[j] = cv[j - 1] + need;
  }
  const double nuD = std::max(2.0, std::ceil(cu.back() - 1e-9)), nvD = std::max(2.0, std::ceil(cv.back() - 1e-9));
  if (!((nuD + 1) * (nvD + 1) <= opt.maxVertices)) {
    std::ostringstream s;
    s << "meshing this face would make about " << fmt((nuD + 1) * (nvD + 1))
      << " vertices, more than max_vertices = " << opt.maxVertices << ": raise max_edge_length (now "
      << fmt(e.maxLength) << ") or deflection, or raise max_vertices";
    throw InvalidInput(s.str());
  }
  const int nu = static_cast<int>(nuD), nvv = static_cast<int>(nvD);
  const std::vector<double> ug = equalArcLength(us, cu, nu), vg = equalArcLength(vs, cv, nvv);
  RawMesh m;
  m.UV.reserve((nu + 1) * (nvv + 1));
  for (int j = 0; j <= nvv; ++j)
    for (int i = 0; i <= nu; ++i) {
      m.UV.emplace_back(ug[i], vg[j]);
      m.weldable.push_back(i == 0 || i == nu || j == 0 || j == nvv);
    }
  auto id = [&](int i, int j) { return j * (nu + 1) + i; };
  auto P = [&](int k) { return surfacePoint(S, m.UV[k]); };
  for (int j = 0; j < nvv; ++j) {
    checkCancelled();
    for (int i = 0; i < nu; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((P(a) - P(c)).squaredNorm() <= (P(b) - P(d)).squaredNorm()) {
        m.T.emplace_back(a, b, c);
        m.T.emplace_back(a, c, d);
      } else {
        m.T.emplace_back(a, b, d);
        m.T.emplace_back(b, c, d);
      }
    }
  }
  return m;
}

}  // namespace geopat::occ_parts
