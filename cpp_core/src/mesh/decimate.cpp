#include "geopat/mesh/decimate.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>
#include <exception>
#include <string>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "openmesh_types.h"

namespace geopat {

namespace {

// Asks the thread's CancelScope between collapses; a Cancel stops the decimater at a consistent
// state (abort()) and is rethrown after it.
class CancelObserver : public OpenMesh::Decimater::Observer {
 public:
  CancelObserver() : Observer(1000) {}
  void notify(size_t) override {
    if (cancel_) return;
    try {
      checkCancelled();
    } catch (...) {
      cancel_ = std::current_exception();
    }
  }
  bool abort() const override { return static_cast<bool>(cancel_); }
  std::exception_ptr cancel_;
};

}  // namespace

SurfaceMesh decimated(const SurfaceMesh& mesh, int targetVertices) {
  requireCount(targetVertices, 3, 1'000'000'000, "the decimated mesh's vertices");
  OMMesh m = SurfaceMeshAccess::mesh(mesh);
  checkCancelled();
  m.request_vertex_status();
  m.request_edge_status();
  m.request_halfedge_status();
  m.request_face_status();
  m.request_face_normals();
  m.update_face_normals();
  using Decimater = OpenMesh::Decimater::DecimaterT<OMMesh>;
  Decimater d(m);
  OpenMesh::Decimater::ModQuadricT<OMMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OMMesh>::Handle normals;
  OpenMesh::Decimater::ModAspectRatioT<OMMesh>::Handle aspect;
  d.add(quadric);
  d.add(normals);
  d.add(aspect);
  d.module(quadric).unset_max_err();  // the priority
  d.module(normals).set_max_normal_deviation(45.0);
  d.module(aspect).set_aspect_ratio(10.0f);
  d.module(aspect).set_binary(true);
  CancelObserver observer;
  d.set_observer(&observer);
  if (!d.initialize()) throw Error("the decimater could not be initialised");
  d.decimate_to(static_cast<size_t>(targetVertices));
  d.set_observer(nullptr);
  if (observer.cancel_) std::rethrow_exception(observer.cancel_);
  m.garbage_collection();
  Eigen::MatrixX3d V(m.n_vertices(), 3);
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    V.row(v.idx()) << p[0], p[1], p[2];
  }
  Eigen::MatrixX3i F(m.n_faces(), 3);
  for (auto f : m.faces()) {
    int k = 0;
    for (auto v : m.fv_range(f)) F(f.idx(), k++) = v.idx();
  }
  return SurfaceMesh(V, F);
}

}  // namespace geopat
