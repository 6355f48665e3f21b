// Python bindings: panels along pattern curves, their developments, gaps and offsets.
#include "conversions.h"

namespace geopat::bind {

namespace {

std::vector<Eigen::Vector3d> optionalPoints(const std::optional<RowMatX3d>& m) {
  return m ? points3(*m) : std::vector<Eigen::Vector3d>{};
}

void bindPanelResults(py::module_& m) {
  py::class_<Panel> panel(m, "Panel",
                          "A developable strip of planar quads: its rulings' centre, left and right ends (N x 3).");
  panel.def(py::init([](const RowMatX3d& centre, const RowMatX3d& left, const RowMatX3d& right,
                        const std::optional<Eigen::VectorXd>& s, const std::optional<RowMatX3d>& fullLeft,
                        const std::optional<RowMatX3d>& fullRight) {
              std::vector<double> arc;
              if (s) arc.assign(s->data(), s->data() + s->size());
              return makePanel(points3(centre), points3(left), points3(right), std::move(arc), optionalPoints(fullLeft),
                               optionalPoints(fullRight));
            }),
            py::arg("centre"), py::arg("left"), py::arg("right"), py::arg("s") = py::none(),
            py::arg("full_left") = py::none(), py::arg("full_right") = py::none(),
            "A panel from its rulings (checked; s, the centre's arc length, computed when left out).");
  field(panel, "s", &Panel::s, "arc length of the centre points");
  field(panel, "centre", &Panel::centre, "centre points of the rulings (N x 3)");
  field(panel, "left", &Panel::left, "left ends (N x 3)");
  field(panel, "right", &Panel::right, "right ends (N x 3)");
  field(panel, "ruling_angle", &Panel::rulingAngle, "angle of each ruling to the tangent, radians");
  field(panel, "capped", &Panel::capped, "rulings whose length was limited (binormal method)");
  field(panel, "regression", &Panel::regression, "quads the edge of regression runs through (a fold)");
  field(panel, "full_left", &Panel::fullLeft, "a trimmed panel's left ends before the cut (empty: not trimmed)");
  field(panel, "full_right", &Panel::fullRight, "a trimmed panel's right ends before the cut");
  panel
      .def_property_readonly(
          "trimmed", [](const Panel& p) { return !p.fullLeft.empty(); }, "cut at the border")
      .def_readonly("max_twist", &Panel::maxTwist, "largest quad non-planarity / the quad's diagonal")
      .def_readonly("centre_offset", &Panel::centreOffset, "largest distance of the centreline from the curve")
      .def_readwrite("curve", &Panel::curve,
                     "index of the pattern curve it follows (border rows: before the first, -1, -2, ...; after the "
                     "last, n, n + 1, ...)")
      .def("__len__", [](const Panel& p) { return p.centre.size(); })
      .def("__repr__", [](const Panel& p) {
        return "<geopat.Panel " + std::to_string(p.centre.size()) + " rulings, curve " + std::to_string(p.curve) + ">";
      });

  py::class_<PanelSet> set(m, "PanelSet", "The panels of a pattern and the points where they were split.");
  set.def_readonly("panels", &PanelSet::panels, "Panel list, along each curve, curve after curve");
  field(set, "splits", &PanelSet::splits, "centre points of the rulings left out (N x 3)");

  py::class_<FlatPanel> flat(m, "FlatPanel", "A panel unrolled into the plane, centreline from the origin along +x.");
  field(flat, "centre", &FlatPanel::centre, "N x 2");
  field(flat, "left", &FlatPanel::left, "N x 2");
  field(flat, "right", &FlatPanel::right, "N x 2");
  flat.def_readonly("length", &FlatPanel::length,
                    "centreline length (equal to the 3D one; trimmed: its part on the plank)")
      .def_readonly("centreline_deviation", &FlatPanel::centrelineDeviation,
                    "largest distance of the centreline from its chord / its length")
      .def_readonly("length_error", &FlatPanel::lengthError, "largest relative change of a length")
      .def_readonly("min_width", &FlatPanel::minWidth)
      .def_readonly("max_width", &FlatPanel::maxWidth)
      .def_readonly("gaussian_curvature", &FlatPanel::gaussianCurvature,
                    "angle defect of the 3D strip (0: developable)")
      .def_property_readonly(
          "end_corners",
          [](const FlatPanel& f) {
            return py::make_tuple(py::make_tuple(f.endCorners[0], f.endCorners[1]),
                                  py::make_tuple(f.endCorners[2], f.endCorners[3]));
          },
          "where the end cuts meet the long edges: ((start left, start right), (end left, end right)), indices\n"
          "into left and right (a cut along an oblique border runs along the cut points between them)");

  py::class_<PanelGap>(m, "PanelGap", "Gap and overlap between the facing boundaries of two neighbouring panels.")
      .def_readonly("max_gap", &PanelGap::maxGap)
      .def_readonly("where", &PanelGap::where, "where the largest gap is, on the first panel's boundary")
      .def_readonly("gap_area", &PanelGap::gapArea)
      .def_readonly("overlap_area", &PanelGap::overlapArea)
      .def_readonly("max_overlap", &PanelGap::maxOverlap)
      .def_readonly("alongside", &PanelGap::alongside, "ruling ends measured (0: the panels do not face each other)");

  py::class_<SurfaceDeviation>(m, "SurfaceDeviation", "Distance of a panel to the reference surface.")
      .def_readonly("max", &SurfaceDeviation::max)
      .def_readonly("mean", &SurfaceDeviation::mean)
      .def_readonly("where", &SurfaceDeviation::where)
      .def_readonly("per_ruling", &SurfaceDeviation::perRuling, "the largest offset of each ruling's five points");
}

}  // namespace

void bindPanel(py::module_& m) {
  bindPanelResults(m);
  const PanelOptions po0;  // the defaults of the arguments
  m.def(
      "binormal_panels",
      [](const SurfaceMesh& mesh, const py::list& curves, double width, double minRulingAngle, double spacing,
         bool trim) {
        const auto cs = curvesOf(mesh, curves);
        const PanelOptions o = panelOptions(width, minRulingAngle, spacing, trim);
        py::gil_scoped_release nogil;
        return binormalPanels(mesh, cs, o);
      },
      py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("min_ruling_angle") = po0.minRulingAngle,
      py::arg("spacing") = po0.spacing, py::arg("trim") = po0.trimToBoundary,
      "The binormal method along each curve (MeshCurve or (faces, barycentric)), width `width`: a PanelSet\n"
      "(splits: centre points of rulings left out, within min_ruling_angle of the tangent).\n"
      "trim: cut the rulings where they leave the surface over its border.");
  m.def(
      "tangent_developable_panels",
      [](const SurfaceMesh& mesh, const py::list& curves, double width, double minRulingAngle, double spacing,
         bool trim) {
        const auto cs = curvesOf(mesh, curves);
        const PanelOptions o = panelOptions(width, minRulingAngle, spacing, trim);
        PanelSet set;
        py::gil_scoped_release nogil;
        set.panels = tangentDevelopablePanels(mesh, cs, o);
        return set;
      },
      py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("min_ruling_angle") = po0.minRulingAngle,
      py::arg("spacing") = po0.spacing, py::arg("trim") = po0.trimToBoundary,
      "Thesis Algorithm 5 on curves traced at width / 2: panels along the even curves trimmed at the odd\n"
      "ones (strips split where near-tangent rulings are dropped). Returns a PanelSet.");
  m.def("unroll_panel", &unroll, py::arg("panel"), "The exact development of a Panel: a FlatPanel.");
  m.def(
      "trim_to_boundary",
      [](const SurfaceMesh& mesh, const Panel& panel) {
        py::gil_scoped_release nogil;
        return trimToBoundary(mesh, panel);
      },
      py::arg("mesh"), py::arg("panel"),
      "The panel cut where it leaves `mesh` over its border (as binormal_panels(trim=True) cuts): its\n"
      "pieces on the surface (none when it lies beside it), a list of Panel. The panel may have been\n"
      "made on another mesh (a mesh of the surface continued past the border).");
  m.def("panel_gap", &measureGap, py::arg("a"), py::arg("b"),
        "Gap and overlap between the facing boundaries of two neighbouring panels: a PanelGap.");
  m.def("panel_surface_distance", &distanceToSurface, py::arg("mesh"), py::arg("panel"),
        "Distance of the panel to the mesh: a SurfaceDeviation.");
}

}  // namespace geopat::bind
