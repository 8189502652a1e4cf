// Cameras sampled around a target (camera/view_sampling.hpp, render::viewsPlan): the spread of
// each method, the limits, the seed, and that every view looks at its target with the up axis.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "base/error.hpp"
#include "camera/camera_geometry.hpp"
#include "camera/view_sampling.hpp"
#include "math/quaternion.hpp"
#include "render/sequence_plan.hpp"
#include "scene/default_scene.hpp"

namespace view_sampling_test {

using orbit::camera::SampledView;
using orbit::camera::ViewSampling;
using orbit::camera::ViewSamplingOptions;
using orbit::math::kPi;
using orbit::math::Vec3;

/// The unit direction from the target to view v's camera, +Y up (the orbit convention written
/// out: (sin a cos e, sin e, cos a cos e)).
Vec3 toCamera(const SampledView& v) {
  return {std::sin(v.azimuth) * std::cos(v.elevation), std::sin(v.elevation), std::cos(v.azimuth) * std::cos(v.elevation)};
}

ViewSamplingOptions options(ViewSampling method, std::size_t count) {
  ViewSamplingOptions o;
  o.method = method;
  o.count = count;
  return o;
}

TEST(ViewSampling, FibonacciSpacesEveryViewWithinTenPercentOfTheMeanNearestNeighbour) {
  const std::vector<SampledView> views = orbit::camera::sampleViews(options(ViewSampling::Fibonacci, 2000));
  std::vector<Vec3> p;
  for (const SampledView& v : views) p.push_back(toCamera(v));
  std::vector<double> nearest(p.size(), 1e9);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      if (i != j) nearest[i] = std::min(nearest[i], glm::length(p[i] - p[j]));
  const double mean = std::accumulate(nearest.begin(), nearest.end(), 0.0) / double(nearest.size());
  const auto [lo, hi] = std::minmax_element(nearest.begin(), nearest.end());
  EXPECT_GT(*lo, 0.9 * mean);
  EXPECT_LT(*hi, 1.1 * mean);
}

TEST(ViewSampling, UniformIsUniformOverTheSphereByChiSquare) {
  // 10,000 views into 400 cells of equal area (20 bands of equal height in y, the sphere's
  // area being uniform in y, times 20 sectors of azimuth): 25 expected a cell. With 399 degrees
  // of freedom the statistic has mean 399 and standard deviation 28; 491 is its 0.1 % tail.
  ViewSamplingOptions o = options(ViewSampling::Uniform, 10000);
  o.seed = 12;
  std::vector<int> cells(400, 0);
  for (const SampledView& v : orbit::camera::sampleViews(o)) {
    const Vec3 d = toCamera(v);
    const int band = std::min(19, int((d.y + 1.0) / 2.0 * 20.0));
    const double az = std::atan2(d.x, d.z) + kPi;
    const int sector = std::min(19, int(az / (2.0 * kPi) * 20.0));
    ++cells[std::size_t(band * 20 + sector)];
  }
  double chi2 = 0.0;
  for (int c : cells) chi2 += (c - 25.0) * (c - 25.0) / 25.0;
  EXPECT_LT(chi2, 491.0);
  EXPECT_GT(chi2, 310.0) << "too even for independent samples";  // the 0.1 % lower tail
}

TEST(ViewSampling, ElevationAndDistanceLimitsHoldExactly) {
  for (ViewSampling method : {ViewSampling::Fibonacci, ViewSampling::Uniform, ViewSampling::Grid}) {
    ViewSamplingOptions o = options(method, 500);
    o.minElevation = orbit::math::radians(10.0);
    o.maxElevation = orbit::math::radians(60.0);
    o.minDistance = 2.0;
    o.maxDistance = 3.5;
    o.seed = 5;
    const std::vector<SampledView> views = orbit::camera::sampleViews(o);
    ASSERT_EQ(views.size(), 500u);
    for (const SampledView& v : views) {
      EXPECT_GE(v.elevation, o.minElevation);
      EXPECT_LE(v.elevation, o.maxElevation);
      EXPECT_GE(v.distance, 2.0);
      EXPECT_LE(v.distance, 3.5);
    }
  }
}

TEST(ViewSampling, TheSameSeedGivesTheSameViewsAndAnotherSeedOthers) {
  ViewSamplingOptions o = options(ViewSampling::Uniform, 50);
  o.rollJitter = 0.3;
  o.targetJitter = 0.1;
  o.seed = 99;
  const std::vector<SampledView> a = orbit::camera::sampleViews(o), b = orbit::camera::sampleViews(o);
  o.seed = 100;
  const std::vector<SampledView> c = orbit::camera::sampleViews(o);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].azimuth, b[i].azimuth);
    EXPECT_EQ(a[i].roll, b[i].roll);
    EXPECT_EQ(a[i].targetOffset, b[i].targetOffset);
    EXPECT_LE(std::abs(a[i].roll), 0.3);
    EXPECT_LE(glm::length(a[i].targetOffset), 0.1);
  }
  EXPECT_NE(a[0].azimuth, c[0].azimuth);
}

