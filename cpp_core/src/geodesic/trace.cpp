#include "geopat/geodesic/trace.h"
#include "geopat/core/plane.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <thread>

#include "geopat/core/error.h"

namespace geopat {

const char* toString(TraceStop s) {
  switch (s) {
    case TraceStop::Length:
      return "length";
    case TraceStop::Boundary:
      return "boundary";
    case TraceStop::StepLimit:
      return "step_limit";
    case TraceStop::Closed:
      return "closed";
  }
  return "unknown";
}

namespace {

// TraceOptions::maxSteps, 0 resolved (see trace.h).
long stepBudget(const SurfaceMesh& m, const TraceOptions& o) {
  if (o.maxSteps > 0) return o.maxSteps;
  if (!o.recordPath) return 10'000'000;
  // A recorded trace keeps every crossing: 20 per face, or 8 per mean edge length of a finite
  // length, between 100,000 and 2 million crossings (about 120 MB), so that a huge length on a
  // closed surface records a bounded polyline too (found by fuzz_trace: length 5e303).
  double want = 20.0 * m.numFaces();
  if (std::isfinite(o.length)) want = std::max(want, 8.0 * o.length / m.meanEdgeLength());
  return static_cast<long>(std::clamp(want, 1e5, 2e6));
}

inline Eigen::Vector2d rotate(const Eigen::Vector2d& d, const Eigen::Vector2d& cs) {
  return {cs.x() * d.x() - cs.y() * d.y(), cs.y() * d.x() + cs.x() * d.y()};
}

// Barycentric coordinates of a point given in the 2D frame of a face.
inline Eigen::Vector3d baryOf(const FaceLayout& L, const Eigen::Vector2d& q) {
  const double twiceA = cross2(L.p[1] - L.p[0], L.p[2] - L.p[0]);
  const double w1 = cross2(q - L.p[0], L.p[2] - L.p[0]) / twiceA;
  const double w2 = cross2(L.p[1] - L.p[0], q - L.p[0]) / twiceA;
  return {1.0 - w1 - w2, w1, w2};
}

// The tracer's state: in face f at 2D position p with unit direction d. The curve entered the
// face through edge `entry` (-1: none) or leaves from its corner `corner` (-1: none).
struct State {
  int f;
  Eigen::Vector2d p, d;
  int entry = -1, corner = -1;
};

class Tracer {
 public:
  Tracer(const SurfaceMesh& m, const TraceOptions& o, TraceResult& r)
      : mesh_(m), opt_(o), res_(r), maxSteps_(stepBudget(m, o)) {}

  /// Watch for the curve passing x0 again heading along d0 (both 3D).
  void closeAt(const Eigen::Vector3d& x0, const Eigen::Vector3d& d0) {
    closing_ = true;
    x0_ = x0;
    d0_ = d0.normalized();
    radius_ = opt_.closeRadius > 0 ? opt_.closeRadius : mesh_.meanEdgeLength();
    minLength_ = 4.0 * radius_;
  }

  void record(const Eigen::Vector3d& x, int f, const Eigen::Vector3d& w, int vertex) {
    if (!opt_.recordPath) return;
    res_.points.push_back(x);
    res_.surfacePoints.push_back(SurfacePoint{f, w});
    res_.vertices.push_back(vertex);
  }

  // Leaves vertex `c` of the face in slot s.f: from the backward direction -s.d, turn
  // counter-clockwise by half the total angle. Returns false at a boundary vertex.
  bool passVertex(State& s, int c) {
    const auto& F = mesh_.faces();
    const auto& ang = mesh_.cornerAngles();
    const FaceLayout* L = &mesh_.slot(s.f);
    const int v = F(L->face, c);
    if (mesh_.isBoundaryVertex(v)) return false;
    Eigen::Vector2d e = L->p[(c + 1) % 3] - L->p[c];
    const Eigen::Vector2d b = -s.d;
    double phi = std::atan2(cross2(e, b), e.dot(b));
    phi = std::clamp(phi, 0.0, ang(L->face, c));
    double rem = 0.5 * mesh_.angleSums()[v];
    for (int guard = 0;; ++guard) {
      const double avail = ang(L->face, c) - phi;
      if (rem <= avail || guard > 1000) break;
      rem -= avail;
      const int ei = (c + 2) % 3;
      c = L->adjEdge[ei];
      L = &mesh_.slot(L->adj[ei]);
      phi = 0;
    }
    const double psi = std::min(phi + rem, ang(L->face, c));
    e = (L->p[(c + 1) % 3] - L->p[c]).normalized();
    s.f = mesh_.slotOf(L->face);
    s.p = L->p[c];
    s.d = rotate(e, Eigen::Vector2d(std::cos(psi), std::sin(psi)));
    s.entry = -1;
    s.corner = c;
    return true;
  }

