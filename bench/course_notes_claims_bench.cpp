// Measures the course notes' "Quaternion Summary" claims (issue 3, item 5): that quaternion
// multiplication is faster than matrix multiplication for combining rotations, that the
// conjugation q v q* is faster than a matrix-vector product for rotating, and that quaternions
// are more compact; plus how far each representation drifts in a million compositions.
//
// Both representations are written out by hand below, component by component, in float and
// double, so neither side gets a better-tuned library routine than the other. Data lives in
// arrays of N elements: N = 4096 stays in cache, N = 2^20 shows memory effects.
//
//   Compose*<R>          running product of N rotations (a dependency chain), optionally
//                        renormalized every step (quaternion: q/|q|; matrix: Gram-Schmidt);
//   ComposePairs<R>      N independent products a[i] * b[i] (throughput, no chain);
//   RotateEach<M>        N vectors, each by its own rotation;
//   RotateShared<M>      N vectors, 64 per rotation: a matrix is converted once per 64 vectors;
//   Drift<R>/seed, DriftRenormalized<R>/seed   not a timing: 10^6 compositions of one fixed
//                        small random rotation (one per seed, 1 to 5: rounding error depends on
//                        the step), compared with the closed form (angle k θ about the same axis).
//
// Counters: items_per_second (compositions or vectors), bytes_per_rotation (the storage of one
// rotation), and for Drift: norm_error (quaternion: |q| - 1; matrix: max |MᵀM - I|),
// angle_error_rad (angle between the result, made a rotation, and the exact rotation k θ) and
// composition_error_rad (the same against the exact k-th power of the step as rounded to
// float or double: the part of the error that composing adds, without the step's own rounding).
//
// Run: build/bin/orbit_course_notes_bench --benchmark_min_time=0.2 --benchmark_repetitions=3
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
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

#include "math/quaternion.hpp"

