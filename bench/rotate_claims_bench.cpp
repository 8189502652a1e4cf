// Measures the course notes' claim that the conjugation q v q* is faster than a matrix-vector
// product for rotating vectors (issue 3, item 5). The representations and the data are in
// claims_common.hpp.
//
//   RotateEach<M>        N vectors, each by its own rotation;
//   RotateShared<M>      N vectors, 64 per rotation: a matrix is converted once per 64 vectors.
//
// M is one of the ways of rotating a vector below; each is checked against the library's
// rotate() before it is timed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>

#include "claims_common.hpp"
#include "math/quaternion.hpp"

namespace orbit::bench {
namespace {

// ---- Ways of rotating a vector ----
// Each method stores a Rotation, turns it into what it applies (prepare) and applies it.
// prepare() returns a reference where it has nothing to do, so that no GLM copy is timed.

/// A method that applies the rotation as it is stored, R being a Q<T> or an M3<T>.
template <class R>
struct AppliedAsStored {
  using Scalar = typename R::value_type;
  using Rotation = R;
  static const R& prepare(const R& r) { return r; }
};

/// q <0, v> q*, as two full Hamilton products (the literal conjugation of the notes).
template <class T>
struct Sandwich : AppliedAsStored<Q<T>> {
  static V3<T> apply(const Q<T>& q, const V3<T>& v) {
    const Q<T> r = mul(mul(q, Q<T>(T(0), v.x, v.y, v.z)), Q<T>(q.w, -q.x, -q.y, -q.z));
    return V3<T>(r.x, r.y, r.z);
  }
};

/// v + w t + u × t with t = 2 u × v, the same rotation as q v q*.
template <class T>
struct CrossProductForm : AppliedAsStored<Q<T>> {
  static V3<T> apply(const Q<T>& q, const V3<T>& v) {
    const V3<T> u(q.x, q.y, q.z);
    const V3<T> t = T(2) * cross3(u, v);
    return v + q.w * t + cross3(u, t);
  }
};

/// The rotation is stored as a matrix already.
template <class T>
struct PrecomputedMatrix : AppliedAsStored<M3<T>> {
  static V3<T> apply(const M3<T>& m, const V3<T>& v) { return mul(m, v); }
};

/// The rotation is stored as a quaternion and converted to a matrix before use.
template <class T>
struct MatrixFromQuat {
  using Scalar = T;
  using Rotation = Q<T>;
  static M3<T> prepare(const Q<T>& q) { return toMatrix(q); }
  static V3<T> apply(const M3<T>& m, const V3<T>& v) { return mul(m, v); }
};

// ---- Rotating vectors ----

/// The hand-written methods must agree with the library's rotate() before they are timed.
template <class Method>
bool agreesWithLibrary(const Data<typename Method::Scalar>& d) {
  using T = typename Method::Scalar;
  const double tolerance = std::is_same_v<T, float> ? 1e-5 : 1e-13;
  const auto& r = rotations<typename Method::Rotation>(d);
  for (std::size_t i = 0; i < std::min<std::size_t>(d.v.size(), 256); ++i) {
    const V3<T> got = Method::apply(Method::prepare(r[i]), d.v[i]);
    const orbit::math::Vec3 want = orbit::math::rotate(orbit::math::Quat(d.q[i]), orbit::math::Vec3(d.v[i]));
    const double scale = std::max(1.0, glm::length(want));
    for (int k = 0; k < 3; ++k) {
      if (std::abs(static_cast<double>(got[k]) - want[k]) > tolerance * scale) return false;
    }
  }
  return true;
}

inline constexpr std::size_t kVectorsPerRotation = 64;

/// Rotates the N vectors, each by its own rotation or (kShared) kVectorsPerRotation by each
/// rotation, prepared once for them all; skips the case where Method disagrees with the library.
template <class Method, bool kShared>
void rotateVectors(benchmark::State& state) {
  using T = typename Method::Scalar;
  const auto n = static_cast<std::size_t>(state.range(0));
  const Data<T>& d = data<T>(n);
  if (!agreesWithLibrary<Method>(d)) {
    state.SkipWithError("hand-written rotation disagrees with orbit::math::rotate");
    return;
  }
  const auto& r = rotations<typename Method::Rotation>(d);
  std::vector<V3<T>> out(n);
  for (auto _ : state) {
    if constexpr (kShared) {
      for (std::size_t j = 0; j < n / kVectorsPerRotation; ++j) {
        const auto& prepared = Method::prepare(r[j]);
        for (std::size_t i = j * kVectorsPerRotation; i < (j + 1) * kVectorsPerRotation; ++i) {
          out[i] = Method::apply(prepared, d.v[i]);
        }
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) out[i] = Method::apply(Method::prepare(r[i]), d.v[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n, sizeof(typename Method::Rotation));
}

// The registered cases are rotateVectors itself, not wrappers that call it: GCC inlines it into a
// wrapper, and there its loops compile differently from the two separate functions this replaced
// (one more spill in RotateShared<Sandwich<float>>), which would break comparison with old runs.
template <class Method>
constexpr auto RotateEach = &rotateVectors<Method, false>;
template <class Method>
constexpr auto RotateShared = &rotateVectors<Method, true>;

// ---- Registration ----

BENCHMARK_TEMPLATE(RotateEach, Sandwich<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, CrossProductForm<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, PrecomputedMatrix<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, MatrixFromQuat<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, Sandwich<double>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, CrossProductForm<double>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, PrecomputedMatrix<double>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateEach, MatrixFromQuat<double>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateShared, Sandwich<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateShared, CrossProductForm<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateShared, MatrixFromQuat<float>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateShared, Sandwich<double>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateShared, CrossProductForm<double>)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(RotateShared, MatrixFromQuat<double>)->ORBIT_SIZES;

}  // namespace
}  // namespace orbit::bench