  void run(State s) {
    const auto& F = mesh_.faces();
    double remaining = opt_.length;
    const double tol = opt_.vertexTolerance;
    for (;;) {
      if (res_.crossings >= maxSteps_) {
        finish(s, TraceStop::StepLimit);
        return;
      }
      const FaceLayout& L = mesh_.slot(s.f);
      // Find where the ray leaves the face.
      double best = std::numeric_limits<double>::infinity(), bestT = 0;
      int exitEdge = -1;
      for (int k = 0; k < 3; ++k) {
        if (k == s.entry) continue;
        if (s.corner >= 0 && k != (s.corner + 1) % 3) continue;  // from a corner: opposite edge
        const Eigen::Vector2d e = L.p[(k + 1) % 3] - L.p[k];
        const double c = cross2(s.d, e);  // > 0 when d points out through edge k
        if (!(c > 0)) continue;
        const Eigen::Vector2d w = L.p[k] - s.p;
        const double sk = cross2(w, e) / c;
        if (sk < best) {
          best = sk;
          bestT = cross2(w, s.d) / c;
          exitEdge = k;
        }
      }
      int exitCorner = -1;
      if (exitEdge < 0) {
        // Moving along the entry edge (direction parallel to it): run to its end vertex.
        const int k = s.entry >= 0 ? s.entry : (s.corner >= 0 ? s.corner : 0);
        const Eigen::Vector2d e = L.p[(k + 1) % 3] - L.p[k];
        exitCorner = s.d.dot(e) > 0 ? (k + 1) % 3 : k;
        best = (L.p[exitCorner] - s.p).norm();
      } else {
        best = std::max(best, 0.0);
        bestT = std::clamp(bestT, 0.0, 1.0);
        if (bestT < tol)
          exitCorner = exitEdge;
        else if (bestT > 1.0 - tol)
          exitCorner = (exitEdge + 1) % 3;
      }
      if (closing_ && res_.length > minLength_) {
        const Eigen::Vector3d a = L.toWorld(s.p), dir3 = s.d.x() * L.ex + s.d.y() * L.ey;
        const double run = std::min(best, remaining);
        const double t = std::clamp((x0_ - a).dot(dir3), 0.0, run);
        if ((a + t * dir3 - x0_).norm() <= radius_ && dir3.dot(d0_) > std::cos(15.0 * M_PI / 180.0)) {
          s.p += t * s.d;
          res_.length += t;
          finish(s, TraceStop::Closed);
          return;
        }
      }
      if (best >= remaining) {
        s.p += remaining * s.d;
        res_.length += remaining;
        finish(s, TraceStop::Length);
        return;
      }
      remaining -= best;
      res_.length += best;
      ++res_.crossings;
      if (exitCorner >= 0) {
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        w[exitCorner] = 1.0;
        const int v = F(L.face, exitCorner);
        record(L.toWorld(L.p[exitCorner]), L.face, w, v);
        s.p = L.p[exitCorner];
        if (!passVertex(s, exitCorner)) {
          s.corner = exitCorner;
          finish(s, TraceStop::Boundary, false);
          return;
        }
        continue;
      }
      const int k = exitEdge;
      Eigen::Vector3d w = Eigen::Vector3d::Zero();
      w[k] = 1.0 - bestT;
      w[(k + 1) % 3] = bestT;
      const Eigen::Vector2d x = L.p[k] + bestT * (L.p[(k + 1) % 3] - L.p[k]);
      record(L.toWorld(x), L.face, w, -1);
      const int g = L.adj[k];
      if (g < 0) {
        s.p = x;
        finish(s, TraceStop::Boundary, false);
        return;
      }
      const int kk = L.adj[k] >= 0 ? L.adjEdge[k] : 0;
      s.d = rotate(s.d, L.transport[k]);
      const FaceLayout& Lg = mesh_.slot(g);
      s.p = Lg.p[kk] + (1.0 - bestT) * (Lg.p[(kk + 1) % 3] - Lg.p[kk]);
      s.f = g;
      s.entry = kk;
      s.corner = -1;
    }
  }

