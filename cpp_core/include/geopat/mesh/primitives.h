// Analytic surfaces as meshes, for tests, benchmarks and examples. Their geodesics are known.
#pragma once
#include "geopat/mesh/surface_mesh.h"

namespace geopat {

/// Planar grid on [0, sx] x [0, sy] (z = 0) with nx x ny squares, each split along the
/// diagonal from (i, j) to (i+1, j+1), so that lines of slope ±1... pass through vertices.
SurfaceMesh makeGrid(int nx, int ny, double sx, double sy);

/// Open cylinder x² + y² = r², 0 <= z <= h: n segments around (seam welded), m along.
SurfaceMesh makeCylinder(double r, double h, int n, int m);

/// Truncated cone around z: radius r0 at z = 0 to r1 at z = h (r0 != r1, both > 0).
SurfaceMesh makeCone(double r0, double r1, double h, int n, int m);

/// Sphere of radius r: an icosahedron subdivided `level` times (20·4^level triangles),
/// vertices projected onto the sphere.
SurfaceMesh makeIcosphere(double r, int level);

/// Torus with major radius R and minor radius r, n x m quads split in two.
SurfaceMesh makeTorus(double R, double r, int n, int m);

/// Hyperbolic paraboloid z = (x² - y²) / (2c) over [-a, a]², n x n quads split in two
/// with alternating diagonals.
SurfaceMesh makeSaddle(double a, double c, int n);

/// Monkey saddle z = (x³ - 3 x y²) / a² over [-a, a]², n x n quads split in two the same way
/// ((n + 1)² vertices; K < 0 but at the flat point at the middle).
SurfaceMesh makeMonkeySaddle(double a, int n);

}  // namespace geopat
