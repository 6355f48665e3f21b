// Error types of the Geodesic Patterns core. Every message tells the user what to change.
#pragma once
#include <limits>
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

/// Throws InvalidInput unless 0 < x < inf (x = inf too with allowInfinite; NaN always fails):
/// "<name> must be positive and finite (got -1.5)<hint>". `name` is the parameter's name in the
/// Python API (the bindings keep the core's names), so the message names what the user typed.
inline void requirePositive(double x, const char* name, const char* hint = "", bool allowInfinite = false) {
  if (x > 0 && (allowInfinite || x < std::numeric_limits<double>::infinity())) return;
  std::ostringstream s;
  s << name << " must be positive" << (allowInfinite ? "" : " and finite") << " (got " << x << ")" << hint;
  throw InvalidInput(s.str());
}

/// Throws InvalidInput unless lo <= x < hi (NaN fails): "<name> must lie in [lo, hi) (got x)<hint>".
inline void requireRange(double x, double lo, double hi, const char* name, const char* hint = "") {
  if (x >= lo && x < hi) return;
  std::ostringstream s;
  s << name << " must lie in [" << lo << ", " << hi << ") (got " << x << ")" << hint;
  throw InvalidInput(s.str());
}

/// Throws InvalidInput unless lo <= n <= hi: "<name> must be an integer from lo to hi (got n)<hint>";
/// counts that size loops and allocations are bounded through it before the work starts.
inline void requireCount(long long n, long long lo, long long hi, const char* name, const char* hint = "") {
  if (n >= lo && n <= hi) return;
  std::ostringstream s;
  s << name << " must be an integer from " << lo << " to " << hi << " (got " << n << ")" << hint;
  throw InvalidInput(s.str());
}

/// Throws InvalidInput unless x >= 0 (NaN fails too): "<name> must be >= 0 (got x)<hint>".
inline void requireNonNegative(double x, const char* name, const char* hint = "") {
  if (x >= 0) return;
  std::ostringstream s;
  s << name << " must be >= 0 (got " << x << ")" << hint;
  throw InvalidInput(s.str());
}

/// Throws InvalidInput unless lo < x < hi, or lo < x <= hi with closedAbove (NaN fails): the core's
/// angles are radians, so the message gives the value in radians and in degrees:
/// "<name> must lie in (0, 1.5708] radians (0 to 90 degrees), got 60 rad (3437.75 deg)<hint>".
inline void requireAngle(double x, double lo, double hi, bool closedAbove, const char* name, const char* hint = "") {
  if (x > lo && (x < hi || (closedAbove && x <= hi))) return;
  constexpr double deg = 57.29577951308232;
  std::ostringstream s;
  s << name << " must lie in (" << lo << ", " << hi << (closedAbove ? "]" : ")") << " radians (" << lo * deg << " to "
    << hi * deg << " degrees), got " << x << " rad (" << x * deg << " deg)" << hint;
  throw InvalidInput(s.str());
}

/// A long computation was cancelled through its progress callback.
class Cancelled : public Error {
 public:
  explicit Cancelled(const std::string& what = "computation cancelled") : Error(what) {}
};

}  // namespace geopat
