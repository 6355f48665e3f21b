#include "geopat/pattern/vector_field.h"

#include <Eigen/Sparse>
#include <cmath>
#include <map>
#include <optional>

#include "geopat/core/error.h"
#include "geopat/core/least_squares.h"
#include "geopat/core/progress.h"
#include "geopat/mesh/decimate.h"

namespace geopat {

namespace {

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
Eigen::Vector2d rot(const Eigen::Vector2d& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

struct EdgeGeometry {
  int f, g;
  double rho;         // transport angle from f's frame to g's frame
  Eigen::Vector2d d;  // centroid of g minus centroid of f, in f's frame after unfolding
  double length;
};

std::vector<EdgeGeometry> interiorEdges(const SurfaceMesh& mesh) {
  std::vector<EdgeGeometry> E;
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = mesh.neighbor(f, k);
      if (g <= f) continue;
      const FaceLayout& Lf = mesh.layout(f);
      const FaceLayout& Lg = mesh.layout(g);
      const int kg = mesh.neighborEdge(f, k);
      const Eigen::Vector2d t = mesh.edgeTransport(f, k);
      const double rho = std::atan2(t.y(), t.x());
      const Eigen::Vector2d cf = (Lf.p[0] + Lf.p[1] + Lf.p[2]) / 3, cg = (Lg.p[0] + Lg.p[1] + Lg.p[2]) / 3;
      // g's corner kg is f's corner k + 1 (the shared edge runs the other way in g)
      const Eigen::Vector2d cgInF = Lf.p[(k + 1) % 3] + rot(cg - Lg.p[kg], -rho);
      E.push_back({f, g, rho, cgInF - cf, (Lf.p[(k + 1) % 3] - Lf.p[k]).norm()});
    }
  return E;
}

// Residuals of the field model, per interior edge e (length l, centroid offset d) and face f:
//   geodesic    sqrt(l) (Delta_e - (s_f + s_g)/2 <d, u>)
//   smoothness  smoothness (D / h) sqrt(l) |d| psi(s_f - s_g)
//   anchor      anchor sqrt(area_f h) / D wrap(theta_f - theta0_f)
//   spread      spreadDamping sqrt(area_f h) s_f
// (h the mean edge length, D the bounding box diagonal). psi is the square root of Huber's
// function (psi(j) = j up to the jump scale c, then sqrt(2 c |j| - c^2)): the Huber minimum
// itself, so that the spread can jump where the family changes, as at a crease.
//
// Every term is weighted so that the minimiser does not depend on the mesh's resolution. An
// edge's r_e is an angle, about the geodesic-curvature error times |d| ~ h, so sum_e l r_e^2 is
// about h times the integral of that error squared; the anchor's and the spread's sums are h
// times the integrals of (anchor (theta - theta0) / D)^2 and (spreadDamping s)^2; differences of
// the spread between neighbours are about |d| times its gradient, hence D / h. (Before
// 2026-12-18 the anchor weighed sqrt(h) per face and the smoothness had no D / h: refining the
// mesh made the anchor relatively stronger as 1/h^2. On a 100k-vertex monkey saddle the field
// then bent to follow the start with spreads up to 174 at single faces, and took 200 iterations.)
// The spread's damping holds faces whose spread the geodesic terms barely see (on the boundary,
// where the field runs along the edges to the neighbours) that otherwise drift by tens per step.
struct FieldSystem {
  std::vector<EdgeGeometry> edges;
  Eigen::VectorXd theta0;
  Eigen::VectorXd anchorWeight;  // per face: anchor sqrt(area h) / D
  double smoothWeight;           // smoothness D / h
  Eigen::VectorXd spreadWeight;  // per face: spreadDamping sqrt(area h)
  double jumpScale;              // of the spread, where Huber's function turns linear
  int nf;
  FieldSystem(const SurfaceMesh& m, const VectorFieldOptions& o, const Eigen::VectorXd& t0)
      : edges(interiorEdges(m)),
        theta0(t0),
        jumpScale(o.spreadJumpScale > 0 ? o.spreadJumpScale : 0.5 / m.boundingBoxDiagonal()),
        nf(m.numFaces()) {
    anchorWeight = (m.faceAreas() * m.meanEdgeLength()).cwiseSqrt() * (o.anchor / m.boundingBoxDiagonal());
    smoothWeight = o.smoothness * m.boundingBoxDiagonal() / m.meanEdgeLength();
    spreadWeight = (m.faceAreas() * m.meanEdgeLength()).cwiseSqrt() * o.spreadDamping;
  }