TEST(ViewSampling, GridIsRowsOfElevationTimesEvenAzimuths) {
  // 18 views: R = round(sqrt(9)) = 3 rows, 6 azimuths each, at the centres of three 60° steps.
  const std::vector<SampledView> views = orbit::camera::sampleViews(options(ViewSampling::Grid, 18));
  ASSERT_EQ(views.size(), 18u);
  for (std::size_t i = 0; i < 18; ++i) {
    EXPECT_NEAR(views[i].elevation, orbit::math::radians(-60.0 + 60.0 * double(i / 6)), 1e-12) << i;
    EXPECT_NEAR(views[i].azimuth, 2.0 * kPi * double(i % 6) / 6.0, 1e-12) << i;
  }
}

TEST(ViewSampling, BadOptionsAreInputErrors) {
  EXPECT_THROW(orbit::camera::sampleViews(options(ViewSampling::Fibonacci, 0)), orbit::InputError);
  ViewSamplingOptions o = options(ViewSampling::Uniform, 3);
  o.minElevation = 0.5;
  o.maxElevation = 0.1;
  EXPECT_THROW(orbit::camera::sampleViews(o), orbit::InputError);
  o = options(ViewSampling::Uniform, 3);
  o.minDistance = 3.0;
  o.maxDistance = 2.0;
  EXPECT_THROW(orbit::camera::sampleViews(o), orbit::InputError);
  EXPECT_THROW(orbit::camera::parseViewSampling("spiral"), orbit::InputError);
}

TEST(ViewsPlan, EveryViewLooksAtItsTargetWithTheUpAxisAndNeverFlipsAtThePoles) {
  const orbit::scene::Scene scene = orbit::scene::defaultScene();
  orbit::render::SceneExtent extent;
  extent.center = Vec3(0.5, 0.25, -1.0);
  extent.radius = 2.0;
  ViewSamplingOptions o = options(ViewSampling::Grid, 32);
  o.minDistance = o.maxDistance = 5.0;
  const orbit::render::SequencePlan plan = orbit::render::viewsPlan(scene, extent, o);
  ASSERT_EQ(plan.frames.size(), 32u);
  const Vec3 target = orbit::render::orbitView(scene.camera, extent, 1.0).target;
  for (const orbit::render::SequenceFrame& f : plan.frames) {
    const Vec3 forward = orbit::math::rotate(f.pose.orientation, Vec3(0.0, 0.0, -1.0));
    const Vec3 up = orbit::math::rotate(f.pose.orientation, Vec3(0.0, 1.0, 0.0));
    EXPECT_NEAR(glm::length(target - f.pose.position), 5.0, 1e-9);
    EXPECT_LT(glm::length(glm::normalize(target - f.pose.position) - forward), 1e-9);
    // The camera's up never points down the world's: no view is upside down.
    EXPECT_GE(glm::dot(up, Vec3(0.0, 1.0, 0.0)), -1e-9);
  }
  // Straight above the target (elevation 90° exactly): each view still has a unit up axis at
  // right angles to its view, turned with its azimuth, as the orbit camera has at its pole.
  o = options(ViewSampling::Fibonacci, 4);
  o.minElevation = o.maxElevation = kPi / 2;
  o.minDistance = o.maxDistance = 5.0;
  for (const orbit::render::SequenceFrame& f : orbit::render::viewsPlan(scene, extent, o).frames) {
    const Vec3 forward = orbit::math::rotate(f.pose.orientation, Vec3(0.0, 0.0, -1.0));
    const Vec3 up = orbit::math::rotate(f.pose.orientation, Vec3(0.0, 1.0, 0.0));
    EXPECT_LT(glm::length(forward - Vec3(0.0, -1.0, 0.0)), 1e-9);
    EXPECT_NEAR(glm::length(up), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(up, forward), 0.0, 1e-12);
  }
}

}  // namespace view_sampling_test
