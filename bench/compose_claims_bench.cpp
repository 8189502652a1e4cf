// Measures the course notes' claim that quaternion multiplication is faster than matrix
// multiplication for combining rotations (issue 3, item 5), and how far each representation
// drifts in a million compositions. The representations and the data are in claims_common.hpp.
//
//   Compose*<R>          running product of N rotations (a dependency chain), optionally
//                        renormalized every step (quaternion: q/|q|; matrix: Gram-Schmidt);
//   ComposePairs<R>      N independent products a[i] * b[i] (throughput, no chain);
//   Drift<R>/seed, DriftRenormalized<R>/seed   not a timing: 10^6 compositions of one fixed
//                        small random rotation (one per seed, 1 to 5: rounding error depends on
//                        the step), compared with the closed form (angle k θ about the same axis).
//
// Drift's counters, besides the common ones: norm_error (quaternion: |q| - 1; matrix:
// max |MᵀM - I|), angle_error_rad (angle between the result, made a rotation, and the exact
// rotation k θ) and composition_error_rad (the same against the exact k-th power of the step as
// rounded to float or double: the part of the error that composing adds, without the step's own
// rounding).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "claims_common.hpp"

namespace orbit::bench {
namespace {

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

// ---- Drift: exact arithmetic in long double against the closed form ----

using LD = long double;
struct LQuat {
  LD w, x, y, z;
};
using LMat = LD[3][3];  // row-major here: a[r][c]

LQuat lmul(const LQuat& a, const LQuat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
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
  const LD len = std::sqrt(static_cast<LD>(x) * x + static_cast<LD>(y) * y + static_cast<LD>(z) * z);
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
  const LD sine =
      std::sqrt(static_cast<LD>(step.x) * step.x + static_cast<LD>(step.y) * step.y + static_cast<LD>(step.z) * step.z);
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

BENCHMARK_TEMPLATE(Drift, QuatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(Drift, MatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(Drift, QuatD)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(Drift, MatD)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, QuatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, MatF)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, QuatD)->ORBIT_ONCE_PER_SEED;
BENCHMARK_TEMPLATE(DriftRenormalized, MatD)->ORBIT_ONCE_PER_SEED;

}  // namespace
}  // namespace orbit::bench