  void finish(const State& s, TraceStop why, bool recordEnd = true) {
    const FaceLayout& L = mesh_.slot(s.f);
    const Eigen::Vector3d w = baryOf(L, s.p);
    if (recordEnd) record(L.toWorld(s.p), L.face, w, -1);
    res_.finalPoint = SurfacePoint{L.face, w};
    res_.finalDirection = (s.d.x() * L.ex + s.d.y() * L.ey).normalized();
    res_.stop = why;
  }

 private:
  const SurfaceMesh& mesh_;
  const TraceOptions& opt_;
  TraceResult& res_;
  const long maxSteps_;
  bool closing_ = false;
  Eigen::Vector3d x0_, d0_;
  double radius_ = 0, minLength_ = 0;
};

void checkOptions(const TraceOptions& o) {
  requirePositive(o.length, "length", " (inf: until the trace stops by itself)", true);
  if (o.maxSteps < 0)
    throw InvalidInput("max_steps must be positive, or 0 for the automatic budget (got " + std::to_string(o.maxSteps) +
                       ")");
  if (!(o.closeRadius >= 0) || !std::isfinite(o.closeRadius))
    throw InvalidInput("closeRadius must be >= 0 (0: the mean edge length)");
  requireRange(o.vertexTolerance, 0.0, 0.5, "vertex_tolerance",
               ": the barycentric distance below which a trace snaps to a vertex; 1e-9 is the default");
}

}  // namespace

TraceResult traceGeodesic(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                          const TraceOptions& options) {
  checkOptions(options);
  mesh.checkSurfacePoint(start, "trace start");
  if (!direction.allFinite() || direction.norm() == 0)
    throw InvalidInput("trace direction must be a finite, non-zero vector");
  TraceResult res;
  if (options.recordPath && std::isfinite(options.length)) {
    // About 1.5 crossings per mean edge length on well-shaped meshes; reserving avoids the
    // copies and fresh pages of repeated growth.
    const double perLength = 1.6 / std::max(mesh.meanEdgeLength(), 1e-300);
    const size_t guess = static_cast<size_t>(std::min(options.length * perLength + 16.0, 1e6));
    res.points.reserve(guess);
    res.surfacePoints.reserve(guess);
    res.vertices.reserve(guess);
  }
  Tracer tracer(mesh, options, res);
  State s;
  s.f = start.face;
  const FaceLayout* L = &mesh.layout(s.f);
  Eigen::Vector3d w = start.bary.cwiseMax(0.0);
  w /= w.sum();
  auto project = [&](const FaceLayout& Lf) {
    Eigen::Vector2d d(direction.dot(Lf.ex), direction.dot(Lf.ey));
    return d;
  };
  Eigen::Vector2d d = project(*L);
  if (d.norm() < 1e-9 * direction.norm())
    throw InvalidInput("trace direction is normal to the surface at the start point: give a tangent direction");
  s.d = d.normalized();
  s.p = w[0] * L->p[0] + w[1] * L->p[1] + w[2] * L->p[2];
  const Eigen::Vector3d x0 = mesh.position(SurfacePoint{s.f, w});
  if (options.recordPath) {
    res.points.push_back(x0);
    res.surfacePoints.push_back(SurfacePoint{s.f, w});
    res.vertices.push_back(-1);
  }
  const double eps = 1e-12;
  int zeros = (w[0] < eps) + (w[1] < eps) + (w[2] < eps);
  if (zeros == 2) {
    // Start at a vertex: leave in the fan face whose corner contains the projected direction.
    const int c0 = w[0] >= w[1] && w[0] >= w[2] ? 0 : (w[1] >= w[2] ? 1 : 2);
    const int v = mesh.faces()(s.f, c0);
    res.vertices.back() = options.recordPath ? v : -1;
    auto [f, c] = mesh.vertexFace(v);
    double bestScore = -1e300;
    State bestS = s;
    for (int guard = 0; guard < 1000 && f >= 0; ++guard) {
      const FaceLayout& Lf = mesh.layout(f);
      Eigen::Vector2d df = project(Lf);
      if (df.norm() > 0) {
        df.normalize();
        const Eigen::Vector2d e = (Lf.p[(c + 1) % 3] - Lf.p[c]).normalized();
        const double phi = std::atan2(cross2(e, df), e.dot(df));
        const double alpha = mesh.cornerAngles()(f, c);
        // score: how far inside the corner [0, alpha] the direction lies
        const double score = std::min(phi, alpha - phi);
        if (score > bestScore) {
          bestScore = score;
          bestS.f = f;
          bestS.p = Lf.p[c];
          bestS.d = Eigen::Vector2d(std::cos(std::clamp(phi, 0.0, alpha)), std::sin(std::clamp(phi, 0.0, alpha)));
          bestS.d = rotate(e, bestS.d);
          bestS.corner = c;
          bestS.entry = -1;
        }
      }
      const int ei = (c + 2) % 3;
      const int g = mesh.neighbor(f, ei);
      if (g < 0) break;
      c = mesh.neighborEdge(f, ei);
      f = g;
      if (f == mesh.vertexFace(v).first) break;
    }
    s = bestS;
  } else if (zeros == 1) {
    // Start on an edge: if the direction points out through it, start in the neighbour.
    const int k = (w[0] < eps ? 1 : (w[1] < eps ? 2 : 0));  // edge opposite the zero corner
    const Eigen::Vector2d e = L->p[(k + 1) % 3] - L->p[k];
    if (cross2(s.d, e) > 0) {
      const int g = mesh.neighbor(s.f, k);
      if (g < 0) {
        s.f = mesh.slotOf(s.f);
        tracer.finish(s, TraceStop::Boundary, false);
        return res;
      }
      const int kk = mesh.neighborEdge(s.f, k);
      const double t = w[(k + 1) % 3];
      s.d = rotate(s.d, mesh.edgeTransport(s.f, k));
      const FaceLayout& Lg = mesh.layout(g);
      s.p = Lg.p[kk] + (1.0 - t) * (Lg.p[(kk + 1) % 3] - Lg.p[kk]);
      s.f = g;
      s.entry = kk;
    } else {
      s.entry = k;
    }
  }
  s.f = mesh.slotOf(s.f);  // the tracer walks slots
  if (options.stopWhenClosed) {
    const FaceLayout& Ls = mesh.slot(s.f);
    tracer.closeAt(x0, s.d.x() * Ls.ex + s.d.y() * Ls.ey);
  }
  tracer.run(s);
  return res;
}

std::vector<TraceResult> traceGeodesics(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& starts,
                                        const std::vector<Eigen::Vector3d>& directions, const TraceOptions& options,
                                        int threads, const ProgressCallback& progress) {
  if (starts.size() != directions.size()) {
    std::ostringstream s;
    s << "directions has " << directions.size() << " rows for " << starts.size()
      << " start points: give one direction per start point";
    throw InvalidInput(s.str());
  }
  checkOptions(options);
  requireCount(threads, 0, 256, "threads", " (0: one thread per core)");
  for (size_t i = 0; i < starts.size(); ++i) mesh.checkSurfacePoint(starts[i], "trace start");
  const size_t n = starts.size();
  std::vector<TraceResult> out(n);
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<size_t>(threads, std::max<size_t>(n, 1)));
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  std::mutex errMutex, progressMutex;
  std::string firstError;
  auto work = [&]() {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= n || cancelled) return;
      try {
        out[i] = traceGeodesic(mesh, starts[i], directions[i], options);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(errMutex);
        if (firstError.empty()) firstError = "trace " + std::to_string(i) + ": " + e.what();
        cancelled = true;
        return;
      }
      const size_t d = done.fetch_add(1) + 1;
      if (progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        if (!progress(static_cast<double>(d) / n)) cancelled = true;
      }
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (!firstError.empty()) throw InvalidInput(firstError);
  if (cancelled)
    throw Cancelled("geodesic tracing cancelled after " + std::to_string(done.load()) + " of " + std::to_string(n) +
                    " traces");
  return out;
}

}  // namespace geopat
