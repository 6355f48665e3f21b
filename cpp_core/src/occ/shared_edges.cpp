// Several faces of one shape: their meshes made to agree, vertex for vertex, along the edges they share.
#include "occ_parts.h"

#include <BRep_Tool.hxx>
#include <Geom2dAPI_ProjectPointOnCurve.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <map>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
namespace {

// The boundary vertices of a raw mesh (ends of edges that only one triangle runs along).
std::vector<int> boundaryVertices(const RawMesh& m, const DirectedEdges& edges) {
  std::vector<char> on(m.UV.size(), 0);
  for (const auto& t : m.T)
    for (int k = 0; k < 3; ++k)
      if (edges.boundary(t[k], t[(k + 1) % 3])) on[t[k]] = on[t[(k + 1) % 3]] = 1;
  std::vector<int> out;
  for (size_t i = 0; i < on.size(); ++i)
    if (on[i]) out.push_back(static_cast<int>(i));
  return out;
}

// Makes the faces' meshes agree along the edges they share: each side gets a boundary vertex at
// every edge parameter where either side has one (two within a twentieth of the finest edge
// length become one), so that the sides weld vertex to vertex. Those vertices are tagged
// kSharedEdgeVertex. (Edge parameters are common to all the pcurves of an edge.)

}  // namespace

void conformSharedEdges(std::vector<FaceWork>& works) {
  std::map<const void*, std::vector<int>> users;  // edge -> the faces bounded by it
  for (int i = 0; i < static_cast<int>(works.size()); ++i)
    for (const auto& b : works[i].curves) {
      if (BRep_Tool::Degenerated(b.edge)) continue;
      auto& u = users[b.edge.TShape().get()];
      if (std::find(u.begin(), u.end(), i) == u.end()) u.push_back(i);
    }
  double hFine = std::numeric_limits<double>::infinity();
  for (const auto& w : works) hFine = std::min(hFine, w.z.sizing.at(w.z.kmax));
  std::vector<DirectedEdges> edges;
  std::vector<std::vector<int>> onBoundary;
  for (auto& w : works) {
    edges.emplace_back(w.m);
    onBoundary.push_back(boundaryVertices(w.m, edges.back()));
  }
  for (const auto& [edgeKey, faces] : users) {
    if (faces.size() < 2) continue;
    struct Hit {
      int face, vertex;
      double t;
    };
    std::vector<Hit> hits;
    std::vector<const BoundaryCurve*> curveOf(works.size(), nullptr);
    for (int i : faces) {
      FaceWork& w = works[i];
      for (const auto& b : w.curves)
        if (b.edge.TShape().get() == edgeKey) {
          curveOf[i] = &b;
          break;
        }
      const BoundaryCurve& b = *curveOf[i];
      w.sharedTolerance = std::max(w.sharedTolerance, BRep_Tool::Tolerance(b.edge));
      const double tolOn = std::max(1e-7 * w.z.diagonal, 2 * w.m.deviation + 1e-3 * w.z.sizing.minLength);
      for (int v : onBoundary[i]) {
        const gp_Pnt2d q(w.m.UV[v][0], w.m.UV[v][1]);
        double bestT = b.first, bestD = q.SquareDistance(b.pcurve->Value(b.first));
        if (const double d = q.SquareDistance(b.pcurve->Value(b.last)); d < bestD) bestD = d, bestT = b.last;
        Geom2dAPI_ProjectPointOnCurve proj(q, b.pcurve, b.first, b.last);
        if (proj.NbPoints() > 0 && proj.LowerDistance() * proj.LowerDistance() < bestD)
          bestT = proj.LowerDistanceParameter();
        if ((surfacePoint(w.S, w.m.UV[v]) - surfacePoint(w.S, onCurve(b, bestT))).norm() <= tolOn)
          hits.push_back({i, v, bestT});
      }
    }
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
    // clusters of hits at (nearly) one point of the edge, each with one parameter
    const FaceWork& w0 = works[faces[0]];
    const BoundaryCurve& b0 = *curveOf[faces[0]];
    auto edgePoint = [&](double t) { return surfacePoint(w0.S, onCurve(b0, t)); };
    std::vector<std::vector<Hit>> clusters;
    for (const Hit& h : hits) {
      if (clusters.empty() || (edgePoint(h.t) - edgePoint(clusters.back().front().t)).norm() > 0.05 * hFine)
        clusters.emplace_back();
      clusters.back().push_back(h);
    }
    std::vector<double> at(clusters.size());
    for (size_t c = 0; c < clusters.size(); ++c) {
      at[c] = clusters[c].front().t;
      for (const Hit& h : clusters[c])  // the edge's ends stay where they are
        if (h.t == b0.first || h.t == b0.last) at[c] = h.t;
    }
    for (int i : faces) {
      FaceWork& w = works[i];
      const BoundaryCurve& b = *curveOf[i];
      // this face's vertices on the edge, moved to their cluster's parameter; the parameters
      // it lacks, by the segment of its own they fall in
      std::vector<std::pair<double, int>> own;  // (parameter, vertex)
      for (size_t c = 0; c < clusters.size(); ++c) {
        int mine = 0;
        for (const Hit& h : clusters[c])
          if (h.face == i) ++mine;
        for (const Hit& h : clusters[c]) {
          if (h.face != i) continue;
          if (mine == 1) w.m.UV[h.vertex] = onCurve(b, at[c]);
          w.m.weldable[h.vertex] = kSharedEdgeVertex;
          own.emplace_back(mine == 1 ? at[c] : h.t, h.vertex);
        }
      }
      std::sort(own.begin(), own.end());
      std::map<size_t, std::vector<double>> missing;  // segment (index into own) -> parameters
      for (size_t c = 0; c < clusters.size(); ++c) {
        bool has = false;
        for (const Hit& h : clusters[c]) has |= h.face == i;
        if (has) continue;
        const auto next = std::upper_bound(own.begin(), own.end(), std::make_pair(at[c], -1));
        if (next == own.begin() || next == own.end()) continue;  // beyond this side's ends
        missing[static_cast<size_t>(next - own.begin()) - 1].push_back(at[c]);
      }
      for (auto& [seg, params] : missing) {
        std::vector<Eigen::Vector2d> pts;
        for (double t : params) pts.push_back(onCurve(b, t));
        const int a = own[seg].second, c = own[seg + 1].second;
        if (!edges[i].boundary(a, c) && !edges[i].boundary(c, a)) continue;  // not one segment: left to the weld check
        splitBoundarySegment(w.m, edges[i], w.S, a, c, pts, kSharedEdgeVertex);
      }
    }
  }
}

}  // namespace geopat::occ_parts
