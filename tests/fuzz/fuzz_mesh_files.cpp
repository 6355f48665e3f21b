// Mesh files: the OFF, OBJ and STL readers on any bytes. The first byte picks the format; the rest
// is the file. A file read must give a valid mesh (readMesh validates it) of finite points.
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "fuzz_input.h"
#include "geopat/mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geopat;
  fuzz::Input in(data, size);
  static const char* ext[] = {".off", ".obj", ".stl"};
  const char* e = ext[in.byte() % 3];
  static const std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    return std::string(t && *t ? t : "/tmp");
  }();
  const std::string path = dir + "/geopat-fuzz-" + std::to_string(getpid()) + e;
  {
    std::ofstream f(path, std::ios::binary);
    const std::string body = in.rest();
    f.write(body.data(), static_cast<std::streamsize>(body.size()));
  }
  fuzz::refusalsAllowed([&] {
    const SurfaceMesh m = readMesh(path);
    fuzz::require(m.numFaces() > 0 && m.vertices().allFinite(), "a mesh read has faces and finite vertices");
    fuzz::require(std::isfinite(m.totalArea()) && m.totalArea() > 0, "a mesh read has a positive finite area");
  });
  std::remove(path.c_str());
  return 0;
}
