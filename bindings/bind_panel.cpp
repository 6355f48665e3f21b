// Python bindings: panels along pattern curves, their developments, gaps and offsets.
#include "conversions.h"

namespace geopat::bind {

void bindPanel(py::module_& m) {
  m.def(
      "binormal_panels",
      [](const SurfaceMesh& mesh, const py::list& curves, double width, double minRulingAngle, double spacing,
         bool trim) {
        const auto cs = curvesOf(mesh, curves);
        const PanelOptions o = panelOptions(width, minRulingAngle, spacing, trim);
        std::vector<std::vector<Panel>> ps;
        std::vector<Eigen::Vector3d> splits;
        {
          py::gil_scoped_release nogil;
          for (const auto& c : cs) ps.push_back(binormalPanels(mesh, c, o, &splits));
        }
        py::list out;
        for (size_t k = 0; k < ps.size(); ++k)
          for (const auto& p : ps[k]) {
            py::dict d = panelDict(p);
            d["curve"] = static_cast<int>(k);
            out.append(d);
          }
        py::dict res;
        res["panels"] = out;
        res["splits"] = rows(splits);
        return res;
      },
      py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("min_ruling_angle") = 20.0 * M_PI / 180,
      py::arg("spacing") = 0.0, py::arg("trim") = false,
      "The binormal method along each curve ((faces, barycentric)), width `width`: a dict with panels (each\n"
      "a dict: s, centre, left, right, ruling_angle, capped, regression, max_twist, centre_offset, curve)\n"
      "and splits (N x 3: centre points of rulings left out, within min_ruling_angle of the tangent).\n"
      "trim: cut the rulings where they leave the surface over its border.");
  m.def(
      "tangent_developable_panels",
      [](const SurfaceMesh& mesh, const py::list& curves, double width, double minRulingAngle, double spacing,
         bool trim) {
        const auto cs = curvesOf(mesh, curves);
        const PanelOptions o = panelOptions(width, minRulingAngle, spacing, trim);
        std::vector<Panel> ps;
        {
          py::gil_scoped_release nogil;
          ps = tangentDevelopablePanels(mesh, cs, o);
        }
        py::list out;
        for (const auto& p : ps) out.append(panelDict(p));
        py::dict res;
        res["panels"] = out;
        res["splits"] = RowMatX3d(0, 3);
        return res;
      },
      py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("min_ruling_angle") = 20.0 * M_PI / 180,
      py::arg("spacing") = 0.0, py::arg("trim") = false,
      "Thesis Algorithm 5 on curves traced at width / 2: panels along the even curves trimmed at the odd\n"
      "ones (strips split where near-tangent rulings are dropped). Returns a dict with panels and splits.");
  m.def(
      "unroll_panel",
      [](const py::dict& panel) {
        const Panel p = panelOf(panel);
        const FlatPanel f = unroll(p);
        py::dict d;
        auto rows2 = [](const std::vector<Eigen::Vector2d>& v) {
          Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> m(v.size(), 2);
          for (size_t i = 0; i < v.size(); ++i) m.row(i) = v[i].transpose();
          return m;
        };
        d["centre"] = rows2(f.centre);
        d["left"] = rows2(f.left);
        d["right"] = rows2(f.right);
        d["length"] = f.length;
        d["centreline_deviation"] = f.centrelineDeviation;
        d["length_error"] = f.lengthError;
        d["min_width"] = f.minWidth;
        d["max_width"] = f.maxWidth;
        d["gaussian_curvature"] = stripGaussianCurvature(p);
        return d;
      },
      py::arg("panel"),
      "The exact development of a panel dict: centre, left, right (N x 2), length, "
      "centreline_deviation, length_error, min_width, max_width, gaussian_curvature (of the 3D strip).");
  m.def(
      "panel_gap",
      [](const py::dict& a, const py::dict& b) {
        const PanelGap g = measureGap(panelOf(a), panelOf(b));
        py::dict d;
        d["max_gap"] = g.maxGap;
        d["where"] = g.where;
        d["gap_area"] = g.gapArea;
        d["overlap_area"] = g.overlapArea;
        d["max_overlap"] = g.maxOverlap;
        return d;
      },
      py::arg("a"), py::arg("b"), "Gap and overlap between the facing boundaries of two neighbouring panels.");
  m.def(
      "panel_surface_distance",
      [](const SurfaceMesh& mesh, const py::dict& panel) {
        const SurfaceDeviation d = distanceToSurface(mesh, panelOf(panel));
        return py::make_tuple(d.max, d.mean, d.where);
      },
      py::arg("mesh"), py::arg("panel"), "(max, mean, where) distance of the panel to the mesh.");
}

}  // namespace geopat::bind
