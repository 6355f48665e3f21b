#include "geopat/mesh/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "geopat/core/error.h"
#include "openmesh_types.h"

// Reading is done here rather than with OpenMesh's readers: those silently drop or repair faces
// they cannot add (non-manifold edges, flipped faces), which would hide from the user the very
// defects that SurfaceMesh's validation names. Writing uses OpenMesh.

namespace geopat {
namespace {

struct Raw {
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  void polygon(const std::vector<int>& ids) {  // fan triangulation
    for (size_t k = 1; k + 1 < ids.size(); ++k) F.emplace_back(ids[0], ids[k], ids[k + 1]);
  }
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw InvalidInput("cannot read mesh file '" + path + "': " + what);
}

// Next token that is not a comment ('#' to end of line).
bool token(std::istream& in, std::string& t) {
  while (in >> t) {
    if (t[0] != '#') return true;
    std::string rest;
    std::getline(in, rest);
  }
  return false;
}

// The next line that holds something (not blank, not a comment); false at the end of the file.
bool contentLine(std::istream& in, std::string& line) {
  while (std::getline(in, line)) {
    const size_t k = line.find_first_not_of(" \t\r");
    if (k != std::string::npos && line[k] != '#') return true;
  }
  return false;
}

// OFF, COFF (colours after each vertex and face) and NOFF (normals after each vertex): the first
// three numbers of a vertex line are its position, the rest is ignored. The counts of the header
// are checked against the file's size before anything is allocated.
Raw readOff(const std::string& path, std::istream& in, std::uintmax_t fileBytes) {
  Raw r;
  std::string t;
  if (!token(in, t) || t.find("OFF") == std::string::npos) bad(path, "an OFF file starts with 'OFF'");
  if (t != "OFF" && t != "COFF" && t != "NOFF" && t != "CNOFF" && t != "NCOFF")
    bad(path, "'" + t + "' files are not supported: use OFF, COFF or NOFF");
  long nv = 0, nf = 0, ne = 0;
  auto num = [&](auto& x) {
    if (!token(in, t)) bad(path, "the file ends early");
    std::istringstream s(t);
    if (!(s >> x)) bad(path, "'" + t + "' is not a number");
  };
  num(nv);
  num(nf);
  num(ne);
  if (nv < 0 || nf < 0) bad(path, "negative vertex or face count");
  // a vertex takes at least 6 bytes ("0 0 0\n"), a face at least 8 ("3 0 1 2\n")
  if (static_cast<double>(nv) * 6 + static_cast<double>(nf) * 8 > static_cast<double>(fileBytes))
    bad(path, "its header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                  " faces, more than a file of " + std::to_string(fileBytes) +
                  " bytes can hold: it is truncated or not an OFF file");
  std::string line;
  std::getline(in, line);  // the rest of the counts' line
  r.V.resize(nv);
  for (long i = 0; i < nv; ++i) {
    if (!contentLine(in, line)) bad(path, "the file ends before vertex " + std::to_string(i));
    std::istringstream s(line);
    if (!(s >> r.V[i][0] >> r.V[i][1] >> r.V[i][2]))
      bad(path, "vertex " + std::to_string(i) + " needs three coordinates (line '" + line + "')");
  }
  for (long f = 0; f < nf; ++f) {
    if (!contentLine(in, line)) bad(path, "the file ends before face " + std::to_string(f));
    std::istringstream s(line);
    long n = 0;
    if (!(s >> n)) bad(path, "face " + std::to_string(f) + " does not start with its vertex count");
    if (n < 3) bad(path, "face " + std::to_string(f) + " has fewer than 3 vertices");
    if (n > nv)
      bad(path, "face " + std::to_string(f) + " lists " + std::to_string(n) + " vertices, more than the file has");
    std::vector<int> ids(n);
    for (int& id : ids)
      if (!(s >> id)) bad(path, "face " + std::to_string(f) + " lists fewer than " + std::to_string(n) + " vertices");
    r.polygon(ids);
  }
  return r;
}

Raw readObj(const std::string& path, std::istream& in) {
  Raw r;
  std::string line;
  long lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream s(line);
    std::string tag;
    if (!(s >> tag)) continue;
    if (tag == "v") {
      Eigen::Vector3d p;
      if (!(s >> p[0] >> p[1] >> p[2])) bad(path, "line " + std::to_string(lineNo) + ": a vertex needs x y z");
      r.V.push_back(p);
    } else if (tag == "f") {
      std::vector<int> ids;
      std::string item;
      while (s >> item) {
        int id = 0;
        std::istringstream is(item.substr(0, item.find('/')));
        if (!(is >> id) || id == 0)
          bad(path, "line " + std::to_string(lineNo) + ": '" + item + "' is not a vertex index");
        ids.push_back(id > 0 ? id - 1 : static_cast<int>(r.V.size()) + id);  // negative: relative
      }
      if (ids.size() < 3) bad(path, "line " + std::to_string(lineNo) + ": a face needs at least 3 vertices");
      r.polygon(ids);
    }
  }
  return r;
}

Raw readStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(80, '\0');
  in.read(&head[0], 80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), 4);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  if (in && size == 84ull + 50ull * count) {  // binary
    in.seekg(84);
    for (std::uint32_t i = 0; i < count; ++i) {
      float buf[12];
      std::uint16_t attr;
      in.read(reinterpret_cast<char*>(buf), sizeof(buf));
      in.read(reinterpret_cast<char*>(&attr), 2);
      std::array<Eigen::Vector3d, 3> t;
      for (int k = 0; k < 3; ++k) t[k] = Eigen::Vector3d(buf[3 + 3 * k], buf[4 + 3 * k], buf[5 + 3 * k]);
      tris.push_back(t);
    }
  } else {
    std::ifstream txt(path);
    std::string w;
    std::array<Eigen::Vector3d, 3> t;
    int k = 0;
    while (txt >> w) {
      if (lower(w) != "vertex") continue;
      if (!(txt >> t[k][0] >> t[k][1] >> t[k][2])) bad(path, "a vertex needs x y z");
      if (++k == 3) {
        tris.push_back(t);
        k = 0;
      }
    }
  }
  // STL repeats each vertex per triangle: weld identical coordinates.
  Raw r;
  std::map<std::array<double, 3>, int> ids;
  for (const auto& t : tris) {
    Eigen::Vector3i f;
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = ids.emplace(std::array<double, 3>{t[k][0], t[k][1], t[k][2]}, static_cast<int>(r.V.size()));
      if (fresh) r.V.push_back(t[k]);
      f[k] = it->second;
    }
    r.F.push_back(f);
  }
  return r;
}

}  // namespace