namespace {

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
  return Q<T>(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
              a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
              a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
              a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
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
  return V3<T>(m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
               m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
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
  return fromColumns(V3<T>(T(1) - (yy + zz), xy + wz, xz - wy),
                     V3<T>(xy - wz, T(1) - (xx + zz), yz + wx),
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

// ---- Ways of rotating a vector ----
// Each method stores a Rotation, turns it into what it applies (prepare) and applies it.
// prepare() returns a reference where it has nothing to do, so that no GLM copy is timed.

/// q <0, v> q*, as two full Hamilton products (the literal conjugation of the notes).
template <class T>
struct Sandwich {
  using Scalar = T;
  using Rotation = Q<T>;
  static const Q<T>& prepare(const Q<T>& q) { return q; }
  static V3<T> apply(const Q<T>& q, const V3<T>& v) {
    const Q<T> r = mul(mul(q, Q<T>(T(0), v.x, v.y, v.z)), Q<T>(q.w, -q.x, -q.y, -q.z));
    return V3<T>(r.x, r.y, r.z);
  }
};

/// v + w t + u × t with t = 2 u × v, the same rotation as q v q*.
template <class T>
struct CrossProductForm {
  using Scalar = T;
  using Rotation = Q<T>;
  static const Q<T>& prepare(const Q<T>& q) { return q; }
  static V3<T> apply(const Q<T>& q, const V3<T>& v) {
    const V3<T> u(q.x, q.y, q.z);
    const V3<T> t = T(2) * cross3(u, v);
    return v + q.w * t + cross3(u, t);
  }
};

/// The rotation is stored as a matrix already.
template <class T>
struct PrecomputedMatrix {
  using Scalar = T;
  using Rotation = M3<T>;
  static const M3<T>& prepare(const M3<T>& m) { return m; }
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

// ---- Input data, made once per scalar type and size ----

template <class T>
struct Data {
  std::vector<Q<T>> q, q2;
  std::vector<M3<T>> m, m2;  // the same rotations as q, q2
  std::vector<V3<T>> v;
};

template <class T>
const Data<T>& data(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Data<T>>> cache;
  std::unique_ptr<Data<T>>& slot = cache[n];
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

void setCounters(benchmark::State& state, std::size_t itemsPerIteration, std::size_t bytes) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(itemsPerIteration));
  state.counters["bytes_per_rotation"] = static_cast<double>(bytes);
}

// ---- Composition ----

template <class R, bool kRenormalize>
void composeChain(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<R>& in = rotations<R>(data<typename R::value_type>(n));
  std::vector<R> out(n);
  for (auto _ : state) {
    R acc = identity<R>();
    for (std::size_t i = 0; i < n; ++i) {
      copyInto(acc, mul(acc, in[i]));
      if constexpr (kRenormalize) copyInto(acc, renormalize(acc));
      copyInto(out[i], acc);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n, sizeof(R));
}

template <class R>
void ComposeChain(benchmark::State& state) {
  composeChain<R, false>(state);
}
template <class R>
void ComposeChainRenormalized(benchmark::State& state) {
  composeChain<R, true>(state);
}

template <class R>
void ComposePairs(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = data<typename R::value_type>(n);
  const std::vector<R>& a = rotations<R>(d);
  const std::vector<R>& b = rotations<R>(d, true);
  std::vector<R> out(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) copyInto(out[i], mul(a[i], b[i]));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n, sizeof(R));
}

// ---- Rotating vectors ----

/// The hand-written methods must agree with the library's rotate() before they are timed.
template <class Method>
bool agreesWithLibrary(const Data<typename Method::Scalar>& d) {
  using T = typename Method::Scalar;
  const double tolerance = std::is_same_v<T, float> ? 1e-5 : 1e-13;
  const auto& r = rotations<typename Method::Rotation>(d);
  for (std::size_t i = 0; i < std::min<std::size_t>(d.v.size(), 256); ++i) {
    const V3<T> got = Method::apply(Method::prepare(r[i]), d.v[i]);
    const orbit::math::Vec3 want =
        orbit::math::rotate(orbit::math::Quat(d.q[i]), orbit::math::Vec3(d.v[i]));
    const double scale = std::max(1.0, glm::length(want));
    for (int k = 0; k < 3; ++k) {
      if (std::abs(static_cast<double>(got[k]) - want[k]) > tolerance * scale) return false;
    }
  }
  return true;
}

template <class Method>
void RotateEach(benchmark::State& state) {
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
    for (std::size_t i = 0; i < n; ++i) out[i] = Method::apply(Method::prepare(r[i]), d.v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n, sizeof(typename Method::Rotation));
}

inline constexpr std::size_t kVectorsPerRotation = 64;

template <class Method>
void RotateShared(benchmark::State& state) {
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
    for (std::size_t j = 0; j < n / kVectorsPerRotation; ++j) {
      const auto& prepared = Method::prepare(r[j]);
      for (std::size_t i = j * kVectorsPerRotation; i < (j + 1) * kVectorsPerRotation; ++i) {
        out[i] = Method::apply(prepared, d.v[i]);
      }
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n, sizeof(typename Method::Rotation));
}

// ---- Drift: exact arithmetic in long double against the closed form ----

using LD = long double;
struct LQuat {
  LD w, x, y, z;
};
using LMat = LD[3][3];  // row-major here: a[r][c]

LQuat lmul(const LQuat& a, const LQuat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

/// The rotation by `angle` about the unit `axis`.
LQuat lAxisAngle(const LD (&axis)[3], LD angle) {
  const LD s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * axis[0], s * axis[1], s * axis[2]};
}

void lToMatrix(const LQuat& q, LMat& m) {
  m[0][0] = 1 - 2 * (q.y * q.y + q.z * q.z);
  m[0][1] = 2 * (q.x * q.y - q.w * q.z);
  m[0][2] = 2 * (q.x * q.z + q.w * q.y);
  m[1][0] = 2 * (q.x * q.y + q.w * q.z);
  m[1][1] = 1 - 2 * (q.x * q.x + q.z * q.z);
  m[1][2] = 2 * (q.y * q.z - q.w * q.x);
  m[2][0] = 2 * (q.x * q.z - q.w * q.y);
  m[2][1] = 2 * (q.y * q.z + q.w * q.x);
  m[2][2] = 1 - 2 * (q.x * q.x + q.y * q.y);
}

/// A fixed step: a random axis and a small random angle, the same every run for a given seed.
struct DriftStep {
  LD axis[3];
  LD angle;
};

DriftStep driftStep(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> a(0.005, 0.02);
  DriftStep s{};
  const double x = g(rng), y = g(rng), z = g(rng);
  const LD len =
      std::sqrt(static_cast<LD>(x) * x + static_cast<LD>(y) * y + static_cast<LD>(z) * z);
  s.axis[0] = x / len;
  s.axis[1] = y / len;
  s.axis[2] = z / len;
  s.angle = a(rng);
  return s;
}

inline constexpr std::int64_t kDriftSteps = 1000000;

/// The step rounded to the representation: each side gets the nearest T to the exact value.
template <class R>
R roundedStep(const DriftStep& s) {
  using T = typename R::value_type;
  const LQuat q = lAxisAngle(s.axis, s.angle);
  if constexpr (std::is_same_v<R, Q<T>>) {
    return Q<T>(static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z));
  } else {
    LMat m;
    lToMatrix(q, m);
    M3<T> out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out[c][r] = static_cast<T>(m[r][c]);
    }
    return out;
  }
}

struct DriftResult {
  double normError;   // |q| - 1, or max |MᵀM - I|
  double angleError;  // radians between the result (made a rotation) and the exact rotation
};

template <class T>
DriftResult measure(const Q<T>& q, const LQuat& exact) {
  const LQuat p{q.w, q.x, q.y, q.z};
  const LD len = std::sqrt(p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z);
  const LQuat u{p.w / len, p.x / len, p.y / len, p.z / len};
  const LQuat e = lmul(LQuat{exact.w, -exact.x, -exact.y, -exact.z}, u);
  const LD angle = 2 * std::atan2(std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z), std::abs(e.w));
  return {static_cast<double>(len - 1), static_cast<double>(angle)};
}

/// The orthogonal polar factor of x (the nearest rotation), by Newton's iteration
/// X <- (X + X⁻ᵀ) / 2, in place.
void polar(LMat& x) {
  for (int iteration = 0; iteration < 30; ++iteration) {
    LMat cof;  // cofactors: row i is the cross product of the other two rows, in cyclic order
    for (int i = 0; i < 3; ++i) {
      const LD* p = x[(i + 1) % 3];
      const LD* q = x[(i + 2) % 3];
      cof[i][0] = p[1] * q[2] - p[2] * q[1];
      cof[i][1] = p[2] * q[0] - p[0] * q[2];
      cof[i][2] = p[0] * q[1] - p[1] * q[0];
    }
    const LD det = x[0][0] * cof[0][0] + x[0][1] * cof[0][1] + x[0][2] * cof[0][2];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) x[r][c] = (x[r][c] + cof[r][c] / det) / 2;
    }
  }
}

