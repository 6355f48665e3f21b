#include "geopat/geodesic/heat_distance.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <unordered_map>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "geopat/core/threads.h"
#include "geopat/mesh/intrinsic_triangulation.h"

namespace geopat {

namespace {

// CHOLMOD's supernodal Cholesky (SuiteSparse): its solves share a workspace, so one at a time
using Cholesky = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>;

// A factorisation Cancel can interrupt (runCancellably): the factor and the matrix are shared with
// its thread, which a Cancel leaves running to its end.
void factor(const std::shared_ptr<Cholesky>& llt, Eigen::SparseMatrix<double> A) {
  auto matrix = std::make_shared<const Eigen::SparseMatrix<double>>(std::move(A));
  runCancellably([llt, matrix] {
    const SerialOpenMP serial;  // (CHOLMOD's OpenMP teams beside OpenBLAS's threads)
    llt->compute(*matrix);
  });
}

}  // namespace

struct HeatDistanceSolver::Impl {
  const SurfaceMesh& mesh;
  IntrinsicTriangulation tr;
  std::vector<Eigen::Vector3d> cot;  // cotangent of the angle at each corner
  std::vector<double> area;
  std::shared_ptr<Cholesky> heatN = std::make_shared<Cholesky>(), heatD = std::make_shared<Cholesky>(),
                            poisson = std::make_shared<Cholesky>();
  mutable std::mutex solving;
  std::vector<int> interiorIndex;  // vertex -> row of the Dirichlet system, -1 on the boundary
  bool dirichlet = false;
  std::vector<char> used;
  int nv = 0;                  // vertices of the (refined) triangulation
  int levels = 0;              // midpoint subdivisions (0 with the intrinsic Delaunay option)
  std::vector<char> boundary;  // per vertex of the triangulation
  double unit = 1;             // the mean edge length: lengths are computed in this unit (any mesh scale)
  Impl(const SurfaceMesh& m) : mesh(m) {}
};

HeatDistanceSolver::HeatDistanceSolver(const SurfaceMesh& mesh, const HeatDistanceOptions& options)
    : impl_(std::make_unique<Impl>(mesh)) {
  requirePositive(options.timeFactor, "time_factor", ": the heat method's time step is time_factor h^2; 1 is the default");
  requireCount(options.refinements, -1, 4, "refinements", " (-1: one below 50,000 triangles, none above)");
  const int refinements =
      options.refinements >= 0 ? options.refinements : (mesh.numFaces() < HeatDistanceOptions::autoRefineBelow ? 1 : 0);
  // each refinement multiplies the triangles by 4: the factorisation is bounded before it starts
  // (one refinement always; more up to 4 million triangles)
  const double mostTriangles = std::max(4e6, 4.0 * mesh.numFaces());
  if (static_cast<double>(mesh.numFaces()) * std::pow(4.0, refinements) > mostTriangles) {
    int fits = refinements;
    while (fits > 0 && static_cast<double>(mesh.numFaces()) * std::pow(4.0, fits) > mostTriangles) --fits;
    throw InvalidInput(
        "the heat method's refinements = " + std::to_string(refinements) + " would solve on " +
        std::to_string(static_cast<long long>(mesh.numFaces() * std::pow(4.0, refinements))) +
        " triangles (at most 4 million, or 4 times the mesh's): use refinements = " + std::to_string(fits));
  }
  Impl& I = *impl_;
  I.tr = options.intrinsicDelaunay ? intrinsicDelaunay(mesh) : intrinsicTriangulation(mesh);
  I.nv = mesh.numVertices();
  for (int r = 0; r < refinements; ++r) {
    checkCancelled();
    I.tr = subdivide(I.tr, I.nv);
  }
  I.levels = options.intrinsicDelaunay ? 0 : refinements;
  // In units of the mean edge length of the mesh as given (whatever the refinement): the areas,
  // cotangents and heat time are then of order 1 at any scale of the mesh (no under- or overflow
  // in Heron's formula or the operators at 1e+-60), and the distances are scaled back.
  I.unit = mesh.meanEdgeLength();
  for (Eigen::Vector3d& l : I.tr.l) l /= I.unit;
  const int nv = I.nv;
  const size_t nt = I.tr.T.size();
  I.cot.resize(nt);
  I.area.resize(nt);
  I.used.assign(nv, 0);
  {  // boundary vertices of the triangulation: ends of edges with one triangle
    std::unordered_map<std::uint64_t, int> uses;
    for (const auto& T : I.tr.T)
      for (int k = 0; k < 3; ++k) {
        const int a = T[k], b = T[(k + 1) % 3];
        ++uses[(std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b))];
      }
    I.boundary.assign(nv, 0);
    for (const auto& [key, n] : uses)
      if (n == 1) I.boundary[key >> 32] = I.boundary[key & 0xffffffffu] = 1;
  }
  std::vector<Eigen::Triplet<double>> Lt, Mt;
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(nv);
  for (size_t t = 0; t < nt; ++t) {
    checkCancelledAt(static_cast<long long>(t));
    const Eigen::Vector3d& l = I.tr.l[t];
    const double s = 0.5 * l.sum();
    const double A = std::sqrt(std::max(s * (s - l[0]) * (s - l[1]) * (s - l[2]), 0.0));
    I.area[t] = A;
    for (int k = 0; k < 3; ++k) {
      const double a = l[k], b = l[(k + 1) % 3], c = l[(k + 2) % 3];
      I.cot[t][k] = (b * b + c * c - a * a) / (4 * std::max(A, 1e-300));
    }
    for (int k = 0; k < 3; ++k) {
      const int i = I.tr.T[t][(k + 1) % 3], j = I.tr.T[t][(k + 2) % 3];
      const double w = 0.5 * I.cot[t][k];
      Lt.emplace_back(i, j, -w);
      Lt.emplace_back(j, i, -w);
      Lt.emplace_back(i, i, w);
      Lt.emplace_back(j, j, w);
      mass[I.tr.T[t][k]] += A / 3;
      I.used[I.tr.T[t][k]] = 1;
    }
  }
  for (int v = 0; v < nv; ++v)
    if (!I.used[v]) Lt.emplace_back(v, v, 1.0), mass[v] = 1.0;  // isolated vertices: decoupled
  Eigen::SparseMatrix<double> L(nv, nv), M(nv, nv);
  checkCancelled();
  L.setFromTriplets(Lt.begin(), Lt.end());
  std::vector<Eigen::Triplet<double>>().swap(Lt);  // (12 entries a triangle: 135 MB at 700k)
  for (int v = 0; v < nv; ++v) Mt.emplace_back(v, v, mass[v]);
  M.setFromTriplets(Mt.begin(), Mt.end());
  const double t = options.timeFactor;  // times h^2, h = 1 in these units
  const Eigen::SparseMatrix<double> H = M + t * L;
  factor(I.heatN, H);
  if (I.heatN->info() != Eigen::Success) throw Error("the heat method could not factor its heat operator");
  // Poisson: L is singular (constants); a tiny mass term fixes each component's constant.
  const double eps = 1e-10 * L.diagonal().sum() / std::max(M.diagonal().sum(), 1e-300);
  factor(I.poisson, L + eps * M);
  if (I.poisson->info() != Eigen::Success) throw Error("the heat method could not factor its Laplacian");
  bool boundary = false;
  for (int v = 0; v < nv; ++v) boundary |= I.boundary[v] != 0;
  if (boundary && options.averageBoundaryConditions) {
    I.interiorIndex.assign(nv, -1);
    int n = 0;
    for (int v = 0; v < nv; ++v)
      if (!I.boundary[v]) I.interiorIndex[v] = n++;
    std::vector<Eigen::Triplet<double>> Ht;
    for (int k = 0; k < H.outerSize(); ++k) {
      checkCancelledAt(k);
      for (Eigen::SparseMatrix<double>::InnerIterator it(H, k); it; ++it) {
        const int r = I.interiorIndex[it.row()], c = I.interiorIndex[it.col()];
        if (r >= 0 && c >= 0) Ht.emplace_back(r, c, it.value());
      }
    }
    checkCancelled();
    Eigen::SparseMatrix<double> HD(n, n);
    HD.setFromTriplets(Ht.begin(), Ht.end());
    if (n > 0) {  // CHOLMOD refuses an empty matrix
      factor(I.heatD, HD);
      I.dirichlet = I.heatD->info() == Eigen::Success;
    }
  }
}