SurfaceMesh readMesh(const std::string& path) {
  std::ifstream in(path);
  if (!in.good()) throw InvalidInput("cannot open mesh file '" + path + "': check the path");
  const std::string ext = lower(path.substr(path.find_last_of('.') + 1));
  Raw r;
  if (ext == "off") {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    r = readOff(path, in, ec ? UINTMAX_MAX : bytes);
  } else if (ext == "obj") {
    r = readObj(path, in);
  } else if (ext == "stl")
    r = readStl(path);
  else
    throw InvalidInput("mesh file '" + path + "': use a .off, .obj or .stl file");
  if (r.V.empty() || r.F.empty())
    bad(path, "no triangles could be read from it: the file is empty, truncated or not a ." + ext + " file");
  Eigen::MatrixX3d V(r.V.size(), 3);
  for (size_t i = 0; i < r.V.size(); ++i) V.row(i) = r.V[i];
  Eigen::MatrixX3i F(r.F.size(), 3);
  for (size_t i = 0; i < r.F.size(); ++i) F.row(i) = r.F[i];
  try {
    return SurfaceMesh(V, F);
  } catch (const InvalidInput& e) {
    throw InvalidInput("mesh file '" + path + "': " + e.what());
  }
}

void writeMesh(const SurfaceMesh& mesh, const std::string& path) {
  OMMesh m = SurfaceMeshAccess::mesh(mesh);
  if (!OpenMesh::IO::write_mesh(m, path))
    throw InvalidInput("cannot write mesh file '" + path + "': use a writable path ending in .off, .obj or .stl");
}

}  // namespace geopat
