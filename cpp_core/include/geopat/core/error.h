// Error types of the Geodesic Patterns core. Every message tells the user what to change.
#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

namespace geopat {

/// Base of every exception the core throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// The caller's input is invalid (bad mesh, bad parameter). Raised as ValueError in Python.
class InvalidInput : public Error {
 public:
  explicit InvalidInput(const std::string& what) : Error(what) {}
};

/// Throws InvalidInput unless x >= 0 (NaN fails too): "<name> must be >= 0 (got x)<hint>".
inline void requireNonNegative(double x, const char* name, const char* hint = "") {
  if (x >= 0) return;
  std::ostringstream s;
  s << name << " must be >= 0 (got " << x << ")" << hint;
  throw InvalidInput(s.str());
}

/// A long computation was cancelled through its progress callback.
class Cancelled : public Error {
 public:
  explicit Cancelled(const std::string& what = "computation cancelled") : Error(what) {}
};

}  // namespace geopat
