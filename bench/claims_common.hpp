#pragma once
// Shared by the course notes' "Quaternion Summary" benchmarks (issue 3, item 5;
// compose_claims_bench.cpp and rotate_claims_bench.cpp, one executable): both representations
// written out by hand, component by component, in float and double, so neither side gets a
// better-tuned library routine than the other; and the input data, arrays of N elements made
// once per scalar type and size (N = 4096 stays in cache, N = 2^20 shows memory effects).
//
// Counters every case reports: items_per_second (compositions or vectors) and
// bytes_per_rotation (the storage of one rotation, the notes' compactness claim).
//
// Run: build/bin/orbit_course_notes_bench --benchmark_min_time=0.2 --benchmark_repetitions=3
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace orbit::bench {

template <class T>
using Q = glm::qua<T, glm::defaultp>;  // constructed as Q(w, x, y, z), like orbit::math::Quat
template <class T>
using M3 = glm::mat<3, 3, T, glm::defaultp>;  // column-major: m[c][r]
template <class T>
using V3 = glm::vec<3, T, glm::defaultp>;

using QuatF = Q<float>;
using QuatD = Q<double>;
using MatF = M3<float>;
using MatD = M3<double>;

/// The input of one size of case: N rotations twice over in both representations, N vectors.
template <class T>
struct Data {
  std::vector<Q<T>> q, q2;
  std::vector<M3<T>> m, m2;  // the same rotations as q, q2
  std::vector<V3<T>> v;
};

/// Each size's Data, made on first use by data() below. An inline variable, one for the whole
/// executable, so that each size is made and held once whichever file asks first.
template <class T>
inline std::map<std::size_t, std::unique_ptr<Data<T>>> dataCache;

// Everything below has internal linkage, as it had when all the cases were one file: GCC then
// knows which registers an out-of-line call such as the matrix renormalize() clobbers
// (-fipa-ra) and compiles the timed loops as it did before the split (with external, inline
// linkage, the renormalized matrix chain kept fewer values in registers and ran 2-3% slower).
namespace {

// ---- The two representations, written the same way ----

template <class T>
inline T dot3(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T>
inline V3<T> cross3(const V3<T>& a, const V3<T>& b) {
  return V3<T>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/// Hamilton product: 16 multiplications, 12 additions.
template <class T>
inline Q<T> mul(const Q<T>& a, const Q<T>& b) {
  return Q<T>(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
              a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}

// Matrices are built and copied column by column. With GLM_FORCE_CTOR_INIT (which the project
// used to set) GLM's copies are user-provided and a matrix copy became a stack round trip that
// GCC -O2 does not unroll (13.9 against 5.0 ns per float composition); written this way the
// matrix is charged for its arithmetic only, whatever GLM's configuration.

/// The matrix with these columns.
template <class T>
inline M3<T> fromColumns(const V3<T>& c0, const V3<T>& c1, const V3<T>& c2) {
  M3<T> m;
  m[0] = c0;
  m[1] = c1;
  m[2] = c2;
  return m;
}

/// dst = src, column by column for a matrix.
template <class T>
inline void copyInto(M3<T>& dst, const M3<T>& src) {
  dst[0] = src[0];
  dst[1] = src[1];
  dst[2] = src[2];
}
template <class T>
inline void copyInto(Q<T>& dst, const Q<T>& src) {
  dst = src;
}

/// Matrix times column vector: 9 multiplications, 6 additions.
template <class T>
inline V3<T> mul(const M3<T>& m, const V3<T>& v) {
  return V3<T>(m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
               m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z);
}

/// Matrix product, one column at a time: 27 multiplications, 18 additions.
template <class T>
inline M3<T> mul(const M3<T>& a, const M3<T>& b) {
  return fromColumns(mul(a, b[0]), mul(a, b[1]), mul(a, b[2]));
}

/// q / |q|: one square root and one division.
template <class T>
inline Q<T> renormalize(const Q<T>& q) {
  const T s = T(1) / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return Q<T>(q.w * s, q.x * s, q.y * s, q.z * s);
}

/// Gram-Schmidt on the first two columns, the third as their cross product: two square roots
/// and two divisions.
template <class T>
inline M3<T> renormalize(const M3<T>& m) {
  V3<T> c0 = m[0];
  V3<T> c1 = m[1];
  c0 *= T(1) / std::sqrt(dot3(c0, c0));
  c1 -= dot3(c0, c1) * c0;
  c1 *= T(1) / std::sqrt(dot3(c1, c1));
  return fromColumns(c0, c1, cross3(c0, c1));
}

/// The rotation matrix of a unit quaternion: 12 multiplications, 12 additions.
template <class T>
inline M3<T> toMatrix(const Q<T>& q) {
  const T x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
  const T xx = q.x * x2, yy = q.y * y2, zz = q.z * z2;
  const T xy = q.x * y2, xz = q.x * z2, yz = q.y * z2;
  const T wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
  return fromColumns(V3<T>(T(1) - (yy + zz), xy + wz, xz - wy), V3<T>(xy - wz, T(1) - (xx + zz), yz + wx),
                     V3<T>(xz + wy, yz - wx, T(1) - (xx + yy)));
}

template <class R>
R identity() {
  using T = typename R::value_type;
  if constexpr (std::is_same_v<R, Q<T>>) {
    return Q<T>(T(1), T(0), T(0), T(0));
  } else {
    return M3<T>(T(1));
  }
}

// ---- Input data, made once per scalar type and size ----

constexpr std::int64_t kInCache = 4096;
constexpr std::int64_t kInMemory = 1 << 20;

/// The two sizes every timed case runs at: BENCHMARK_TEMPLATE(...)->ORBIT_SIZES.
#define ORBIT_SIZES Arg(kInCache)->Arg(kInMemory)

template <class T>
const Data<T>& data(std::size_t n) {
  std::unique_ptr<Data<T>>& slot = dataCache<T>[n];
  if (!slot) {
    slot = std::make_unique<Data<T>>();
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g;
    auto randomQuat = [&] { return renormalize(QuatD(g(rng), g(rng), g(rng), g(rng))); };
    for (std::size_t i = 0; i < n; ++i) {
      const QuatD a = randomQuat();
      const QuatD b = randomQuat();
      slot->q.push_back(Q<T>(a));
      slot->q2.push_back(Q<T>(b));
      slot->m.push_back(M3<T>(toMatrix(a)));
      slot->m2.push_back(M3<T>(toMatrix(b)));
      slot->v.push_back(V3<T>(g(rng), g(rng), g(rng)));
    }
  }
  return *slot;
}

template <class R>
const std::vector<R>& rotations(const Data<typename R::value_type>& d, bool second = false) {
  using T = typename R::value_type;
  if constexpr (std::is_same_v<R, Q<T>>) {
    return second ? d.q2 : d.q;
  } else {
    return second ? d.m2 : d.m;
  }
}

/// Sets items_per_second (itemsPerIteration per iteration) and bytes_per_rotation.
void setCounters(benchmark::State& state, std::size_t itemsPerIteration, std::size_t bytes) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(itemsPerIteration));
  state.counters["bytes_per_rotation"] = static_cast<double>(bytes);
}

}  // namespace
}  // namespace orbit::bench
