// Checking a BREP string's geometry tables before OpenCASCADE's reader builds the shape from them.
//
// BRepTools::Read trusts its input. A curve or surface record that holds another (a trimmed or
// offset curve, an extruded, revolved, trimmed or offset surface) is built on whatever its inner
// record gave, and an inner record of no known type, or one OpenCASCADE cannot build (a circle of
// negative radius, knots out of order), gives a null handle that the outer one dereferences: the
// process ends (found by fuzz_brep: an offset curve on a record of type 0). Counts are taken as
// they stand, so "a B-spline of 10^9 poles" allocates before the text runs out. And a table's
// name is read into a fixed 255-character buffer with no bound.
//
// So the Curve2ds, Curves and Surfaces tables are walked here first, record by record, with
// OpenCASCADE's own readers (GeomTools::GetReal, ReadCurve2d, ReadCurve, ReadSurface) so that
// each record is read exactly as BRepTools::Read will read it, whatever the OCCT version:
// - a record's type must be one OpenCASCADE knows;
// - a record that holds another is checked inside out: the inner record first, nested at most
//   kMaxNesting deep (the reader recurses);
// - the poles and knots a record declares must fit in the text that is left, before anything
//   is allocated;
// - every record must build (its reader gives no null handle).
#include "occ_parts.h"

#include <GeomTools.hxx>
#include <GeomTools_Curve2dSet.hxx>
#include <GeomTools_CurveSet.hxx>
#include <GeomTools_SurfaceSet.hxx>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>

#include "geopat/core/error.h"

