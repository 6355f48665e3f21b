// BREP strings: OpenCASCADE's reader and the tessellation on any text, with a small vertex budget
// so that each input stays cheap. A mesh made must be valid and finite.
#include "fuzz_input.h"
#include "geopat/occ/occ_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geopat;
  fuzz::Input in(data, size);
  TessellationOptions o;
  o.faceIndex = in.byte() % 4;
  o.maxVertices = 5000;
  const std::string brep = in.rest();
  fuzz::refusalsAllowed([&] {
    const SurfaceMesh m = meshFromBrep(brep, o);
    fuzz::require(m.numFaces() > 0 && m.vertices().allFinite(), "a tessellation has faces and finite vertices");
    fuzz::require(m.numVertices() <= o.maxVertices, "a tessellation keeps to max_vertices");
  });
  return 0;
}