  // sqrt of Huber's function at the jump j, and its derivative
  std::pair<double, double> huber(double j) const {
    const double c = jumpScale, a = std::abs(j);
    if (a <= c) return {j, 1.0};
    const double p = std::sqrt(2 * c * a - c * c);
    return {std::copysign(p, j), c / p};
  }

  void residuals(const Eigen::VectorXd& z, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J) const {
    const int ne = static_cast<int>(edges.size());
    r.resize(2 * ne + 2 * nf);
    std::vector<Eigen::Triplet<double>> T;
    if (J) T.reserve(6 * ne + 2 * nf);
    for (int e = 0; e < ne; ++e) {
      const EdgeGeometry& E = edges[e];
      const double tf = z[E.f], tg = z[E.g], sf = z[nf + E.f], sg = z[nf + E.g];
      const double w = std::sqrt(E.length);
      const double delta = wrap(tg - tf - E.rho);
      const double alpha = tf + delta / 2 + M_PI / 2;  // across the mean direction, in f's frame
      const double q = E.d.x() * std::cos(alpha) + E.d.y() * std::sin(alpha);
      const double dq = -E.d.x() * std::sin(alpha) + E.d.y() * std::cos(alpha);
      const double sm = 0.5 * (sf + sg);
      r[e] = w * (delta - sm * q);
      const double ws = smoothWeight * w * E.d.norm();
      const auto [psi, dpsi] = huber(sf - sg);
      r[ne + e] = ws * psi;
      if (!J) continue;
      T.emplace_back(e, E.f, w * (-1 - sm * 0.5 * dq));
      T.emplace_back(e, E.g, w * (1 - sm * 0.5 * dq));
      T.emplace_back(e, nf + E.f, -w * 0.5 * q);
      T.emplace_back(e, nf + E.g, -w * 0.5 * q);
      T.emplace_back(ne + e, nf + E.f, ws * dpsi);
      T.emplace_back(ne + e, nf + E.g, -ws * dpsi);
    }
    for (int f = 0; f < nf; ++f) {
      r[2 * ne + f] = anchorWeight[f] * wrap(z[f] - theta0[f]);
      if (J) T.emplace_back(2 * ne + f, f, anchorWeight[f]);
      r[2 * ne + nf + f] = spreadWeight[f] * z[nf + f];
      if (J) T.emplace_back(2 * ne + nf + f, nf + f, spreadWeight[f]);
    }
    if (J) {
      J->resize(r.size(), 2 * nf);
      J->setFromTriplets(T.begin(), T.end());
    }
  }
  double geodesicResidual(const Eigen::VectorXd& r) const { return r.head(edges.size()).squaredNorm(); }
};

// Per face, its row of d projected onto the face's plane and normalised (the face's ex where that
// vanishes).
Eigen::MatrixX3d tangential(const SurfaceMesh& mesh, Eigen::MatrixX3d d) {
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const Eigen::Vector3d n = mesh.faceNormals().row(f), v = d.row(f);
    Eigen::Vector3d t = v - v.dot(n) * n;
    if (!(t.norm() > 1e-12)) t = mesh.layout(f).ex;  // normal to the face: any tangent
    d.row(f) = t.normalized();
  }
  return d;
}

// Per face, the angle of a 3D direction in the face's frame (`fallback` where it is normal to the
// face), or, without a fallback, an InvalidInput.
Eigen::VectorXd anglesOf(const SurfaceMesh& mesh, const Eigen::MatrixX3d& directions,
                         const Eigen::VectorXd* fallback = nullptr) {
  Eigen::VectorXd theta(mesh.numFaces());
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const FaceLayout& L = mesh.layout(f);
    const Eigen::Vector3d v = directions.row(f);
    const double x = v.dot(L.ex), y = v.dot(L.ey);
    if (std::hypot(x, y) > 1e-12) {
      theta[f] = std::atan2(y, x);
    } else if (fallback) {
      theta[f] = (*fallback)[f];
    } else {
      throw InvalidInput("an initial direction is normal to its face or zero: give tangent directions");
    }
  }
  return theta;
}

