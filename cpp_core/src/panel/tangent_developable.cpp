#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"

#include "strips.h"

namespace geopat {

using namespace strip;

std::vector<Panel> tangentDevelopablePanels(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves,
                                            const PanelOptions& o) {
  checkOptions(o);
  if (curves.size() < 2)
    throw InvalidInput("the tangent-developable method needs a pattern of at least two curves (traced at W/2)");
  std::vector<std::vector<V3>> pts(curves.size());
  for (size_t k = 0; k < curves.size(); ++k) pts[k] = curvePoints(mesh, curves[k], o);
  const double sinMin = std::sin(o.minRulingAngle);
  std::vector<Panel> out;
  for (size_t k = 0; k < curves.size(); k += 2) {
    const size_t firstPanel = out.size();
    const Rulings R = rulingsAlong(mesh, curves[k], o);
    const size_t n = R.C.size(), mid = n / 2;
    // which neighbour is on the left (u side), which on the right
    const std::vector<V3>* leftN = nullptr;
    const std::vector<V3>* rightN = nullptr;
    for (int j : {static_cast<int>(k) - 1, static_cast<int>(k) + 1}) {
      if (j < 0 || j >= static_cast<int>(curves.size())) continue;
      const auto cp = closestOnLine(R.C[mid], R.u[mid], pts[j], -1e300, 1e300);
      (cp.first > 0 ? leftN : rightN) = &pts[j];
    }
    const double reach = 4 * (o.width > 0 ? o.width : 1.0) / sinMin;  // farthest trim looked for
    // Algorithm 5, step 2: rulings within minRulingAngle of the tangent are dropped; the strip is
    // split there, so that every piece stays a strip of planar quads
    Panel p;
    auto flush = [&]() {
      if (p.centre.size() >= 2) {
        fillTwist(p);
        if (o.trimToBoundary)
          for (Panel& q : trimToBoundary(mesh, p)) out.push_back(std::move(q));
        else
          out.push_back(std::move(p));
      }
      p = Panel();
    };
    for (size_t i = 0; i < n; ++i) {
      if (std::sin(R.alpha[i]) < sinMin) {
        flush();
        continue;
      }
      double tl =
          leftN ? closestOnLine(R.C[i], R.r[i], *leftN, 0, reach).first : std::numeric_limits<double>::quiet_NaN();
      double tr =
          rightN ? -closestOnLine(R.C[i], -R.r[i], *rightN, 0, reach).first : std::numeric_limits<double>::quiet_NaN();
      if (std::isnan(tl)) tl = std::isnan(tr) ? 0.25 * o.width / std::sin(R.alpha[i]) : -tr;  // a border panel: mirror
      if (std::isnan(tr)) tr = -tl;
      p.s.push_back(R.s[i]);
      p.centre.push_back(R.C[i]);
      p.rulingAngle.push_back(R.alpha[i]);
      p.left.push_back(R.C[i] + tl * R.r[i]);
      p.right.push_back(R.C[i] + tr * R.r[i]);
    }
    flush();
    for (size_t i = firstPanel; i < out.size(); ++i) out[i].curve = static_cast<int>(k);
  }
  return out;
}

}  // namespace geopat
