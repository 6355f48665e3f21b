#include "geopat/panel/panels.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "geopat/core/error.h"

#include "strips.h"

namespace geopat {

using namespace strip;

Panel makePanel(std::vector<Eigen::Vector3d> centre, std::vector<Eigen::Vector3d> left,
                std::vector<Eigen::Vector3d> right, std::vector<double> s, std::vector<Eigen::Vector3d> fullLeft,
                std::vector<Eigen::Vector3d> fullRight) {
  const size_t n = centre.size();
  if (n < 2) throw InvalidInput("a panel needs at least two rulings (got " + std::to_string(n) + ")");
  if (left.size() != n || right.size() != n)
    throw InvalidInput("a panel's centre, left and right need the same number of rows (got " + std::to_string(n) +
                       ", " + std::to_string(left.size()) + ", " + std::to_string(right.size()) + ")");
  if (fullLeft.size() != fullRight.size() || (!fullLeft.empty() && fullLeft.size() != n))
    throw InvalidInput("a panel's full_left and full_right need one row per centre point (or none)");
  if (!s.empty() && s.size() != n) throw InvalidInput("a panel's s needs one arc length per centre point");
  for (const auto* v : {&centre, &left, &right, &fullLeft, &fullRight})
    for (const Eigen::Vector3d& x : *v)
      if (!x.allFinite()) throw InvalidInput("a panel's points must be finite");
  // the core's range (as a mesh's): lengths and their squares stay finite (found by fuzz_panels:
  // points near 1e308, a development of infinite length)
  for (const auto* v : {&centre, &left, &right, &fullLeft, &fullRight})
    for (const Eigen::Vector3d& x : *v)
      if (x.cwiseAbs().maxCoeff() > 1e50) {
        std::ostringstream msg;
        msg << "a panel's points must lie within 1e50 of the origin (got " << x.transpose()
            << "): rescale them (to millimetres or metres)";
        throw InvalidInput(msg.str());
      }
  for (size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i])) throw InvalidInput("a panel's arc lengths s must be finite");
    if (i > 0 && !(s[i] >= s[i - 1])) {
      std::ostringstream msg;
      msg << "a panel's arc lengths s must not decrease (s[" << i - 1 << "] = " << s[i - 1] << ", s[" << i
          << "] = " << s[i] << "): give them in the order of the centre points";
      throw InvalidInput(msg.str());
    }
  }
  bool wide = false;
  for (size_t i = 0; i < n && !wide; ++i) wide = (left[i] - right[i]).norm() > 0;
  if (!wide) throw InvalidInput("a panel's left and right coincide at every ruling: a panel needs a width");
  Panel p;
  if (s.empty()) {
    s.assign(n, 0.0);
    for (size_t i = 1; i < n; ++i) s[i] = s[i - 1] + (centre[i] - centre[i - 1]).norm();
  }
  p.s = std::move(s);
  p.rulingAngle.resize(n);
  for (size_t i = 0; i < n; ++i) {  // the angle of each ruling to the centreline's chord there
    const Eigen::Vector3d T = centre[std::min(i + 1, n - 1)] - centre[i > 0 ? i - 1 : 0], r = left[i] - right[i];
    const double c = std::abs(T.dot(r)) / std::max(T.norm() * r.norm(), 1e-300);
    p.rulingAngle[i] = std::acos(std::min(1.0, c));
  }
  p.centre = std::move(centre), p.left = std::move(left), p.right = std::move(right);
  p.fullLeft = std::move(fullLeft), p.fullRight = std::move(fullRight);
  return p;
}

}  // namespace geopat