// Per face of `of`, the point of `on` closest to its centroid.
std::vector<SurfacePoint> closestToCentroids(const SurfaceMesh& on, const SurfaceMesh& of) {
  std::vector<SurfacePoint> out(of.numFaces());
  const auto& V = of.vertices();
  const auto& F = of.faces();
  for (int f = 0; f < of.numFaces(); ++f) {
    checkCancelledAt(f);
    out[f] = on.closestPoint((V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))).transpose() / 3.0);
  }
  return out;
}

// Per face of `to`, the direction of the face of `from` nearest its centroid, made tangent.
Eigen::MatrixX3d transferred(const SurfaceMesh& from, const Eigen::MatrixX3d& directions, const SurfaceMesh& to) {
  const std::vector<SurfacePoint> near = closestToCentroids(from, to);
  Eigen::MatrixX3d out(to.numFaces(), 3);
  for (int f = 0; f < to.numFaces(); ++f) out.row(f) = directions.row(near[f].face);
  return tangential(to, out);
}

// The field of `coarse` at the centroids of `fine`'s faces, linear across the coarse faces: the
// area-weighted means of the vectors and spreads of the faces around each coarse vertex,
// interpolated at the closest point (a piecewise constant transfer left a step at every coarse
// edge, which the fine solve took as long to smooth as to solve from the start).
void interpolated(const SurfaceMesh& coarse, const GeodesicVectorField& field, const SurfaceMesh& fine,
                  Eigen::MatrixX3d& vectors, Eigen::VectorXd& spread) {
  const auto& Fc = coarse.faces();
  const Eigen::VectorXd area = coarse.faceAreas();
  Eigen::MatrixX3d vv = Eigen::MatrixX3d::Zero(coarse.numVertices(), 3);
  Eigen::VectorXd sv = Eigen::VectorXd::Zero(coarse.numVertices()), wv = sv;
  for (int f = 0; f < coarse.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      vv.row(Fc(f, k)) += area[f] * field.vectors.row(f);
      sv[Fc(f, k)] += area[f] * field.spread[f];
      wv[Fc(f, k)] += area[f];
    }
  const std::vector<SurfacePoint> near = closestToCentroids(coarse, fine);
  vectors.resize(fine.numFaces(), 3);
  spread.resize(fine.numFaces());
  for (int f = 0; f < fine.numFaces(); ++f) {
    const SurfacePoint& p = near[f];
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const int u = Fc(p.face, k);
      v += p.bary[k] * vv.row(u).transpose() / std::max(wv[u], 1e-300);
      s += p.bary[k] * sv[u] / std::max(wv[u], 1e-300);
    }
    // where the vectors around a vertex disagree (near a singularity) the coarse face's own
    const Eigen::Vector3d own = field.vectors.row(p.face);
    vectors.row(f) = v.norm() > 0.5 ? v : own;
    spread[f] = s;
  }
}