/// Axis and angle of a rotation matrix, accurate at small angles (atan2 of sine and cosine).
DriftStep axisAngleOf(const LMat& x) {
  const LD sx = (x[2][1] - x[1][2]) / 2, sy = (x[0][2] - x[2][0]) / 2, sz = (x[1][0] - x[0][1]) / 2;
  const LD sine = std::sqrt(sx * sx + sy * sy + sz * sz);
  const LD cosine = (x[0][0] + x[1][1] + x[2][2] - 1) / 2;
  DriftStep s{};
  if (sine > 0) {
    s.axis[0] = sx / sine;
    s.axis[1] = sy / sine;
    s.axis[2] = sz / sine;
  }
  s.angle = std::atan2(sine, cosine);
  return s;
}

template <class T>
LMat& toLong(const M3<T>& m, LMat& a) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a[r][c] = m[c][r];
  }
  return a;
}

/// The exact k-th power of the rounded step (made a rotation first): what composing would give
/// with no rounding in the products, so the difference is the composition's own error.
template <class T>
LQuat exactPower(const Q<T>& step, LD k) {
  const LD sine = std::sqrt(static_cast<LD>(step.x) * step.x + static_cast<LD>(step.y) * step.y +
                            static_cast<LD>(step.z) * step.z);
  const LD axis[3] = {step.x / sine, step.y / sine, step.z / sine};
  return lAxisAngle(axis, k * 2 * std::atan2(sine, static_cast<LD>(step.w)));
}

