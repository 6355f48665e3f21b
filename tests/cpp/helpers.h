// Helpers shared by the C++ tests.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "geopat/mesh/surface_mesh.h"

namespace geopat::test {

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Mean of |d - exact| / exact over the vertices whose exact distance is at least `near`.
template <class Exact>
double meanRelativeError(const Eigen::VectorXd& d, int n, double near, Exact exact) {
  double sum = 0;
  int count = 0;
  for (int v = 0; v < n; ++v) {
    const double e = exact(v);
    if (!(e >= near)) continue;
    sum += std::abs(d[v] - e) / e;
    ++count;
  }
  return count ? sum / count : 0.0;
}

}  // namespace geopat::test
