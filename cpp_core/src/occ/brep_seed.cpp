// The mesh of a trimmed face: BRepMesh's triangulation as a seed, its boundary split on the exact trimming curves.
#include "occ_parts.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Geom2dAPI_ProjectPointOnCurve.hxx>
#include <Geom_Surface.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <new>
#include <tuple>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/plane.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
std::vector<int> splitBoundarySegment(RawMesh& m, DirectedEdges& edges, const Handle(Geom_Surface) & S, int a, int c,
                                      std::vector<Eigen::Vector2d> inner, char tag) {
  int t = edges.find(a, c);
  const bool forward = t >= 0;
  if (!forward) t = edges.find(c, a);
  if (t < 0 || inner.empty()) return {};  // BRepMesh's polygon runs along no triangle here: keep its chord
  // the triangle as (x, y, z) with x -> y the segment
  Eigen::Vector3i tr = m.T[t];
  const int x = forward ? a : c;
  while (tr[0] != x) tr = Eigen::Vector3i(tr[1], tr[2], tr[0]);
  const int y = tr[1], zc = tr[2];
  if (!forward) std::reverse(inner.begin(), inner.end());
  std::vector<int> chain{x};
  const Eigen::Vector2d ux = m.UV[x], uy = m.UV[y];
  for (const Eigen::Vector2d& q : inner) {
    m.UV.push_back(q);
    m.weldable.push_back(tag);
    chain.push_back(static_cast<int>(m.UV.size()) - 1);
  }
  chain.push_back(y);
  // keep the fan unfolded: pull the new points towards the chord x-y where needed
  auto fanOk = [&]() {
    for (size_t j = 0; j + 1 < chain.size(); ++j)
      if (!(cross2(m.UV[chain[j + 1]] - m.UV[chain[j]], m.UV[zc] - m.UV[chain[j]]) > 0)) return false;
    return true;
  };
  if (!fanOk()) {
    double s = 1.0;
    for (int tries = 0; tries < 40 && !fanOk(); ++tries) {
      s *= 0.5;
      for (size_t j = 1; j + 1 < chain.size(); ++j) {
        const double w = double(j) / (chain.size() - 1);
        m.UV[chain[j]] = s * inner[j - 1] + (1 - s) * ((1 - w) * ux + w * uy);
      }
    }
    for (size_t j = 1; j + 1 < chain.size(); ++j)
      m.deviation = std::max(m.deviation, (surfacePoint(S, m.UV[chain[j]]) - surfacePoint(S, inner[j - 1])).norm());
  }
  m.T[t] = Eigen::Vector3i(chain[0], chain[1], zc);
  edges.index(m, t);
  for (size_t j = 1; j + 1 < chain.size(); ++j) {
    m.T.emplace_back(chain[j], chain[j + 1], zc);
    edges.index(m, static_cast<int>(m.T.size()) - 1);
  }
  std::vector<int> added(chain.begin() + 1, chain.end() - 1);
  if (!forward) std::reverse(added.begin(), added.end());
  return added;
}

// BRepMesh's triangulation of the trimmed face as a seed, then every boundary segment split on
// its trimming curve until no piece is longer than h or turns by more than the angle limit.

