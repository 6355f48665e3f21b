// Geodesic vector fields (Pottmann et al. 2010; thesis section 4.5): a unit vector per face that
// is tangent to a family of geodesics, measured on each pair of adjacent faces after transport
// across their shared edge; its integration into a scalar whose level sets follow it; and the
// segmentation of a surface into patches that one family of geodesics can cover.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/pattern/initial_fields.h"
#include "geopat/pattern/level_set.h"

namespace geopat {

struct VectorFieldOptions {
  /// Weight of the smoothness of the spread (how fast the family's spacing changes) between
  /// adjacent faces: a spread difference Delta s between neighbours a distance |d| apart weighs like
  /// a geodesic error of smoothness D Delta s (D the bounding box diagonal), whatever the mesh's
  /// resolution.
  double smoothness = 5e-4;
  /// Weight that keeps each vector near its initial direction (picks the family nearest to the
  /// user's choice; a parallel family is otherwise free to turn as a whole): a deviation of a
  /// radians weighs like a geodesic-curvature error of anchor a / D. Larger values bend the field
  /// off the geodesics towards the start (at 1, spreads of over 100 at single faces on a monkey
  /// saddle); smaller ones leave the family's choice weakly determined (slower convergence).
  double anchor = 0.1;
  /// Weight that holds the spread near 0 where the geodesic terms barely determine it (a spread
  /// s weighs like a geodesic-curvature error of spreadDamping s). It also favours families that
  /// spread less: at 0.01 the spread on a cone was 5 % short of 1 / (distance to the apex), at
  /// 0.001 it is within 0.4 %.
  double spreadDamping = 1e-3;
  /// Jumps of the spread (1/length) above this are smoothed robustly (0: half the inverse of the
  /// bounding box diagonal), so that the spread can jump at a crease.
  double spreadJumpScale = 0;
  int maxIterations = 200;
  /// Converged when an iteration lowers the objective by less than this fraction of it (within
  /// 5e-4 of its minimum on the monkey saddles of the bench, from 3,600 to 100,000 vertices).
  double relativeTolerance = 1e-4;
  /// Above this many faces the field starts from its solution on a coarser mesh (see
  /// geodesicVectorField; decimated, to a coarseFactor-th of the vertices), interpolated linearly:
  /// the weights make the minimiser independent of the resolution, so the fine solve only
  /// corrects it (`make bench`, "vector field" table). It keeps a decimated mesh above 1,250
  /// vertices (at 625 the coarse start cost iterations). 0: always from the given directions.
  int coarseStartAbove = 40'000;
  static constexpr int coarseFactor = 16;
  ProgressCallback progress;
};

/// The field, per face: angle in the face's 2D frame (FaceLayout ex, ey), 3D unit vector, and
/// spread s (the field turns at rate s across itself: v(x) = v_f rotated by s <x - c_f, J v_f>;
/// s = 0 for a parallel family, the Jacobi field's w'/w in general).
struct GeodesicVectorField {
  Eigen::VectorXd angle;
  Eigen::MatrixX3d vectors;
  Eigen::VectorXd spread;
  /// Per interior edge (f < g, the faces it joins): the residual of the linear model
  /// v_g = v_f + (turn by s across the field) + r_e after transport, radians.
  std::vector<int> edgeFaceA, edgeFaceB;
  Eigen::VectorXd edgeResidual;
  double initialResidual = 0, finalResidual = 0;  ///< Q = sum_e length_e r_e^2
  int iterations = 0;
  int coarseIterations = 0;  ///< the iterations of the coarse start's solves (all levels)
  double objective = 0;  ///< the minimised sum of all the residuals' squares, at the end
};

/// Optimises a geodesic vector field from initial per-face directions (3D, projected onto each face).
/// Above options.coarseStartAbove faces it starts from the field on `coarse`, a coarser mesh of
/// the same surface (a tessellation at a few times the edge length: the caller that has the exact
/// surface makes one in a fraction of the time), or, when that is null, on the mesh decimated by
/// OpenMesh (4.0-4.2 s at 100k vertices, `geopat_bench_level_set vector-field`, dec_s).
GeodesicVectorField geodesicVectorField(const SurfaceMesh& mesh, const Eigen::MatrixX3d& initial,
                                        const VectorFieldOptions& options = {},
                                        const SurfaceMesh* coarse = nullptr);

/// Per face, the direction d projected onto the face's plane (the user's direction as a start).
Eigen::MatrixX3d projectedDirections(const SurfaceMesh& mesh, const Eigen::Vector3d& d);

/// phi minimising sum_f area(f) |grad phi - (n_f x v_f) / W|^2 (phi = 0 at the first vertex):
/// its gradient is the field turned by 90 degrees, so its level sets phi = k follow the field at
/// spacing W wherever one family can keep that spacing.
Eigen::VectorXd integrateField(const SurfaceMesh& mesh, const Eigen::MatrixX3d& vectors, double width);

/// The vertices around which the field turns by a non-zero multiple of 2 pi (after the angle
/// defect is taken off): its singularities.
std::vector<int> fieldSingularities(const SurfaceMesh& mesh, const GeodesicVectorField& field);

struct SegmentationOptions {
  double width = 1.0;               ///< W of the patterns the patches will get
  double tolerance = 0.05;          ///< epsilon: relative spacing drift allowed over one width
  double residualTolerance = 0.05;  ///< radians: larger edge residuals cut
  double minPatchFraction = 0.02;   ///< patches smaller than this share of the faces are merged
};

struct Segmentation {
  std::vector<int> patch;  ///< per face, its patch in [0, count)
  int count = 0;
  std::vector<int> singularities;  ///< vertices (their faces are cut apart)
  int cutEdges = 0;
};

/// Cuts the surface where one family of geodesics no longer fits: where the field's residual is
/// above the tolerance, where its spread jumps (spacing drift over one width above epsilon: a
/// crease, or a change of family) and around singularities. Small patches are merged into the
/// neighbour they share the longest boundary with.
Segmentation segmentSurface(const SurfaceMesh& mesh, const GeodesicVectorField& field,
                            const SegmentationOptions& options = {});

struct PatchPattern {
  std::vector<int> faces;      ///< faces of the patch in the whole mesh
  SurfaceMesh mesh;            ///< the patch as a mesh (with the parameters and the exact surface)
  std::vector<int> vertexMap;  ///< its vertices' indices in the whole mesh
  LevelSetResult pattern;      ///< its level-set pattern, started from the integrated field
};

/// A patch's levels (pattern.levels[0]) with their faces numbered in the whole mesh.
std::vector<std::vector<MeshCurve>> levelsInWholeMesh(const PatchPattern& patch);

/// A level-set pattern on every patch, each started from the field integrated on the patch.
/// options.progress, when set, reports the whole: each patch its share of the faces.
std::vector<PatchPattern> patchPatterns(const SurfaceMesh& mesh, const GeodesicVectorField& field,
                                        const Segmentation& segmentation, const LevelSetOptions& options);

/// The segmented level-set method, start to end: the field from `direction` (projected on every
/// face), the segmentation, and a level-set pattern per patch. `progress`, when set, reports the
/// whole (the field to 0.3, then the patches by their share of the faces; it replaces the
/// options' own callbacks) and cancels in either stage. `coarse`: see geodesicVectorField.
struct SegmentedLevelSet {
  GeodesicVectorField field;
  Segmentation segmentation;
  std::vector<PatchPattern> patches;
};
SegmentedLevelSet segmentedLevelSet(const SurfaceMesh& mesh, const Eigen::Vector3d& direction,
                                    const VectorFieldOptions& fieldOptions, const SegmentationOptions& segmentOptions,
                                    const LevelSetOptions& levelSetOptions, const ProgressCallback& progress = {},
                                    const SurfaceMesh* coarse = nullptr);

}  // namespace geopat
