// Panels along the curves of a geodesic pattern (thesis sections 4.6, 5.1; Pottmann et al. 2010):
// developable strips as sequences of rulings, their exact developments, and their quality
// (gaps and overlaps between neighbours, distance to the reference surface).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/pattern/spacing.h"

namespace geopat {

struct PanelOptions {
  double width = 1.0;  ///< d: the panel width (binormal method)
  /// Rulings closer than this to the curve's tangent (radians) are capped (binormal method: their
  /// length limited to d / 2 / sin of it) or dropped (tangent-developable method).
  double minRulingAngle = 20.0 * M_PI / 180;
  /// Arc-length spacing of the rulings (0: twice the mesh's mean edge length).
  double spacing = 0;
  bool exact = true;  ///< curve points and normals on the exact surface when the mesh has one
  /// Cut every ruling where it leaves the surface over its border (the plank ends follow the
  /// border; the quads stay planar, the development loses its rectangle there).
  bool trimToBoundary = false;
};

/// A developable strip: rulings left[i] - centre[i] - right[i] (one straight line each) along
/// its centreline; "left" is the side of u = n x T. Consecutive rulings span planar quads.
struct Panel {
  std::vector<double> s;  ///< arc length of the centre points
  std::vector<Eigen::Vector3d> centre, left, right;
  std::vector<double> rulingAngle;  ///< angle of each ruling to the tangent, radians
  std::vector<int> capped;          ///< binormal method: the rulings capped
  /// Binormal method: largest distance between the panel's centreline (the strip's geodesic,
  /// straight when unrolled) and the pattern curve it was built on.
  double centreOffset = 0;
  /// After trimToBoundary: the rulings' ends before the cut (the smooth strip a face is fitted
  /// to and then trimmed); empty when the panel was not trimmed.
  std::vector<Eigen::Vector3d> fullLeft, fullRight;
  /// Quads i (between rulings i and i+1) whose rulings cross inside the panel: the developable's
  /// edge of regression runs through it there (a fold: narrow the panel or split the pattern).
  std::vector<int> regression;
  /// Largest distance of a quad's corner from the plane of the other three, / the quad's diagonal.
  double maxTwist = 0;
  /// The index of the pattern curve it follows (in the curves given to the method).
  int curve = 0;
};

/// A panel from its rulings' centre, left and right ends (one row each), checked: the three of
/// the same length (at least two rulings), finite; s (arc length of the centre points) computed
/// when empty; fullLeft and fullRight (a trimmed panel's uncut ends) empty or one per ruling.
Panel makePanel(std::vector<Eigen::Vector3d> centre, std::vector<Eigen::Vector3d> left,
                std::vector<Eigen::Vector3d> right, std::vector<double> s = {},
                std::vector<Eigen::Vector3d> fullLeft = {}, std::vector<Eigen::Vector3d> fullRight = {});

/// Cuts each ruling of a panel where it leaves the mesh over the boundary (a point is over the
/// surface when its closest surface point lies below or above it, not beside it). Rulings whose
/// centre is not over the surface, or left with no length, are dropped. Returns how many
/// rulings were cut or dropped.
int trimToBoundary(const SurfaceMesh& mesh, Panel& panel);

/// The binormal method: the rectifying developable of the curve (the tangent planes' envelope
/// along it: rulings along the Darboux direction kappa_n u - tau_g T, i.e. tau T + kappa B for a
/// geodesic) as planar quads; the centreline is the strip's geodesic nearest to the curve (a
/// straight line when unrolled, centreOffset away from the curve at most) and the panel reaches
/// d/2 to either side of it, so that its development is a d-wide rectangle. Where a ruling turns
/// within minRulingAngle of the tangent (near an inflection of the normal curvature) the panel
/// is split: the pieces are returned in order along the curve and the centre points of the
/// rulings left out go to splitAt. A ruling of a piece whose angle to the straightened
/// centreline falls below the limit is capped (its length limited) and listed in `capped`.
std::vector<Panel> binormalPanels(const SurfaceMesh& mesh, const MeshCurve& curve, const PanelOptions& options,
                                  std::vector<Eigen::Vector3d>* splitAt = nullptr);

/// The panels of a whole pattern, in order along each curve and curve after curve (each panel's
/// `curve` is its curve's index), and the centre points of the rulings left out where they split.
struct PanelSet {
  std::vector<Panel> panels;
  std::vector<Eigen::Vector3d> splits;
};

/// The binormal method along every curve of a pattern.
PanelSet binormalPanels(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves, const PanelOptions& options);

/// Thesis Algorithm 5: from a pattern traced at W/2 (curves ordered across the surface), the
/// tangent developables of the even curves, each ruling trimmed at its points closest to the odd
/// neighbours. Rulings within minRulingAngle of the tangent are dropped and the strip is split
/// there (so every panel returned is a strip of planar quads). options.width: W (a border
/// panel without a neighbour on one side mirrors the other side, or takes W/4).
std::vector<Panel> tangentDevelopablePanels(const SurfaceMesh& mesh, const std::vector<MeshCurve>& halfWidthCurves,
                                            const PanelOptions& options);

/// A panel unrolled into the plane: the same rulings, centreline from the origin along +x.
struct FlatPanel {
  std::vector<Eigen::Vector2d> centre, left, right;
  double length = 0;                  ///< centreline length (equal to the 3D one)
  double centrelineDeviation = 0;     ///< largest distance of the centreline from its chord, / its length
  double lengthError = 0;             ///< largest relative change of a boundary or centreline length
  double minWidth = 0, maxWidth = 0;  ///< width across the centreline, left to right
  double gaussianCurvature = 0;       ///< stripGaussianCurvature of the 3D strip it was unrolled from
};

/// The exact development of a panel (its triangulation L-C-R unfolded triangle by triangle).
FlatPanel unroll(const Panel& panel);

/// Largest |2 pi - angle sum| over the centre vertices of the panel's triangulation (zero for a
/// developable strip).
double stripGaussianCurvature(const Panel& panel);

/// Gap between the facing boundaries of two neighbouring panels (a's side facing b): at each
/// ruling end of a alongside b (its closest point on b's boundary not beyond b's ends, neither
/// end cut at the surface's border), the distance to b's boundary, a gap where they part, an
/// overlap where b's strip covers it.
struct PanelGap {
  double maxGap = 0;                                ///< largest gap width (0 if none)
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< where it is (on a's boundary)
  double gapArea = 0, overlapArea = 0;
  double maxOverlap = 0;  ///< largest overlap width
  int alongside = 0;      ///< ruling ends of a measured (alongside b): 0 when the panels do not face each other
};
PanelGap measureGap(const Panel& a, const Panel& b);

/// Distance of points on the panel (five per ruling) to the reference mesh, along the normal at
/// the closest point (where a panel overhangs the surface's border, its offset, not the overhang).
struct SurfaceDeviation {
  double max = 0, mean = 0;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
};
SurfaceDeviation distanceToSurface(const SurfaceMesh& mesh, const Panel& panel);

}  // namespace geopat
