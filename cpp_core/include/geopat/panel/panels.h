// Panels along the curves of a geodesic pattern (thesis sections 4.6, 5.1; Pottmann et al. 2010):
// developable strips as sequences of rulings, their exact developments, and their quality
// (gaps and overlaps between neighbours, distance to the reference surface).
#pragma once
#include <Eigen/Core>
#include <array>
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
  /// to and then trimmed, and which is unrolled); empty when the panel was not trimmed. The
  /// centre points of a trimmed panel are those of the whole rulings (beyond an end cut they lie
  /// off the plank).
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

/// A panel cut where it leaves the mesh over its boundary (a point is over the surface when its
/// closest surface point lies below or above it, not beside it): on every ruling, the longest
/// part over the surface is kept (left and right become its ends; centre, fullLeft and fullRight
/// stay the whole ruling's). Where the strip ends at the border it first goes on in the plane of
/// its last quad (up to two widths), so that an oblique border cuts it along the curve where the
/// strip meets it: stations are put wherever one of 9 lines along the strip (t = 0, 1/8, ..., 1
/// across it) crosses the border, so the cut follows the border to within the chord of W / 8.
/// A strip that leaves the surface and comes back is returned as its pieces; an untouched panel
/// is returned as it was (fullLeft empty).
std::vector<Panel> trimToBoundary(const SurfaceMesh& mesh, const Panel& panel);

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
  double length = 0;                  ///< centreline length (equal to the 3D one; trimmed: its part on the plank)
  double centrelineDeviation = 0;     ///< largest distance of the centreline from its chord, / its length
  double lengthError = 0;             ///< largest relative change of a boundary or centreline length
  double minWidth = 0, maxWidth = 0;  ///< width across the centreline, left to right (trimmed: before the cut)
  double gaussianCurvature = 0;       ///< stripGaussianCurvature of the 3D strip it was unrolled from
  /// Where each end cut meets the plank's long edges: the indices of left and right (start left,
  /// start right, end left, end right). A ruling's cut has both at one index; a cut along an
  /// oblique border runs from left[startLeft] back along the left points, across to the right and
  /// on to right[startRight] (the first points of each edge not cut by the border).
  std::array<int, 4> endCorners{0, 0, 0, 0};
};

/// The exact development of a panel (its triangulation L-C-R unfolded triangle by triangle; a
/// trimmed panel's whole strip, each cut end at its parameter along its ruling's image).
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
  std::vector<double> perRuling;  ///< the largest of the five, ruling by ruling
};
SurfaceDeviation distanceToSurface(const SurfaceMesh& mesh, const Panel& panel);

}  // namespace geopat