// Levenberg-Marquardt on the field system from z (angles, then spreads), anchored at theta0.
GeodesicVectorField solveField(const SurfaceMesh& mesh, const Eigen::VectorXd& theta0, Eigen::VectorXd z,
                               const VectorFieldOptions& options) {
  const int nf = mesh.numFaces();
  FieldSystem S(mesh, options, theta0);
  Eigen::VectorXd r, z0(2 * nf);
  z0 << theta0, Eigen::VectorXd::Zero(nf);
  S.residuals(z0, r, nullptr);
  GeodesicVectorField out;
  out.initialResidual = S.geodesicResidual(r);  // Q at the user's start, whatever z starts from
  if (z != z0) S.residuals(z, r, nullptr);
  LeastSquaresOptions lo;
  lo.maxIterations = options.maxIterations;
  lo.relativeTolerance = options.relativeTolerance;
  lo.absoluteTolerance = 1e-24;
  // The fraction told: how far the relative decrease per iteration has come down from the first
  // one's towards the stop (on a log scale), or the share of maxIterations if that is more. (The
  // share alone crawled to 0.1 and jumped: it converges in about 20 of the 200.)
  double lastF = r.squaredNorm(), firstDecrease = 0, told = 0;
  lo.iterationDone = [&](int it, double F) {
    const double decrease = (lastF - F) / std::max(F, 1e-300);
    lastF = F;
    if (it == 1) firstDecrease = decrease;
    double f = it / double(options.maxIterations);
    if (firstDecrease > options.relativeTolerance && decrease > 0 && options.relativeTolerance > 0)
      f = std::max(f, std::log(firstDecrease / decrease) / std::log(firstDecrease / options.relativeTolerance));
    told = std::max(told, std::min(1.0, f));
    if (options.progress && !options.progress(told)) throw Cancelled("vector-field optimisation cancelled");
    return true;
  };
  CancelScope scope(options.progress, "vector-field optimisation");  // (inside factorisations too)
  const LeastSquaresReport rep = levenbergMarquardt(
      [&S](const Eigen::VectorXd& x, Eigen::VectorXd& res, Eigen::SparseMatrix<double>* J) { S.residuals(x, res, J); },
      z, lo);
  out.iterations = rep.iterations;
  out.objective = rep.final;
  S.residuals(z, r, nullptr);
  out.finalResidual = S.geodesicResidual(r);
  out.angle = z.head(nf);
  out.spread = z.tail(nf);
  out.vectors.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    const FaceLayout& L = mesh.layout(f);
    out.vectors.row(f) = std::cos(out.angle[f]) * L.ex + std::sin(out.angle[f]) * L.ey;
  }
  const int ne = static_cast<int>(S.edges.size());
  out.edgeResidual.resize(ne);
  for (int e = 0; e < ne; ++e) {
    out.edgeFaceA.push_back(S.edges[e].f);
    out.edgeFaceB.push_back(S.edges[e].g);
    out.edgeResidual[e] = r[e] / std::sqrt(S.edges[e].length);
  }
  return out;
}

}  // namespace

Eigen::MatrixX3d projectedDirections(const SurfaceMesh& mesh, const Eigen::Vector3d& d) {
  return tangential(mesh, d.transpose().replicate(mesh.numFaces(), 1));
}

