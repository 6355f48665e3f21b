// Helpers for the C++ tests that build OpenCASCADE shapes (no OpenMesh header here).
#pragma once
#include <BRepTools.hxx>
#include <TopoDS_Shape.hxx>
#include <sstream>
#include <string>

namespace geopat::test {

inline std::string toBrep(const TopoDS_Shape& s) {
  std::ostringstream out;
  BRepTools::Write(s, out);
  return out.str();
}

}  // namespace geopat::test