HeatDistanceSolver::~HeatDistanceSolver() = default;

int HeatDistanceSolver::flips() const { return impl_->tr.flips; }

Eigen::VectorXd HeatDistanceSolver::fromVertices(const std::vector<int>& sources) const {
  std::vector<SurfacePoint> pts;
  for (int v : sources) pts.push_back(impl_->mesh.pointAtVertex(v));
  return fromPoints(pts);
}

Eigen::VectorXd HeatDistanceSolver::fromPoints(const std::vector<SurfacePoint>& sources) const {
  const Impl& I = *impl_;
  const SurfaceMesh& m = I.mesh;
  if (sources.empty()) throw InvalidInput("the distance needs at least one source");
  const int nv = I.nv, nMesh = m.numVertices();
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(nv);
  std::vector<char> sourceComponent(m.numComponents(), 0);
  for (const auto& p : sources) {
    m.checkSurfacePoint(p, "distance source");
    sourceComponent[m.componentOfFace(p.face)] = 1;
    if (I.levels == 0) {
      for (int k = 0; k < 3; ++k) u0[m.faces()(p.face, k)] += p.bary[k];
      continue;
    }
    // the sub-triangle holding the point, level by level (face f splits into 4f .. 4f + 3:
    // the corner triangles at corners 0, 1, 2, then the middle one)
    size_t f = p.face;
    Eigen::Vector3d w = p.bary.cwiseMax(0.0) / p.bary.cwiseMax(0.0).sum();
    for (int l = 0; l < I.levels; ++l) {
      int k = w[0] >= 0.5 ? 0 : (w[1] >= 0.5 ? 1 : (w[2] >= 0.5 ? 2 : 3));
      if (k < 3) {
        w = Eigen::Vector3d(2 * w[k] - 1, 2 * w[(k + 2) % 3], 2 * w[(k + 1) % 3]);  // (T[k], m[k+2], m[k+1])
      } else {
        w = Eigen::Vector3d(1 - 2 * w[0], 1 - 2 * w[1], 1 - 2 * w[2]);  // (m0, m1, m2)
      }
      w = w.cwiseMax(0.0) / w.cwiseMax(0.0).sum();
      f = 4 * f + k;
    }
    for (int k = 0; k < 3; ++k) u0[I.tr.T[f][k]] += w[k];
  }
  std::unique_lock<std::mutex> lock(I.solving);
  Eigen::VectorXd u = I.heatN->solve(u0);
  if (I.dirichlet) {
    Eigen::VectorXd b(I.heatD->rows());
    for (int v = 0; v < nv; ++v)
      if (I.interiorIndex[v] >= 0) b[I.interiorIndex[v]] = u0[v];
    const Eigen::VectorXd uD = I.heatD->solve(b);
    for (int v = 0; v < nv; ++v) u[v] = 0.5 * (u[v] + (I.interiorIndex[v] >= 0 ? uD[I.interiorIndex[v]] : 0.0));
  }
  lock.unlock();
  // normalised negative gradient per triangle, and its integrated divergence per vertex
  Eigen::VectorXd div = Eigen::VectorXd::Zero(nv);
  for (size_t t = 0; t < I.tr.T.size(); ++t) {
    const Eigen::Vector3i& T = I.tr.T[t];
    const Eigen::Vector3d& l = I.tr.l[t];
    // layout: corner 0 at the origin, corner 1 on the x axis
    const double c2 = (l[1] * l[1] + l[2] * l[2] - l[0] * l[0]) / (2 * l[2]);  // x of corner 2 (|p2| = l[1])
    const Eigen::Vector2d P[3] = {Eigen::Vector2d(0, 0), Eigen::Vector2d(l[2], 0),
                                  Eigen::Vector2d(c2, std::sqrt(std::max(l[1] * l[1] - c2 * c2, 0.0)))};
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = P[(k + 2) % 3] - P[(k + 1) % 3];  // edge opposite corner k
      g += u[T[k]] * Eigen::Vector2d(-e.y(), e.x());
    }
    g /= 2 * std::max(I.area[t], 1e-300);
    const double gn = g.norm();
    if (!(gn > 0)) continue;
    const Eigen::Vector2d X = -g / gn;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e1 = P[(k + 1) % 3] - P[k], e2 = P[(k + 2) % 3] - P[k];
      div[T[k]] += 0.5 * (I.cot[t][(k + 2) % 3] * e1.dot(X) + I.cot[t][(k + 1) % 3] * e2.dot(X));
    }
  }
  // L φ = -div (L positive semi-definite)
  lock.lock();
  Eigen::VectorXd phi = I.poisson->solve(-div);
  lock.unlock();
  // shift each component so that its sources sit at distance 0
  std::vector<double> shift(m.numComponents(), std::numeric_limits<double>::infinity());
  for (const auto& p : sources) {
    double val = 0;
    for (int k = 0; k < 3; ++k) val += p.bary[k] * phi[m.faces()(p.face, k)];
    double& s = shift[m.componentOfFace(p.face)];
    s = std::min(s, val);
  }
  std::vector<int> vertexComponent(nMesh, -1);
  for (int f = 0; f < m.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) vertexComponent[m.faces()(f, k)] = m.componentOfFace(f);
  Eigen::VectorXd out(nMesh);
  for (int v = 0; v < nMesh; ++v) {
    const int c = vertexComponent[v];
    // (near the sources the shifted values can dip a little below zero: clamp)
    out[v] =
        (c >= 0 && sourceComponent[c]) ? std::max(phi[v] - shift[c], 0.0) * I.unit
                                       : std::numeric_limits<double>::infinity();
  }
  return out;
}

}  // namespace geopat