GeodesicVectorField geodesicVectorField(const SurfaceMesh& mesh, const Eigen::MatrixX3d& initial,
                                        const VectorFieldOptions& options, const SurfaceMesh* coarseMesh) {
  const int nf = mesh.numFaces();
  if (initial.rows() != nf) throw InvalidInput("the initial field needs one direction per face");
  requireNonNegative(options.smoothness, "the vector field's smoothness weight");
  requireNonNegative(options.anchor, "the vector field's anchor weight");
  requireNonNegative(options.spreadDamping, "the vector field's spread damping");
  requireNonNegative(options.relativeTolerance, "the vector field's relative tolerance");
  requireCount(options.maxIterations, 1, 1'000'000, "the vector field's max_iterations");
  requireCount(options.coarseStartAbove, 0, 2'000'000'000, "the vector field's coarse_start_above");
  const Eigen::VectorXd theta0 = anglesOf(mesh, initial);
  Eigen::VectorXd z(2 * nf);
  z << theta0, Eigen::VectorXd::Zero(nf);
  VectorFieldOptions fine = options;
  int coarseIterations = 0;
  constexpr double coarseShare = 0.2;  // of the progress: the coarse levels' (about a fifth of the time)
  if (options.coarseStartAbove > 0 && nf > options.coarseStartAbove) {
    // The start: the field solved on a coarser mesh of the same surface (the one given, or the
    // mesh decimated to a coarseFactor-th of its vertices; itself started coarser still when it
    // is large), interpolated. The weights make the minimiser independent of the resolution, so
    // the fine solve only corrects it.
    CancelScope scope(options.progress, "vector-field optimisation");
    std::optional<SurfaceMesh> made;
    if (coarseMesh && coarseMesh->numFaces() >= nf / 2) coarseMesh = nullptr;  // not coarser: decimate
    if (!coarseMesh) {
      try {
        made.emplace(decimated(mesh, std::max(3, mesh.numVertices() / VectorFieldOptions::coarseFactor)));
        if (made->numFaces() < nf / 2) coarseMesh = &*made;
      } catch (const InvalidInput&) {  // not a valid mesh at that size: no coarse start
      }
    }
    if (coarseMesh) {
      VectorFieldOptions c = options;
      c.progress = progressWithin(options.progress, 0, coarseShare);
      const GeodesicVectorField cf = geodesicVectorField(*coarseMesh, transferred(mesh, initial, *coarseMesh), c);
      Eigen::MatrixX3d vectors;
      Eigen::VectorXd spread;
      interpolated(*coarseMesh, cf, mesh, vectors, spread);
      z << anglesOf(mesh, vectors, &theta0), spread;
      coarseIterations = cf.iterations + cf.coarseIterations;
      fine.progress = progressWithin(options.progress, coarseShare, 1);
    }
  }
  GeodesicVectorField out = solveField(mesh, theta0, z, fine);
  out.coarseIterations = coarseIterations;
  return out;
}

Eigen::VectorXd integrateField(const SurfaceMesh& mesh, const Eigen::MatrixX3d& vectors, double width) {
  if (!(width > 0)) throw InvalidInput("the width W must be positive");
  const int nf = mesh.numFaces(), nv = mesh.numVertices();
  if (vectors.rows() != nf) throw InvalidInput("the field needs one vector per face");
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  std::vector<Eigen::Triplet<double>> T;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nv);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d P[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
    const Eigen::Vector3d n = mesh.faceNormals().row(f);
    const double A = 0.5 * (P[1] - P[0]).cross(P[2] - P[0]).norm();
    Eigen::Vector3d G[3];
    for (int k = 0; k < 3; ++k) G[k] = n.cross(P[(k + 2) % 3] - P[(k + 1) % 3]) / (2 * A);
    const Eigen::Vector3d target = n.cross(Eigen::Vector3d(vectors.row(f))) / width;
    for (int i = 0; i < 3; ++i) {
      b[F(f, i)] += A * G[i].dot(target);
      for (int j = 0; j < 3; ++j) T.emplace_back(F(f, i), F(f, j), A * G[i].dot(G[j]));
    }
  }
  // phi = 0 at the first vertex of every component; unreferenced vertices stay 0
  std::vector<char> used(nv, 0), pinned(nv, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) used[F(f, k)] = 1;
  std::vector<int> seen(mesh.numComponents(), 0);
  for (int f = 0; f < nf; ++f) {
    const int c = mesh.componentOfFace(f);
    if (!seen[c]) seen[c] = 1, pinned[F(f, 0)] = 1;
  }
  for (int v = 0; v < nv; ++v)
    if (!used[v] || pinned[v]) T.emplace_back(v, v, 1e12), b[v] = 0;
  Eigen::SparseMatrix<double> L(nv, nv);
  L.setFromTriplets(T.begin(), T.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(L);
  if (ldlt.info() != Eigen::Success) throw Error("integrating the field failed: the mesh's Laplacian is singular");
  return ldlt.solve(b);
}

std::vector<int> fieldSingularities(const SurfaceMesh& mesh, const GeodesicVectorField& field) {
  const auto& F = mesh.faces();
  std::vector<int> out;
  std::vector<char> done(mesh.numVertices(), 0);
  for (int f0 = 0; f0 < mesh.numFaces(); ++f0)
    for (int c0 = 0; c0 < 3; ++c0) {
      const int v = F(f0, c0);
      if (done[v]) continue;
      done[v] = 1;
      if (mesh.isBoundaryVertex(v)) continue;
      double turn = 0;
      int f = f0, c = c0;
      for (int guard = 0; guard < 1000; ++guard) {
        const int g = mesh.neighbor(f, c);  // across the edge from v to the next corner
        const Eigen::Vector2d t = mesh.edgeTransport(f, c);
        turn += wrap(field.angle[g] - field.angle[f] - std::atan2(t.y(), t.x()));
        c = (mesh.neighborEdge(f, c) + 1) % 3;
        f = g;
        if (f == f0) break;
      }
      // around v the transported frame turns by the angle defect: a regular field's increments
      // sum to it; a singularity of index k adds 2 pi k
      const double defect = 2 * M_PI - mesh.angleSums()[v];
      if (std::abs(turn - defect) > M_PI && std::abs(turn + defect) > M_PI) out.push_back(v);
    }
  return out;
}

}  // namespace geopat
