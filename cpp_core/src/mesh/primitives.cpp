#include "geopat/mesh/primitives.h"

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "geopat/core/error.h"

namespace geopat {
namespace {

// Divisions: from `least` up to what requireCells then bounds.
void requireDivisions(int n, int least, const char* name) { requireCount(n, least, 1'000'000'000, name); }
// n x m cells make 2 n m triangles: refused before anything is allocated past 20 million (and
// before n m overflows an int).
void requireCells(int n, int m) {
  const long long cells = static_cast<long long>(n) * m;
  if (cells > 10'000'000)
    throw InvalidInput("a mesh of " + std::to_string(n) + " x " + std::to_string(m) + " cells would have " +
                       std::to_string(2 * cells) + " triangles, more than 20,000,000: use fewer divisions");
}

// A grid of (n+1) x (m+1) points; `wrapU` welds column n to column 0.
SurfaceMesh gridSurface(int n, int m, bool wrapU, bool alternate,
                        const std::function<Eigen::Vector3d(double, double)>& at) {
  requireCells(n, m);
  const int cols = wrapU ? n : n + 1;
  Eigen::MatrixX3d V((m + 1) * cols, 3);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < cols; ++i) V.row(j * cols + i) = at(double(i) / n, double(j) / m);
  Eigen::MatrixX3i F(2 * n * m, 3);
  auto id = [&](int i, int j) { return j * cols + (i % cols); };
  int t = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (alternate && (i + j) % 2) {
        F.row(t++) << a, b, d;
        F.row(t++) << b, c, d;
      } else {
        F.row(t++) << a, b, c;
        F.row(t++) << a, c, d;
      }
    }
  return SurfaceMesh(V, F);
}

}  // namespace

SurfaceMesh makeGrid(int nx, int ny, double sx, double sy) {
  requireDivisions(nx, 1, "nx");
  requireDivisions(ny, 1, "ny");
  requirePositive(sx, "sx");
  requirePositive(sy, "sy");
  return gridSurface(nx, ny, false, false, [&](double u, double v) { return Eigen::Vector3d(u * sx, v * sy, 0); });
}

SurfaceMesh makeCylinder(double r, double h, int n, int m) {
  requirePositive(r, "r");
  requirePositive(h, "h");
  requireDivisions(n, 3, "n");
  requireDivisions(m, 1, "m");
  return gridSurface(n, m, true, false, [&](double u, double v) {
    return Eigen::Vector3d(r * std::cos(2 * M_PI * u), r * std::sin(2 * M_PI * u), v * h);
  });
}

SurfaceMesh makeCone(double r0, double r1, double h, int n, int m) {
  requirePositive(r0, "r0");
  requirePositive(r1, "r1");
  requirePositive(h, "h");
  requireDivisions(n, 3, "n");
  requireDivisions(m, 1, "m");
  return gridSurface(n, m, true, false, [&](double u, double v) {
    const double r = r0 + (r1 - r0) * v;
    return Eigen::Vector3d(r * std::cos(2 * M_PI * u), r * std::sin(2 * M_PI * u), v * h);
  });
}

SurfaceMesh makeTorus(double R, double r, int n, int m) {
  requirePositive(R, "R");
  requirePositive(r, "r");
  if (!(r < R)) {
    std::ostringstream msg;
    msg << "the minor radius r must be smaller than the major radius R (got r = " << r << ", R = " << R
        << "): swap them or make r smaller";
    throw InvalidInput(msg.str());
  }
  requireDivisions(n, 3, "n");
  requireDivisions(m, 3, "m");
  requireCells(n, m);
  // Wrap both directions: build on an (n x m) periodic grid.
  Eigen::MatrixX3d V(n * m, 3);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      V.row(j * n + i) << (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b);
    }
  Eigen::MatrixX3i F(2 * n * m, 3);
  int t = 0;
  auto id = [&](int i, int j) { return (j % m) * n + (i % n); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      F.row(t++) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
      F.row(t++) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
    }
  return SurfaceMesh(V, F);
}

SurfaceMesh makeSaddle(double a, double c, int n) {
  requirePositive(a, "a");
  requirePositive(c, "c");
  requireDivisions(n, 1, "n");
  return gridSurface(n, n, false, true, [&](double u, double v) {
    const double x = -a + 2 * a * u, y = -a + 2 * a * v;
    return Eigen::Vector3d(x, y, (x * x - y * y) / (2 * c));
  });
}

SurfaceMesh makeMonkeySaddle(double a, int n) {
  requirePositive(a, "a");
  requireDivisions(n, 1, "n");
  return gridSurface(n, n, false, false, [&](double u, double v) {
    const double x = -a + 2 * a * u, y = -a + 2 * a * v;
    return Eigen::Vector3d(x, y, (x * x * x - 3 * x * y * y) / (a * a));
  });
}

SurfaceMesh makeIcosphere(double r, int level) {
  requirePositive(r, "r");
  requireCount(level, 0, 8, "level", ": level 8 has 1,310,720 triangles");
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> V = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                                    {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (auto& v : V) v.normalize();
  std::vector<Eigen::Vector3i> F = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      V.push_back((V[a] + V[b]).normalized());
      return mid[key] = static_cast<int>(V.size()) - 1;
    };
    std::vector<Eigen::Vector3i> G;
    G.reserve(4 * F.size());
    for (const auto& f : F) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      G.emplace_back(f[0], a, c);
      G.emplace_back(f[1], b, a);
      G.emplace_back(f[2], c, b);
      G.emplace_back(a, b, c);
    }
    F.swap(G);
  }
  Eigen::MatrixX3d VM(V.size(), 3);
  for (size_t i = 0; i < V.size(); ++i) VM.row(i) = r * V[i];
  Eigen::MatrixX3i FM(F.size(), 3);
  for (size_t i = 0; i < F.size(); ++i) FM.row(i) = F[i];
  return SurfaceMesh(VM, FM);
}

}  // namespace geopat
