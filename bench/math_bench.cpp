// Throughput of the rotation library's hot paths: rotating vectors (both forms), composing,
// converting and interpolating. Run: build/bin/orbit_math_bench
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "math/convert.hpp"
#include "math/interpolation.hpp"

namespace {

using namespace orbit::math;

std::vector<Quat> randomQuats(std::size_t n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::vector<Quat> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(normalize(Quat(g(rng), g(rng), g(rng), g(rng))));
  return out;
}

const std::vector<Quat>& quats() {
  static const std::vector<Quat> q = randomQuats(4096);
  return q;
}

template <class F>
void overQuats(benchmark::State& state, F f) {
  const auto& q = quats();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(q[i & 4095], q[(i + 1) & 4095]));
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void RotateSandwich(benchmark::State& s) {
  overQuats(s, [](const Quat& a, const Quat&) { return rotate(a, Vec3(0.3, 0.4, 0.5)); });
}
void RotateCrossProductForm(benchmark::State& s) {
  overQuats(s, [](const Quat& a, const Quat&) { return rotateFast(a, Vec3(0.3, 0.4, 0.5)); });
}
void Multiply(benchmark::State& s) {
  overQuats(s, [](const Quat& a, const Quat& b) { return multiply(a, b); });
}
void QuatToMatrix(benchmark::State& s) {
  overQuats(s, [](const Quat& a, const Quat&) { return toMat3(a); });
}
void MatrixToQuatChecked(benchmark::State& s) {
  const auto& q = quats();
  std::vector<Mat3> m;
  for (const Quat& x : q) m.push_back(toMat3(x));
  std::size_t i = 0;
  for (auto _ : s) benchmark::DoNotOptimize(toQuat(m[i++ & 4095]));
  s.SetItemsProcessed(static_cast<std::int64_t>(s.iterations()));
}
void QuatToEulerZYX(benchmark::State& s) {
  const EulerSequence seq = EulerSequence::parse("ZYX");
  overQuats(s, [&](const Quat& a, const Quat&) { return toEuler(a, seq).angles[0]; });
}
void Slerp(benchmark::State& s) {
  overQuats(s, [](const Quat& a, const Quat& b) { return slerp(a, b, 0.3); });
}
void Nlerp(benchmark::State& s) {
  overQuats(s, [](const Quat& a, const Quat& b) { return nlerp(a, b, 0.3); });
}

BENCHMARK(RotateSandwich);
BENCHMARK(RotateCrossProductForm);
BENCHMARK(Multiply);
BENCHMARK(QuatToMatrix);
BENCHMARK(MatrixToQuatChecked);
BENCHMARK(QuatToEulerZYX);
BENCHMARK(Slerp);
BENCHMARK(Nlerp);

}  // namespace
