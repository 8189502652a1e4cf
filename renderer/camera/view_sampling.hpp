#pragma once
// Cameras sampled around a target, for multi-view data (`orbit views`): directions on the sphere
// (or a band of elevations), distances in a shell, and optional roll and target jitter for
// pose-estimation data. The samples are azimuth/elevation pairs in the orbit camera's
// convention (camera_geometry.hpp: C = U · Ry(azimuth) · Rx(-elevation)), so every view looks at
// its target with the scene's up axis and none flips at the poles. Angles in radians.
//
// The methods, for N views with sin(elevation) in [s0, s1] = [sin(min), sin(max)]:
//   - fibonacci: the Fibonacci lattice: view i at sin(elevation) = s0 + (i + 1)/(N + 1) · (s1 - s0)
//     and azimuth i · 2π/φ² (the golden angle): nearly even spacing, no randomness. The (i + 1)/
//     (N + 1) steps keep the first and last views off the band's edges; the common (i + 1/2)/N
//     crowds the poles (on the whole sphere a view's nearest neighbour came 10 % nearer than the
//     mean by N = 10,000; with these steps, within 7 %);
//   - uniform: independent, uniform on the band's area: sin(elevation) uniform in [s0, s1],
//     azimuth uniform in [0, 2π);
//   - grid: R rows of elevation (R = max(1, round(sqrt(N / 2)))) at the centres of equal steps
//     of elevation angle, C = ceil(N / R) azimuths a row at multiples of 2π/C; the first N, row
//     by row from the lowest.
// Distances are uniform in [minDistance, maxDistance]; roll uniform in [-rollJitter,
// rollJitter] about the view axis; the target offset uniform in the ball of radius targetJitter.
// Every random number comes from one std::mt19937_64 stream seeded with `seed` (its output is
// fixed by the C++ standard; the conversion to [0, 1) is written out here), so a seed gives the
// same views on every platform, and slicing a run (--frames-range) takes the same views.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "math/types.hpp"

namespace orbit::camera {

enum class ViewSampling { Fibonacci, Uniform, Grid };

/// "fibonacci", "uniform" or "grid"; throws InputError naming the text otherwise.
ViewSampling parseViewSampling(std::string_view name);

struct ViewSamplingOptions {
  ViewSampling method = ViewSampling::Fibonacci;
  std::size_t count = 1;
  double minElevation = -math::kPi / 2;  ///< radians, >= -π/2
  double maxElevation = math::kPi / 2;   ///< radians, <= π/2, >= minElevation
  double minDistance = 1.0;              ///< > 0
  double maxDistance = 1.0;              ///< >= minDistance
  double rollJitter = 0.0;               ///< radians, >= 0
  double targetJitter = 0.0;             ///< scene units, >= 0
  std::uint64_t seed = 0;
};

struct SampledView {
  double azimuth = 0.0;
  double elevation = 0.0;
  double distance = 1.0;
  double roll = 0.0;               ///< about the view axis, counter-clockwise seen by the camera
  math::Vec3 targetOffset{0.0};    ///< added to the target, world units
};

/// `options.count` views. Throws InputError for a count of 0 or past 1,000,000, limits out of
/// range or crossed (MIN > MAX), or a negative jitter.
std::vector<SampledView> sampleViews(const ViewSamplingOptions& options);

}  // namespace orbit::camera
