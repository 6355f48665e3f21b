// The fuzz harnesses' reader of libFuzzer's bytes as values, and the rule they all keep: the core
// may refuse an input only with geopat::Error (InvalidInput or Cancelled); any other exception, a
// crash, a sanitizer report, a hang or an unbounded allocation is a finding.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "geopat/core/error.h"

namespace geopat::fuzz {

/// Takes values off the front of the input; past its end every value is 0.
class Input {
 public:
  Input(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  size_t left() const { return n_; }
  uint8_t byte() {
    if (!n_) return 0;
    --n_;
    return *p_++;
  }
  /// An integer in [lo, hi].
  int in(int lo, int hi) {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | byte();
    return lo + static_cast<int>(v % static_cast<uint32_t>(hi - lo + 1));
  }
  /// Any double, NaN and infinities included, when the first byte says so; else one in [lo, hi].
  double real(double lo, double hi) {
    const uint8_t kind = byte();
    if (kind < 16) {
      double x;
      uint64_t bits = 0;
      for (int k = 0; k < 8; ++k) bits = (bits << 8) | byte();
      std::memcpy(&x, &bits, sizeof x);
      return x;
    }
    return lo + (hi - lo) * (in(0, 1 << 20) / double(1 << 20));
  }
  /// The rest of the input as a string.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_), n_);
    p_ += n_;
    n_ = 0;
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

/// Runs f; a geopat::Error is a refusal, which is allowed.
template <class F>
void refusalsAllowed(F&& f) {
  try {
    f();
  } catch (const geopat::Error&) {
  }
}

/// Aborts (a finding) unless the condition holds.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
  }
}

}  // namespace geopat::fuzz