namespace geopat::occ_parts {
namespace {

constexpr int kMaxNesting = 32;       // records inside records; OpenCASCADE writes 2 or 3
constexpr size_t kMaxTokenChars = 200;  // the reader's table-name buffer holds 254

enum class Table { Curve2d, Curve, Surface };

const char* tableName(Table t) { return t == Table::Curve2d ? "Curve2ds" : t == Table::Curve ? "Curves" : "Surfaces"; }
const char* recordName(Table t) { return t == Table::Curve2d ? "2D curve" : t == Table::Curve ? "curve" : "surface"; }

class Walker {
 public:
  explicit Walker(const std::string& text) : text_(text), in_(text) {
    in_.exceptions(std::ios::failbit | std::ios::badbit);
    for (size_t i = 0; i < text.size();) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i == text.size()) break;
      const size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i - start > kMaxTokenChars) refuse(start, "has a word of " + std::to_string(i - start) + " characters");
      tokens_.push_back(start);
    }
  }

  // Walks the table `t` if the text has one (a shape with no faces has no Surfaces table).
  void table(Table t) {
    const std::string name = tableName(t);
    size_t at = std::string::npos;
    for (size_t k : tokens_)
      if (text_.compare(k, name.size(), name) == 0 &&
          (k + name.size() == text_.size() || std::isspace(static_cast<unsigned char>(text_[k + name.size()])))) {
        if (at != std::string::npos) refuse(k, "has two " + name + " tables");
        at = k;
      }
    if (at == std::string::npos) return;
    last_ = at;
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at + name.size()));
    const long long count = integer();
    if (count < 0 || count > left()) {
      std::ostringstream s;
      s << "declares " << count << " " << recordName(t) << "s in its " << name << " table, which the "
        << left() << " words after it cannot hold";
      refuse(at, s.str());
    }
    for (long long i = 0; i < count; ++i) record(t, 0, i + 1);
  }

  // a word that is no number where the reader needs one
  [[noreturn]] void malformed() const { refuse(last_, "is malformed"); }

  [[noreturn]] void refuse(size_t at, const std::string& what) const {
    const size_t line = 1 + std::count(text_.begin(), text_.begin() + std::min(at, text_.size()), '\n');
    throw InvalidInput("cannot read the BREP string: it " + what + " (near line " + std::to_string(line) +
                       "); pass the text of shape.exportBrepToString()");
  }

 private:
  size_t pos() {
    const std::streamoff p = in_.tellg();
    return p < 0 ? text_.size() : static_cast<size_t>(p);
  }
  // words from the stream's position to the end
  long long left() {
    const size_t p = pos();
    return static_cast<long long>(tokens_.end() - std::lower_bound(tokens_.begin(), tokens_.end(), p));
  }
  void real() {
    double x;
    GeomTools::GetReal(in_, x);
  }
  void reals(int n) {
    for (int i = 0; i < n; ++i) real();
  }
  long long integer() {  // an int, as OpenCASCADE reads it: out of int's range fails the stream
    int v;
    in_ >> v;
    return v;
  }
  bool flag() {
    bool b;
    in_ >> b;
    return b;
  }
  // the record's poles (each `dim` words) and knots (2 words each) must fit in what is left
  void fits(size_t at, Table t, long long poles, int dim, long long knots) {
    const long long words = left();
    if (poles < 0 || knots < 0 || poles > words / dim || knots > words / 2 || poles * dim + 2 * knots > words) {
      std::ostringstream s;
      s << "declares a " << recordName(t) << " of " << poles << " poles and " << knots << " knots, which the "
        << words << " words after them cannot hold";
      refuse(at, s.str());
    }
  }

  // Checks the record at the stream's position and leaves the stream after it. `depth`: how deep
  // inside other records it is; `index`: its place in the table (top level) or 0.
  void record(Table t, int depth, long long index) {
    const size_t at = last_ = pos();
    if (depth > kMaxNesting) refuse(at, "nests curves or surfaces more than " + std::to_string(kMaxNesting) + " deep");
    const long long type = integer();
    const int dim = t == Table::Curve2d ? 2 : 3;
    const bool surface = t == Table::Surface;
    const long long known = surface ? 11 : 9;
    if (type < 1 || type > known) {
      std::ostringstream s;
      s << "has a " << recordName(t) << " of type " << type << ", which is none (the types are 1 to " << known << ")";
      refuse(at, s.str());
    }
    if (!surface && (type == 8 || type == 9)) {  // trimmed (2 parameters), offset (distance [, direction])
      reals(type == 8 ? 2 : (dim == 2 ? 1 : 4));
      record(t, depth + 1, 0);
    } else if (surface && (type == 6 || type == 7)) {  // extrusion (direction), revolution (point, axis)
      reals(type == 6 ? 3 : 6);
      record(Table::Curve, depth + 1, 0);
    } else if (surface && (type == 10 || type == 11)) {  // trimmed (u1 u2 v1 v2), offset (distance)
      reals(type == 10 ? 4 : 1);
      record(Table::Surface, depth + 1, 0);
    } else if (!surface && type == 6) {  // Bezier: rational, degree, poles
      const bool rational = flag();
      const long long degree = integer();
      fits(at, t, degree + 1, dim + rational, 0);
    } else if (!surface && type == 7) {  // B-spline: rational, periodic, degree, poles, knots
      const bool rational = flag();
      flag();
      integer();
      const long long poles = integer(), knots = integer();
      fits(at, t, poles, dim + rational, knots);
    } else if (surface && type == 8) {  // Bezier: u, v rational, u, v degree
      const bool rational = flag() | flag();
      const long long ud = integer(), vd = integer();
      fits(at, t, (ud + 1) * (vd + 1), 3 + rational, 0);
    } else if (surface && type == 9) {  // B-spline: u, v rational, u, v periodic, degrees, poles, knots
      const bool rational = flag() | flag();
      flag();
      flag();
      integer();
      integer();
      const long long up = integer(), vp = integer(), uk = integer(), vk = integer();
      fits(at, t, up * vp, 3 + rational, uk + vk);
    }
    const size_t end = pos();
    // the record once more, whole, with OpenCASCADE's reader: its inner records are known to build
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    const bool built = t == Table::Curve2d ? !GeomTools_Curve2dSet::ReadCurve2d(in_).IsNull()
                       : t == Table::Curve ? !GeomTools_CurveSet::ReadCurve(in_).IsNull()
                                           : !GeomTools_SurfaceSet::ReadSurface(in_).IsNull();
    if (!built) {
      std::ostringstream s;
      s << "has a " << recordName(t);
      if (index > 0) s << " (number " << index << " of its " << tableName(t) << " table)";
      s << " of type " << type << " that OpenCASCADE cannot build";
      refuse(at, s.str());
    }
    if (pos() < end) in_.seekg(static_cast<std::streamoff>(end));
  }

  const std::string& text_;
  std::istringstream in_;
  size_t last_ = 0;  // where the record being read starts
  std::vector<size_t> tokens_;  // where each word starts
};

}  // namespace

void checkBrepGeometry(const std::string& brep) {
  Walker w(brep);
  try {
    for (Table t : {Table::Curve2d, Table::Curve, Table::Surface}) w.table(t);
  } catch (const std::ios_base::failure&) {
    w.malformed();
  }
}

}  // namespace geopat::occ_parts
