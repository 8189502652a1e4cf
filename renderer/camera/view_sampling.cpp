#include "camera/view_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include "base/error.hpp"

namespace orbit::camera {
namespace {

/// Uniform in [0, 1) from the top 53 bits of one draw: the same on every platform, which
/// std::uniform_real_distribution does not promise.
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

double between(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit(rng); }

void check(const ViewSamplingOptions& o) {
  if (o.count == 0 || o.count > 1'000'000) throw InputError("the view count must be from 1 to 1000000");
  const double half = math::kPi / 2 + 1e-12;
  if (!(o.minElevation >= -half && o.maxElevation <= half))
    throw InputError("elevations must be from -90 to 90 degrees");
  if (!(o.minElevation <= o.maxElevation)) throw InputError("the elevation range's MIN is above its MAX");
  if (!(o.minDistance > 0.0) || !std::isfinite(o.maxDistance))
    throw InputError("distances must be positive and finite");
  if (!(o.minDistance <= o.maxDistance)) throw InputError("the distance range's MIN is above its MAX");
  if (!(o.rollJitter >= 0.0) || !(o.targetJitter >= 0.0) || !std::isfinite(o.rollJitter) ||
      !std::isfinite(o.targetJitter))
    throw InputError("jitter must be zero or positive");
}

/// The direction of view i: azimuth and elevation.
std::pair<double, double> direction(const ViewSamplingOptions& o, std::size_t i, std::mt19937_64& rng) {
  const double s0 = std::sin(o.minElevation), s1 = std::sin(o.maxElevation);
  const double n = double(o.count);
  switch (o.method) {
    case ViewSampling::Fibonacci: {
      const double goldenAngle = math::kPi * (3.0 - std::sqrt(5.0));  // 2π/φ²
      const double s = s0 + (double(i) + 1.0) / (n + 1.0) * (s1 - s0);
      return {std::fmod(double(i) * goldenAngle, 2.0 * math::kPi), std::asin(std::clamp(s, -1.0, 1.0))};
    }
    case ViewSampling::Uniform: {
      const double s = between(rng, s0, s1);
      const double azimuth = between(rng, 0.0, 2.0 * math::kPi);
      return {azimuth, std::asin(std::clamp(s, -1.0, 1.0))};
    }
    case ViewSampling::Grid: {
      const auto rows = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(std::sqrt(n / 2.0))));
      const std::size_t cols = (o.count + rows - 1) / rows;
      const std::size_t row = i / cols, col = i % cols;
      const double step = (o.maxElevation - o.minElevation) / double(rows);
      return {2.0 * math::kPi * double(col) / double(cols), o.minElevation + (double(row) + 0.5) * step};
    }
  }
  return {0.0, 0.0};
}

math::Vec3 inBall(std::mt19937_64& rng, double radius) {
  if (radius == 0.0) return math::Vec3(0.0);
  for (;;) {
    const math::Vec3 p(between(rng, -1.0, 1.0), between(rng, -1.0, 1.0), between(rng, -1.0, 1.0));
    if (glm::dot(p, p) <= 1.0) return radius * p;
  }
}

}  // namespace

ViewSampling parseViewSampling(std::string_view name) {
  if (name == "fibonacci") return ViewSampling::Fibonacci;
  if (name == "uniform") return ViewSampling::Uniform;
  if (name == "grid") return ViewSampling::Grid;
  throw InputError("view sampling '" + std::string(name) + "': expected fibonacci, uniform or grid");
}

std::vector<SampledView> sampleViews(const ViewSamplingOptions& o) {
  check(o);
  std::mt19937_64 rng(o.seed);
  std::vector<SampledView> views(o.count);
  for (std::size_t i = 0; i < o.count; ++i) {
    SampledView& v = views[i];
    std::tie(v.azimuth, v.elevation) = direction(o, i, rng);
    v.elevation = std::clamp(v.elevation, o.minElevation, o.maxElevation);  // asin(sin x) may pass x by an ulp
    v.distance = o.minDistance == o.maxDistance ? o.minDistance : between(rng, o.minDistance, o.maxDistance);
    v.roll = o.rollJitter == 0.0 ? 0.0 : between(rng, -o.rollJitter, o.rollJitter);
    v.targetOffset = inBall(rng, o.targetJitter);
  }
  return views;
}

}  // namespace orbit::camera