RawMesh brepMesh(const TopoDS_Face& face, const Handle(Geom_Surface) & S, const std::vector<BoundaryCurve>& curves,
                 const FaceSizing& z, const TessellationOptions& opt) {
  const double h = z.sizing.at(z.kmax);  // the finest edge the face asks for
  TopoDS_Face f = face;
  BRepTools::Clean(f);
  IMeshTools_Parameters p;
  // Boundary polygons close to their curves (so that refining them cannot fold a triangle);
  // a coarse interior, which the remesher refines. Both bounded by h, hence by the budget.
  p.Deflection = std::max(0.02 * h, 1e-9 * z.diagonal);
  p.Angle = 0.3;
  p.DeflectionInterior = std::max(0.25 * h, 1e-9 * z.diagonal);
  p.AngleInterior = 0.5;
  p.MinSize = std::max(0.01 * h, 1e-9 * z.diagonal);
  p.InParallel = Standard_False;
  BRepMesh_IncrementalMesh mesher(f, p);
  TopLoc_Location loc;
  Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(f, loc);
  if (tri.IsNull() || tri->NbTriangles() == 0 || !tri->HasUVNodes())
    throw InvalidInput("OpenCASCADE could not mesh this trimmed face: check that it is valid (Part > Check geometry)");
  RawMesh m;
  const int n0 = tri->NbNodes();
  for (int i = 1; i <= n0; ++i) {
    const gp_Pnt2d uv = tri->UVNode(i);
    m.UV.emplace_back(uv.X(), uv.Y());
  }
  m.weldable.assign(n0, 0);
  double signedArea = 0;
  for (int t = 1; t <= tri->NbTriangles(); ++t) {
    int a, b, c;
    tri->Triangle(t).Get(a, b, c);
    m.T.emplace_back(a - 1, b - 1, c - 1);
    signedArea += cross2(m.UV[b - 1] - m.UV[a - 1], m.UV[c - 1] - m.UV[a - 1]);
  }
  if (signedArea < 0)
    for (auto& t : m.T) std::swap(t[1], t[2]);
  DirectedEdges edges(m);
  // The splits of a segment depend on the edge and its two parameters only, so that the two
  // sides of a seam are split alike.
  std::map<std::tuple<const void*, double, double>, std::vector<double>> splitsOf;
  std::vector<double> ts;
  std::vector<Eigen::Vector3d> ps;
  for (const auto& b : curves) {
    Handle(Poly_PolygonOnTriangulation) poly = BRep_Tool::PolygonOnTriangulation(b.edge, tri, loc);
    if (!poly.IsNull() && BRep_Tool::IsClosed(b.edge, f) && !BRep_Tool::Degenerated(b.edge)) {
      // A seam has a polygon per side; which one OCC returns depends on orientations that the
      // face's own may flip. Take the one whose nodes lie on this side's curve.
      auto offCurve = [&](const Handle(Poly_PolygonOnTriangulation) & P) {
        if (P.IsNull() || !P->HasParameters()) return std::numeric_limits<double>::infinity();
        double worst = 0;
        for (int i = 1; i <= P->NbNodes(); ++i) {
          const int nd = P->Node(i);
          if (nd < 1 || nd > n0) return std::numeric_limits<double>::infinity();
          const gp_Pnt2d q = b.pcurve->Value(P->Parameter(i));
          worst = std::max(worst, (Eigen::Vector2d(q.X(), q.Y()) - m.UV[nd - 1]).norm());
        }
        return worst;
      };
      const Handle(Poly_PolygonOnTriangulation) other =
          BRep_Tool::PolygonOnTriangulation(TopoDS::Edge(b.edge.Reversed()), tri, loc);
      if (offCurve(other) < offCurve(poly)) poly = other;
    }
    if (poly.IsNull())
      throw InvalidInput(
          "OpenCASCADE meshed the face but not its boundary: check that it is valid (Part > Check geometry)");
    const int nn = poly->NbNodes();
    std::vector<int> nodes(nn);
    std::vector<double> params(nn);
    for (int i = 1; i <= nn; ++i) {
      nodes[i - 1] = poly->Node(i) - 1;
      if (nodes[i - 1] < 0 || nodes[i - 1] >= n0)
        throw InvalidInput("OpenCASCADE returned a broken boundary polygon for this face");
      if (poly->HasParameters()) {
        params[i - 1] = poly->Parameter(i);
      } else {
        Geom2dAPI_ProjectPointOnCurve proj(gp_Pnt2d(m.UV[nodes[i - 1]][0], m.UV[nodes[i - 1]][1]), b.pcurve, b.first,
                                           b.last);
        params[i - 1] = proj.NbPoints() > 0 ? proj.LowerDistanceParameter()
                                            : b.first + (b.last - b.first) * (i - 1) / std::max(1, nn - 1);
      }
      if (b.weldable) m.weldable[nodes[i - 1]] = kSeamVertex;
    }
    if (BRep_Tool::Degenerated(b.edge)) continue;  // a pole: no length to split
    for (int i = 0; i + 1 < nn; ++i) {
      const int a = nodes[i], c = nodes[i + 1];
      const double ta = params[i], tc = params[i + 1];
      const auto k =
          std::make_tuple(static_cast<const void*>(b.edge.TShape().get()), std::min(ta, tc), std::max(ta, tc));
      auto it = splitsOf.find(k);
      if (it == splitsOf.end()) {
        const int ns = 32;
        sampleCurve(S, b, std::get<1>(k), std::get<2>(k), ns, ts, ps);
        std::vector<double> cum(ns + 1, 0.0);  // in units of the local edge length
        double turn = 0;
        for (int j = 1; j <= ns; ++j) {
          const gp_Pnt2d q = b.pcurve->Value(0.5 * (ts[j] + ts[j - 1]));
          cum[j] = cum[j - 1] + (ps[j] - ps[j - 1]).norm() /
                                    std::min(z.boundaryStep, z.sizing.at(principalCurvature(S, q.X(), q.Y())));
          if (j >= 2) {
            const Eigen::Vector3d d0 = ps[j - 1] - ps[j - 2], d1 = ps[j] - ps[j - 1];
            if (d0.norm() > 0 && d1.norm() > 0) turn += std::atan2(d0.cross(d1).norm(), d0.dot(d1));
          }
        }
        const double len = cum[ns];
        int pieces = static_cast<int>(std::ceil(std::max(len, turn / opt.maxTurningAngle) - 1e-9));
        pieces = std::clamp(pieces, 1, 1 << 20);
        std::vector<double> inner;
        if (pieces > 1 && len > 0) {
          const std::vector<double> at = equalArcLength(ts, cum, pieces);
          inner.assign(at.begin() + 1, at.end() - 1);
        }
        it = splitsOf.emplace(k, std::move(inner)).first;
      }
      if (it->second.empty()) continue;
      std::vector<Eigen::Vector2d> inner;
      for (double t : it->second) inner.push_back(onCurve(b, t));
      if (ta > tc) std::reverse(inner.begin(), inner.end());
      splitBoundarySegment(m, edges, S, a, c, inner, b.weldable ? kSeamVertex : kInnerVertex);
    }
  }
  return m;
}

}  // namespace geopat::occ_parts
