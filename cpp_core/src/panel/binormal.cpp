#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"

#include "strips.h"

namespace geopat {

using namespace strip;

std::vector<Panel> binormalPanels(const SurfaceMesh& mesh, const MeshCurve& curve, const PanelOptions& o,
                                  std::vector<Eigen::Vector3d>* splitAt) {
  checkOptions(o);
  const Rulings all = rulingsAlong(mesh, curve, o);
  const size_t n = all.C.size();
  const double sinMin = std::sin(o.minRulingAngle);
  std::vector<Panel> out;
  // runs of rulings at least minRulingAngle away from the tangent; the panel is split where a
  // ruling turns closer (near an inflection of the normal curvature the plank would have to
  // reach far along the curve, off the surface)
  size_t i = 0;
  while (i < n) {
    if (std::sin(all.alpha[i]) < sinMin) {
      if (splitAt) splitAt->push_back(all.C[i]);
      ++i;
      continue;
    }
    size_t j = i;
    while (j < n && std::sin(all.alpha[j]) >= sinMin) ++j;
    if (j - i >= 3) {
      Rulings R;
      R.s.assign(all.s.begin() + i, all.s.begin() + j);
      R.C.assign(all.C.begin() + i, all.C.begin() + j);
      R.r.assign(all.r.begin() + i, all.r.begin() + j);
      R.u.assign(all.u.begin() + i, all.u.begin() + j);
      R.alpha.assign(all.alpha.begin() + i, all.alpha.begin() + j);
      std::vector<double> t, gamma;
      straighten(R, t, gamma);
      Panel p;
      p.s = R.s;
      p.rulingAngle = gamma;
      for (size_t k = 0; k < R.C.size(); ++k) {
        const double sa = std::sin(gamma[k]);
        if (sa < sinMin) p.capped.push_back(static_cast<int>(k));
        const double half = 0.5 * o.width / std::max(sa, sinMin);  // d/2 across the straight centreline
        const V3 c = R.C[k] + t[k] * R.r[k];
        p.centreOffset = std::max(p.centreOffset, std::abs(t[k]));
        p.centre.push_back(c);
        p.left.push_back(c + half * R.r[k]);
        p.right.push_back(c - half * R.r[k]);
      }
      fillTwist(p);
      if (o.trimToBoundary)
        for (Panel& q : trimToBoundary(mesh, p)) out.push_back(std::move(q));
      else
        out.push_back(std::move(p));
    } else if (splitAt) {
      for (size_t k = i; k < j; ++k) splitAt->push_back(all.C[k]);  // too short for a panel
    }
    i = j;
  }
  return out;
}

PanelSet binormalPanels(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves, const PanelOptions& options) {
  checkOptions(options);
  PanelSet set;
  for (size_t k = 0; k < curves.size(); ++k)
    for (Panel& p : binormalPanels(mesh, curves[k], options, &set.splits)) {
      p.curve = static_cast<int>(k);
      set.panels.push_back(std::move(p));
    }
  return set;
}

}  // namespace geopat
