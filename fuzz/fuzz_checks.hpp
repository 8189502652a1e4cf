#pragma once
// What every fuzz target checks beyond "no crash, no sanitizer report": a parser either refuses
// its input with an InputError (the one kind of failure bad input may cause) or returns values
// that keep the documented invariants. A broken invariant stops the run the way a crash does,
// so libFuzzer saves the input.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/geometric.hpp>

#include "math/types.hpp"

namespace orbit::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

inline void require(bool condition, const char* what) {
  if (!condition) fail(what);
}

inline bool finite(const math::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// A rotation the program hands on: finite and of unit length (to the precision of a double
/// normalization).
inline void requireUnit(const math::Quat& q, const char* what) {
  const double norm2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (!(std::abs(norm2 - 1.0) < 1e-9)) fail(what);
}

}  // namespace orbit::fuzz
