#include "geopat/pattern/border_rows.h"

#include <algorithm>
#include <cmath>

#include "geopat/core/error.h"
#include "geopat/pattern/parallel_transport.h"

#include "evolution_steps.h"

namespace geopat {
namespace {

using V3 = Eigen::Vector3d;
using namespace evolution;

// The next rows beyond `outer` (away from `inner`), or none: the offset geodesics a width out from
// the middle of each stretch of stations whose perpendicular reaches that far on the surface.
std::vector<MeshCurve> rowsBeyond(const SurfaceMesh& mesh, const MeshCurve& outer, const MeshCurve& inner,
                                  double width) {
  std::vector<MeshCurve> out;
  const std::vector<Station> st = stations(mesh, outer, 0.25 * width);
  if (st.empty()) return out;
  // the outer side: away from the neighbouring curve, seen from the middle station
  const std::vector<V3> Q = positions(mesh, inner);
  const Station& m0 = st[st.size() / 2];
  const V3 x = mesh.position(m0.p), u = V3(mesh.faceNormals().row(m0.p.face)).cross(m0.T);
  const int side = pointToPolyline(x + 0.01 * width * u, Q) < pointToPolyline(x - 0.01 * width * u, Q) ? -1 : 1;
  const Targets t = targetsAtDistance(mesh, st, side, width);
  const double maxLength = std::min(longestCurve(mesh, width), 1.5 * mesh.boundingBoxDiagonal());
  std::vector<char> covered(st.size(), 0);
  for (size_t k = 0; k < st.size();) {
    if (!t.reached[k] || covered[k]) {
      ++k;
      continue;
    }
    size_t j = k;
    while (j + 1 < st.size() && t.reached[j + 1] && !covered[j + 1]) ++j;
    const Station& mid = st[(k + j) / 2];
    const V3 perp = side * V3(mesh.faceNormals().row(mid.p.face)).cross(mid.T);
    MeshCurve c = offsetGeodesic(mesh, mid.p, mid.T, perp, width, 0.0, 1, maxLength);
    const std::vector<V3> C = positions(mesh, c);
    if (C.size() >= 2) {
      for (size_t i = 0; i < st.size(); ++i)
        if (t.reached[i] && pointToPolyline(t.points[i], C) < 0.25 * width) covered[i] = 1;
      out.push_back(std::move(c));
    }
    for (size_t i = k; i <= j; ++i) covered[i] = 1;
    k = j + 1;
  }
  return out;
}

}  // namespace

BorderRows borderRows(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves, double width, int maxRows) {
  requirePositive(width, "width", ": the spacing W of the rows, in the mesh's units");
  requireCount(maxRows, 0, 64, "max_rows", " to each side");
  BorderRows b;
  if (curves.size() < 2) return b;
  for (int side = 0; side < 2; ++side) {
    std::vector<MeshCurve>& rows = side ? b.after : b.before;
    MeshCurve outer = side ? curves.back() : curves.front(), inner = side ? curves[curves.size() - 2] : curves[1];
    for (int r = 0; r < maxRows; ++r) {
      std::vector<MeshCurve> next = rowsBeyond(mesh, outer, inner, width);
      if (next.empty()) break;
      // the longest one goes on outwards (the others stay as rows of their own)
      size_t longest = 0;
      for (size_t i = 1; i < next.size(); ++i)
        if (next[i].points.size() > next[longest].points.size()) longest = i;
      inner = outer, outer = next[longest];
      for (MeshCurve& c : next) rows.push_back(std::move(c));
    }
    if (!side) std::reverse(rows.begin(), rows.end());
  }
  return b;
}

}  // namespace geopat
