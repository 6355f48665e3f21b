#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "geopat/core/error.h"
#include "geopat/pattern/vector_field.h"

namespace geopat {
namespace {

void checkOptions(const SegmentationOptions& o) {
  requirePositive(o.width, "width", ": the spacing W of the curves, in the mesh's units");
  requirePositive(o.tolerance, "tolerance", ": the spacing's allowed deviation, as a fraction of the width");
  requirePositive(o.residualTolerance, "residual_tolerance", ", as a fraction of the width");
}

}  // namespace

Segmentation segmentSurface(const SurfaceMesh& mesh, const GeodesicVectorField& field, const SegmentationOptions& o) {
  checkOptions(o);
  const int nf = mesh.numFaces();
  const auto& F = mesh.faces();
  Segmentation seg;
  seg.singularities = fieldSingularities(mesh, field);
  std::vector<char> singularFace(nf, 0);
  {
    std::vector<char> sv(mesh.numVertices(), 0);
    for (int v : seg.singularities) sv[v] = 1;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        if (sv[F(f, k)]) singularFace[f] = 1;
  }
  // union-find over the faces across the edges that are not cut
  std::vector<int> parent(nf);
  for (int f = 0; f < nf; ++f) parent[f] = f;
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (Eigen::Index e = 0; e < field.edgeResidual.size(); ++e) {
    const int a = field.edgeFaceA[e], b = field.edgeFaceB[e];
    const bool cut = std::abs(field.edgeResidual[e]) > o.residualTolerance ||
                     std::abs(field.spread[a] - field.spread[b]) * o.width > o.tolerance ||
                     (singularFace[a] != singularFace[b]);
    if (cut) {
      ++seg.cutEdges;
      continue;
    }
    parent[find(a)] = find(b);
  }
  // merge small patches into the neighbour with the longest shared boundary, smallest first
  const int minFaces = std::max(1, static_cast<int>(o.minPatchFraction * nf));
  for (int pass = 0; pass < 100; ++pass) {
    std::map<int, int> size;
    for (int f = 0; f < nf; ++f) ++size[find(f)];
    int smallest = -1;
    for (const auto& [root, n] : size)
      if (n < minFaces && (smallest < 0 || n < size[smallest])) smallest = root;
    if (smallest < 0 || size.size() == 1) break;
    std::map<int, double> shared;
    for (int f = 0; f < nf; ++f) {
      if (find(f) != smallest) continue;
      for (int k = 0; k < 3; ++k) {
        const int g = mesh.neighbor(f, k);
        if (g >= 0 && find(g) != smallest) {
          const FaceLayout& L = mesh.layout(f);
          shared[find(g)] += (L.p[(k + 1) % 3] - L.p[k]).norm();
        }
      }
    }
    if (shared.empty()) break;  // an island: its own component of the mesh
    int best = shared.begin()->first;
    for (const auto& [root, len] : shared)
      if (len > shared[best]) best = root;
    parent[smallest] = best;
  }
  // smooth the cut lines: a face whose neighbours are mostly in one other patch joins it (the
  // spread is a least-squares estimate, least certain at the ends of a cut)
  std::vector<int> root(nf);
  for (int f = 0; f < nf; ++f) root[f] = find(f);
  for (int pass = 0; pass < 3; ++pass) {
    int changed = 0;
    for (int f = 0; f < nf; ++f) {
      int other = -1, nOther = 0, nOwn = 0;
      for (int k = 0; k < 3; ++k) {
        const int g = mesh.neighbor(f, k);
        if (g < 0) continue;
        if (root[g] == root[f])
          ++nOwn;
        else if (other < 0 || root[g] == other)
          other = root[g], ++nOther;
      }
      if (nOther > nOwn) root[f] = other, ++changed;
    }
    if (!changed) break;
  }
  std::map<int, int> index;
  seg.patch.resize(nf);
  for (int f = 0; f < nf; ++f) {
    auto it = index.find(root[f]);
    if (it == index.end()) it = index.emplace(root[f], static_cast<int>(index.size())).first;
    seg.patch[f] = it->second;
  }
  seg.count = static_cast<int>(index.size());
  return seg;
}

std::vector<PatchPattern> patchPatterns(const SurfaceMesh& mesh, const GeodesicVectorField& field,
                                        const Segmentation& segmentation, const LevelSetOptions& options) {
  if (static_cast<int>(segmentation.patch.size()) != mesh.numFaces())
    throw InvalidInput("the segmentation is of another mesh");
  std::vector<std::vector<int>> faces(segmentation.count);
  for (int f = 0; f < mesh.numFaces(); ++f) faces[segmentation.patch[f]].push_back(f);
  std::vector<PatchPattern> out;
  double done = 0;  // share of the faces in the patches before p
  for (int p = 0; p < segmentation.count; ++p) {
    const double share = double(faces[p].size()) / mesh.numFaces(), before = done;
    done += share;
    LevelSetOptions patchOptions = options;
    patchOptions.progress = progressWithin(options.progress, before, before + share);
    std::vector<int> vertexMap;
    SurfaceMesh sub = mesh.submesh(faces[p], &vertexMap);
    PatchPattern pp{faces[p], std::move(sub), std::move(vertexMap), {}};
    if (!(options.width <= pp.mesh.boundingBoxDiagonal())) {
      // a patch smaller than W holds no two curves: it gets no pattern (stop NotRun, no levels)
      // instead of the whole segmentation being refused
      pp.pattern.stop = PatternStop::NotRun;
      out.push_back(std::move(pp));
      continue;
    }
    Eigen::MatrixX3d vec(faces[p].size(), 3);
    for (size_t i = 0; i < faces[p].size(); ++i) vec.row(i) = field.vectors.row(faces[p][i]);
    const Eigen::VectorXd phi0 = integrateField(pp.mesh, vec, options.width);
    pp.pattern = levelSetPattern(pp.mesh, phi0, patchOptions);
    out.push_back(std::move(pp));
  }
  return out;
}

SegmentedLevelSet segmentedLevelSet(const SurfaceMesh& mesh, const Eigen::Vector3d& direction,
                                    const VectorFieldOptions& fieldOptions, const SegmentationOptions& segmentOptions,
                                    const LevelSetOptions& levelSetOptions, const ProgressCallback& progress,
                                    const SurfaceMesh* coarse) {
  checkOptions(segmentOptions);
  if (!direction.allFinite() || !(direction.norm() > 0)) {
    std::ostringstream s;
    s << "direction must be a finite, non-zero 3D vector (got " << direction.transpose()
      << "): the curves' mean direction across the surface";
    throw InvalidInput(s.str());
  }
  requireCount(levelSetOptions.maxIterations, 1, 1'000'000, "max_iterations");
  SegmentedLevelSet out;
  VectorFieldOptions fo = fieldOptions;
  LevelSetOptions lo = levelSetOptions;
  constexpr double fieldShare = 0.3;
  if (progress) {
    fo.progress = progressWithin(progress, 0, fieldShare);
    lo.progress = progressWithin(progress, fieldShare, 1);
  }
  out.field = geodesicVectorField(mesh, projectedDirections(mesh, direction), fo, coarse);
  out.segmentation = segmentSurface(mesh, out.field, segmentOptions);
  if (progress && !progress(fieldShare)) throw Cancelled("segmented level set cancelled");
  out.patches = patchPatterns(mesh, out.field, out.segmentation, lo);
  return out;
}

std::vector<std::vector<MeshCurve>> levelsInWholeMesh(const PatchPattern& patch) {
  std::vector<std::vector<MeshCurve>> out;
  if (patch.pattern.levels.empty()) return out;
  out = patch.pattern.levels[0];
  for (auto& level : out)
    for (MeshCurve& c : level)
      for (SurfacePoint& p : c.points) p.face = patch.faces[p.face];
  return out;
}

}  // namespace geopat