template <class T>
LQuat exactPower(const M3<T>& step, LD k) {
  LMat x;
  polar(toLong(step, x));
  const DriftStep s = axisAngleOf(x);
  return lAxisAngle(s.axis, k * s.angle);
}

template <class T>
DriftResult measure(const M3<T>& m, const LQuat& exact) {
  LMat a;
  toLong(m, a);
  LD normError = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      LD s = 0;
      for (int k = 0; k < 3; ++k) s += a[k][i] * a[k][j];
      normError = std::max(normError, std::abs(s - (i == j ? 1 : 0)));
    }
  }
  // The angle of Rᵀ A once A is made a rotation (its polar factor).
  LMat ref;
  lToMatrix(exact, ref);
  LMat x;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      x[r][c] = 0;
      for (int k = 0; k < 3; ++k) x[r][c] += ref[k][r] * a[k][c];
    }
  }
  polar(x);
  return {static_cast<double>(normError), static_cast<double>(axisAngleOf(x).angle)};
}

template <class R, bool kRenormalize>
void drift(benchmark::State& state) {
  const DriftStep s = driftStep(static_cast<std::uint64_t>(state.range(0)));
  const R step = roundedStep<R>(s);
  R acc = identity<R>();
  for (auto _ : state) {
    copyInto(acc, identity<R>());
    for (std::int64_t k = 0; k < kDriftSteps; ++k) {
      copyInto(acc, mul(acc, step));
      if constexpr (kRenormalize) copyInto(acc, renormalize(acc));
    }
    benchmark::DoNotOptimize(acc);
  }
  const LD k = static_cast<LD>(kDriftSteps);
  const DriftResult result = measure(acc, lAxisAngle(s.axis, k * s.angle));
  const DriftResult composition = measure(acc, exactPower(step, k));
  setCounters(state, static_cast<std::size_t>(kDriftSteps), sizeof(R));
  state.counters["norm_error"] = result.normError;
  state.counters["angle_error_rad"] = result.angleError;
  state.counters["composition_error_rad"] = composition.angleError;
  state.counters["step_angle_rad"] = static_cast<double>(s.angle);
}

template <class R>
void Drift(benchmark::State& state) {
  drift<R, false>(state);
}
template <class R>
void DriftRenormalized(benchmark::State& state) {
  drift<R, true>(state);
}

// ---- Registration ----

constexpr std::int64_t kInCache = 4096;
constexpr std::int64_t kInMemory = 1 << 20;

#define ORBIT_SIZES Arg(kInCache)->Arg(kInMemory)
#define ORBIT_ONCE_PER_SEED DenseRange(1, 5)->Iterations(1)->Unit(benchmark::kMillisecond)

BENCHMARK_TEMPLATE(ComposeChain, QuatF)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChain, MatF)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChain, QuatD)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChain, MatD)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChainRenormalized, QuatF)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChainRenormalized, MatF)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChainRenormalized, QuatD)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposeChainRenormalized, MatD)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposePairs, QuatF)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposePairs, MatF)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposePairs, QuatD)->ORBIT_SIZES;
BENCHMARK_TEMPLATE(ComposePairs, MatD)->ORBIT_SIZES;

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

BENCHMARK_TEMPLATE(Drift, QuatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(Drift, MatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(Drift, QuatD)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(Drift, MatD)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, QuatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, MatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, QuatD)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, MatD)->ORBIT_ONCE_PER_SEED;

}  // namespace
