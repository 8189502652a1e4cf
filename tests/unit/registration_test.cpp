// Registration (issue 17): the symmetric eigensolver (math/symmetric_eigen.hpp) against matrices
// built from known eigenpairs; Horn's method (math/horn.hpp) recovering random rigid and similar
// transforms of noiseless points to 1e-12, with weights, coplanar points, a mirrored target (still
// det +1), and the degenerate inputs it refuses; ICP (align/icp.hpp) from within 30° on the
// Stanford bunny moved by a known transform, with noise and partial overlap, point-to-plane in
// fewer iterations than point-to-point; the k-d tree (align/nearest.hpp) against a brute-force
// scan; point files read across block boundaries. The expected transforms are the ones the test
// applied.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "align/icp.hpp"
#include "align/nearest.hpp"
#include "align/normals.hpp"
#include "base/error.hpp"
#include "math/horn.hpp"
#include "math/quaternion.hpp"
#include "math/symmetric_eigen.hpp"
#include "scene/point_cloud.hpp"
#include "temp_dir.hpp"

namespace registration_test {

using orbit::InputError;
using orbit::math::Quat;
using orbit::math::Similarity;
using orbit::math::Vec3;

/// The angle of the rotation that takes a to b, radians: 2 atan2(|v|, |w|) of a* b, accurate
/// for tiny angles (an arccos of the dot product is not: acos(1 - 1e-16) is 1.5e-8).
double angleBetween(const Quat& a, const Quat& b) {
  const Quat r = orbit::math::multiply(orbit::math::conjugate(glm::normalize(a)), glm::normalize(b));
  return 2.0 * std::atan2(glm::length(Vec3(r.x, r.y, r.z)), std::abs(r.w));
}

Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(Quat(g(rng), g(rng), g(rng), g(rng)));
}

std::vector<Vec3> randomPoints(std::mt19937_64& rng, std::size_t n, double spread = 1.0) {
  std::normal_distribution<double> g;
  std::vector<Vec3> p(n);
  for (Vec3& x : p) x = spread * Vec3(g(rng), g(rng), g(rng));
  return p;
}

std::vector<Vec3> moved(const std::vector<Vec3>& p, const Similarity& x) {
  std::vector<Vec3> out;
  for (const Vec3& v : p) out.push_back(orbit::math::apply(x, v));
  return out;
}

TEST(SymmetricEigen, RecoversTheEigenpairsAMatrixWasBuiltFrom) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    // A = Q diag(λ) Qᵀ with Q orthonormal (Gram-Schmidt of random columns), λ spread over
    // magnitudes and signs, two of them equal every fifth trial.
    constexpr std::size_t N = 4;
    std::array<std::array<double, N>, N> q{};
    for (std::size_t c = 0; c < N; ++c) {
      std::array<double, N> v;
      for (double& x : v) x = g(rng);
      for (std::size_t p = 0; p < c; ++p) {
        double d = 0;
        for (std::size_t i = 0; i < N; ++i) d += v[i] * q[p][i];
        for (std::size_t i = 0; i < N; ++i) v[i] -= d * q[p][i];
      }
      double n = 0;
      for (double x : v) n += x * x;
      for (std::size_t i = 0; i < N; ++i) q[c][i] = v[i] / std::sqrt(n);
    }
    std::array<double, N> lambda{7.5, -3.25, 1e-3, -20.0};
    if (trial % 5 == 0) lambda[1] = lambda[2] = 2.0;
    orbit::math::SquareMatrix<N> a{};
    for (std::size_t r = 0; r < N; ++r)
      for (std::size_t c = 0; c < N; ++c)
        for (std::size_t k = 0; k < N; ++k) a[r][c] += q[k][r] * lambda[k] * q[k][c];
    const orbit::math::SymmetricEigen<N> e = orbit::math::symmetricEigen(a);
    std::array<double, N> sorted = lambda;
    std::sort(sorted.rbegin(), sorted.rend());
    for (std::size_t k = 0; k < N; ++k) {
      EXPECT_NEAR(e.values[k], sorted[k], 1e-12 * 20.0) << trial;
      // A v = λ v, |v| = 1.
      double norm = 0, residual = 0;
      for (std::size_t r = 0; r < N; ++r) {
        double av = 0;
        for (std::size_t c = 0; c < N; ++c) av += a[r][c] * e.vectors[k][c];
        residual = std::max(residual, std::abs(av - e.values[k] * e.vectors[k][r]));
        norm += e.vectors[k][r] * e.vectors[k][r];
      }
      EXPECT_LT(residual, 1e-12 * 20.0) << trial;
      EXPECT_NEAR(norm, 1.0, 1e-14) << trial;
    }
  }
}

TEST(Horn, RecoversRandomRigidAndSimilarTransformsOfNoiselessPoints) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<Vec3> source = randomPoints(rng, 5 + trial);
    Similarity truth{randomRotation(rng), Vec3(g(rng), g(rng), g(rng)) * 10.0, 1.0};
    const bool scale = trial % 2 == 1;
    if (scale) truth.scale = std::exp(g(rng));
    const Similarity found = orbit::math::horn(source, moved(source, truth), {}, {scale});
    EXPECT_LT(angleBetween(found.rotation, truth.rotation), 1e-12) << trial;
    EXPECT_LT(glm::length(found.translation - truth.translation), 1e-12 * 10.0) << trial;
    EXPECT_NEAR(found.scale, truth.scale, 1e-12 * truth.scale) << trial;
    EXPECT_GE(found.rotation.w, 0.0);  // canonical
  }
}

TEST(Horn, WeightsCoplanarPointsAndAMirroredTarget) {
  std::mt19937_64 rng(3);
  // Coplanar (z = 0): still exact.
  std::vector<Vec3> plane = randomPoints(rng, 12);
  for (Vec3& p : plane) p.z = 0.0;
  const Similarity truth{randomRotation(rng), Vec3(1, -2, 3), 1.0};
  EXPECT_LT(angleBetween(orbit::math::horn(plane, moved(plane, truth)).rotation, truth.rotation), 1e-12);
  // Weights: a point moved off by a large error with weight 0 changes nothing.
  std::vector<Vec3> source = randomPoints(rng, 10), target = moved(source, truth);
  target[3] += Vec3(50, 0, 0);
  std::vector<double> w(10, 1.0);
  w[3] = 0.0;
  EXPECT_LT(angleBetween(orbit::math::horn(source, target, w).rotation, truth.rotation), 1e-12);
  EXPECT_GT(angleBetween(orbit::math::horn(source, target).rotation, truth.rotation), 1e-3);
  // A mirrored target: the best orthogonal fit would be a reflection; Horn's is a rotation.
  std::vector<Vec3> mirrored = source;
  for (Vec3& p : mirrored) p.x = -p.x;
  // Its rotation is the best one: no other of 2,000 random rotations (each with its best
  // translation, the centroids') leaves a smaller residual.
  const Similarity m = orbit::math::horn(source, mirrored);
  const auto residual = [&](const Quat& q) {
    Vec3 a0(0.0), b0(0.0);
    for (std::size_t i = 0; i < source.size(); ++i) a0 += source[i], b0 += mirrored[i];
    a0 /= double(source.size()), b0 /= double(source.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < source.size(); ++i) {
      const Vec3 d = orbit::math::rotate(q, source[i] - a0) - (mirrored[i] - b0);
      sum += glm::dot(d, d);
    }
    return sum;
  };
  const double best = residual(m.rotation);
  for (int k = 0; k < 2000; ++k) EXPECT_GE(residual(randomRotation(rng)), best - 1e-12) << k;
}

TEST(Horn, DegenerateInputsAreRefusedWithOneLine) {
  std::mt19937_64 rng(4);
  const std::vector<Vec3> good = randomPoints(rng, 6);
  const auto refused = [](std::vector<Vec3> a, std::vector<Vec3> b, const std::string& what) {
    try {
      orbit::math::horn(a, b);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  refused({Vec3(0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(-3, -3, -3)}, {Vec3(0), Vec3(1), Vec3(2), Vec3(3)},
          "collinear or fewer than 3 distinct points");
  refused({Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(4, 5, 6)}, {Vec3(0), Vec3(1), Vec3(0, 1, 0)}, "collinear");
  // Points on a line in a direction no axis has: rounding leaves the scatter's second
  // eigenvalue near 1e-17 of the first, still a line.
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 50; ++k) {
    const Vec3 direction = glm::normalize(randomPoints(rng, 1).front()), start = randomPoints(rng, 1).front();
    std::vector<Vec3> line;
    for (int i = 0; i < 8; ++i) line.push_back(start + u(rng) * direction);
    refused(line, good.size() >= 8 ? std::vector<Vec3>(good.begin(), good.begin() + 8) : randomPoints(rng, 8),
            "collinear");
  }
  refused(good, std::vector<Vec3>(good.begin(), good.end() - 1), "pairs points by index: 6 source and 5 target");
  std::vector<Vec3> nan = good;
  nan[2].y = NAN;
  refused(nan, good, "point 2 is not finite");
  refused({}, {}, "weights sum to zero");
}

// The k-d tree's answers against a brute-force search: every query's nearest point within the
// limit, from many threads in blocks in Morton order, and the k nearest, equal to a scan of all
// points (distances compared in double; the tree works in float, so a tie within float rounding
// may pick either).
TEST(NearestPoints, EqualsABruteForceScanWithAndWithoutALimitAndOrder) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points(600), queries(24000);                  // queries: many blocks a thread
  for (Vec3& p : points) p = Vec3(u(rng), u(rng), 0.2 * u(rng));  // a slab: neighbours near and far
  for (Vec3& q : queries) q = 1.3 * Vec3(u(rng), u(rng), u(rng));
  const orbit::align::NearestPoints tree(points);
  const std::vector<std::uint32_t> order = orbit::align::spatialOrder(queries);
  ASSERT_EQ(order.size(), queries.size());
  std::vector<bool> seen(queries.size());
  for (const std::uint32_t i : order) seen.at(i) = true;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), std::ptrdiff_t(queries.size())) << "not a permutation";
  for (const double limit : {std::numeric_limits<double>::infinity(), 0.3}) {
    const auto hits = tree.nearest(queries, order, limit * limit);
    const auto plain = tree.nearest(queries, {}, limit * limit);
    std::size_t found = 0;
    for (std::size_t i = 0; i < queries.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (const Vec3& p : points) best = std::min(best, glm::dot(queries[i] - p, queries[i] - p));
      EXPECT_EQ(hits[i].index, plain[i].index) << i;
      if (best > limit * limit * (1 + 1e-5)) {
        EXPECT_FALSE(std::isfinite(hits[i].distance2)) << "query " << i << " found a point past the limit";
        continue;
      }
      if (best < limit * limit * (1 - 1e-5)) {
        ASSERT_TRUE(std::isfinite(hits[i].distance2)) << "query " << i;
      }
      if (!std::isfinite(hits[i].distance2)) continue;
      ++found;
      // Coordinates below 1.3·√3 in float are each off by at most 1.3e-7·√3; so a distance d by
      // 2.7e-7, and d² by 2·d·2.7e-7 and a little.
      const double tolerance = 6e-7 * std::sqrt(best) + 1e-13;
      const Vec3 d = queries[i] - points[hits[i].index];
      EXPECT_NEAR(glm::dot(d, d), best, tolerance) << "query " << i;
      EXPECT_NEAR(hits[i].distance2, best, tolerance) << "query " << i;
    }
    EXPECT_GT(found, queries.size() / 4);
    if (std::isfinite(limit)) {
      EXPECT_LT(found, queries.size());  // the limit left some out
    }
  }
  // The k nearest, nearest first: their distances are the scan's k smallest (within the float
  // rounding above); k past the point count gives every point once; k = 0 none.
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < 500; ++i) {
    std::vector<double> all;
    for (const Vec3& p : points) all.push_back(glm::dot(queries[i] - p, queries[i] - p));
    std::sort(all.begin(), all.end());
    tree.nearestK(queries[i], 7, near);
    ASSERT_EQ(near.size(), 7u);
    for (std::size_t r = 0; r < near.size(); ++r) {
      const Vec3 d = queries[i] - points[near[r]];
      EXPECT_NEAR(glm::dot(d, d), all[r], 6e-7 * std::sqrt(all[r]) + 1e-13) << "query " << i << ", rank " << r;
    }
  }
  const std::vector<Vec3> five(points.begin(), points.begin() + 5);
  const orbit::align::NearestPoints small(five);
  small.nearestK(Vec3(0.0), 9, near);
  std::sort(near.begin(), near.end());
  EXPECT_EQ(near, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  small.nearestK(Vec3(0.0), 0, near);
  EXPECT_TRUE(near.empty());
}

// Normals fitted to neighbourhoods: exact on a plane in any orientation, within the cap's own
// tilt on a sphere, zero where the neighbours lie on a line or on one point.
TEST(EstimatedNormals, AreThePlanesNormalUpToSignAndZeroWhereNoPlaneIsSpanned) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Quat turn = randomRotation(rng);
  std::vector<Vec3> plane(5000);
  for (Vec3& p : plane) p = orbit::math::rotate(turn, Vec3(u(rng), u(rng), 0.0)) + Vec3(3.0, -2.0, 1.0);
  const Vec3 n = orbit::math::rotate(turn, Vec3(0.0, 0.0, 1.0));
  for (const Vec3& m : orbit::align::estimateNormals(plane, orbit::align::NearestPoints(plane), 8))
    ASSERT_NEAR(std::abs(glm::dot(m, n)), 1.0, 1e-12) << "a plane's normal";
  // A unit sphere sampled at 20,000 points: a point's 12 nearest lie within about r = 0.05 of it.
  // The plane that fits them is normal to the radius through their middle, which lies off the
  // point by at most r (radians), the neighbourhood's own radius: 0.1 bounds the worst with room.
  // Random neighbours, spread round the point, put their middle off it by about r/√12 ≈ 0.015
  // at most typically, and the median well below (0.006 here): 0.015 bounds the median.
  std::normal_distribution<double> g;
  std::vector<Vec3> sphere(20000);
  for (Vec3& p : sphere) p = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
  const std::vector<Vec3> fitted = orbit::align::estimateNormals(sphere, orbit::align::NearestPoints(sphere), 12);
  std::vector<double> tilt;
  for (std::size_t i = 0; i < sphere.size(); ++i) {
    ASSERT_NEAR(glm::length(fitted[i]), 1.0, 1e-12);
    tilt.push_back(std::acos(std::min(1.0, std::abs(glm::dot(fitted[i], sphere[i])))));
  }
  std::sort(tilt.begin(), tilt.end());
  EXPECT_LT(tilt.back(), 0.1) << "the worst normal on a sphere, radians";
  EXPECT_LT(tilt[tilt.size() / 2], 0.015) << "the median normal on a sphere, radians";
  std::vector<Vec3> line(300);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = Vec3(1.0, 2.0, 3.0) + double(i) * Vec3(0.3, -0.1, 0.2);
  for (const Vec3& m : orbit::align::estimateNormals(line, orbit::align::NearestPoints(line), 5))
    ASSERT_EQ(m, Vec3(0.0)) << "points on a line span no plane";
  const std::vector<Vec3> same(10, Vec3(0.5));
  for (const Vec3& m : orbit::align::estimateNormals(same, orbit::align::NearestPoints(same), 4))
    ASSERT_EQ(m, Vec3(0.0)) << "one point spans no plane";
  EXPECT_THROW(orbit::align::estimateNormals(same, orbit::align::NearestPoints(same), 2), std::invalid_argument);
}

TEST(Icp, ConvergesOnTheBunnyFromWithin30DegreesWithAndWithoutNoiseAndPartialOverlap) {
  const std::filesystem::path path = std::filesystem::path(ORBIT_SHARED_MODELS) / "stanford-bunny.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << ORBIT_SHARED_MODELS << " lacks the Stanford bunny";
  const orbit::scene::PointCloud cloud = orbit::scene::loadPointCloud(path.string());
  // The target: every vertex, with its normal. The source: every 4th vertex, moved by the
  // inverse of `truth` (a 23° turn and a shift of a tenth of the bunny), either as it is or cut
  // to the 80% with x above the 20th percentile (partial overlap) with Gaussian noise of 0.1% of
  // the bunny's size (0.155) on each coordinate.
  const std::vector<Vec3>& target = cloud.points;
  std::vector<double> xs;
  for (const Vec3& p : cloud.points) xs.push_back(p.x);
  std::nth_element(xs.begin(), xs.begin() + long(xs.size() / 5), xs.end());
  const double cut = xs[xs.size() / 5], size = 0.155;
  const Quat turn =
      orbit::math::normalize(Quat(std::cos(0.2), 0.3 * std::sin(0.2), 0.8 * std::sin(0.2), -0.52 * std::sin(0.2)));
  const Similarity truth{turn, Vec3(0.01, -0.02, 0.015), 1.0};
  const Quat back = orbit::math::conjugate(turn);
  const Similarity inverse{back, -orbit::math::rotate(back, truth.translation), 1.0};
  for (const bool noisy : {false, true}) {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 1e-3 * size);
    std::vector<Vec3> source;
    for (std::size_t i = 0; i < cloud.points.size(); i += 4) {
      if (noisy && cloud.points[i].x <= cut) continue;
      const Vec3 offset = noisy ? Vec3(noise(rng), noise(rng), noise(rng)) : Vec3(0.0);
      source.push_back(orbit::math::apply(inverse, cloud.points[i] + offset));
    }
    int iterations[3] = {0, 0, 0};
    // Point-to-point, point-to-plane with the file's normals, and with normals fitted to each
    // target vertex's 10 nearest (align/normals.hpp; their signs arbitrary).
    for (const int variant : {0, 1, 2}) {
      orbit::align::IcpOptions o;
      o.method = variant == 0 ? orbit::align::Method::PointToPoint : orbit::align::Method::PointToPlane;
      o.maxDistance = 0.5 * size;
      o.criteria.maxIterations = 200;
      const std::vector<Vec3> normals =
          variant == 2 ? orbit::align::estimateNormals(target, orbit::align::NearestPoints(target), 10) : cloud.normals;
      const orbit::align::IcpResult r = orbit::align::icp(source, target, normals, o, orbit::align::cpuPoser(source));
      const std::string what =
          std::string(noisy ? "noisy, partial" : "exact") + (variant == 0   ? " point-to-point"
                                                             : variant == 1 ? " point-to-plane"
                                                                            : " point-to-plane, estimated normals");
      // Without noise the source is a subset of the target: ICP reaches it to rounding. With
      // noise of σ = 0.1% of the size on ~7,000 points the least-squares pose is uncertain by
      // about σ/√n ≈ 2e-6 in translation and as much over the bunny's radius in angle; 0.05° and
      // 0.02% of the size leave room for the pairing's own bias (a noisy point's nearest target
      // vertex is not its own).
      EXPECT_LT(angleBetween(r.transform.rotation, truth.rotation), orbit::math::radians(noisy ? 0.05 : 1e-6)) << what;
      EXPECT_LT(glm::length(r.transform.translation - truth.translation), (noisy ? 2e-4 : 1e-8) * size) << what;
      EXPECT_EQ(r.stopped, "converged") << what;
      EXPECT_GT(r.fitness, 0.999) << what;
      iterations[variant] = r.iterations;
    }
    EXPECT_LT(iterations[2], iterations[0])
        << (noisy ? "noisy: " : "exact: ") << "point-to-plane (estimated normals) took " << iterations[2]
        << " iterations, point-to-point " << iterations[0];
    EXPECT_LT(iterations[1], iterations[0]) << (noisy ? "noisy: " : "exact: ") << "point-to-plane took "
                                            << iterations[1] << " iterations, point-to-point " << iterations[0];
  }
}

TEST(Icp, TrimmingAndTheMaximumDistanceIgnoreOutliersAndPartialOverlap) {
  const std::filesystem::path path = std::filesystem::path(ORBIT_SHARED_MODELS) / "stanford-bunny.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << ORBIT_SHARED_MODELS << " lacks the Stanford bunny";
  const orbit::scene::PointCloud cloud = orbit::scene::loadPointCloud(path.string());
  // Both sets partial: the target the vertices with x below the 80th percentile, the source every
  // 3rd vertex with x above the 20th, moved by the inverse of a 15° turn; and 5% of the source
  // replaced by outliers 0.3 away: about 30% of the source has no partner. Trimmed (35%)
  // point-to-point ICP finds the transform; without
  // trimming or a maximum distance the outliers and the parts without partners pull it off.
  std::vector<double> xs;
  for (const Vec3& p : cloud.points) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  const double low = xs[xs.size() / 5], high = xs[xs.size() * 4 / 5];
  const Quat turn = glm::angleAxis(orbit::math::radians(15.0), glm::normalize(Vec3(0.2, 1.0, 0.3)));
  const Similarity truth{turn, Vec3(0.005, 0.01, -0.004), 1.0};
  const Quat back = orbit::math::conjugate(turn);
  const Similarity inverse{back, -orbit::math::rotate(back, truth.translation), 1.0};
  std::vector<Vec3> target, source;
  for (const Vec3& p : cloud.points)
    if (p.x < high) target.push_back(p);
  for (std::size_t i = 0; i < cloud.points.size(); i += 3)
    if (cloud.points[i].x > low)
      source.push_back(orbit::math::apply(inverse, cloud.points[i] + (i % 60 == 0 ? Vec3(0.0, 0.3, 0.0) : Vec3(0.0))));
  orbit::align::IcpOptions trimmed;
  trimmed.trim = 0.35;
  trimmed.criteria.maxIterations = 200;
  const orbit::align::IcpResult t = orbit::align::icp(source, target, {}, trimmed, orbit::align::cpuPoser(source));
  EXPECT_LT(angleBetween(t.transform.rotation, truth.rotation), orbit::math::radians(0.01)) << t.stopped;
  EXPECT_NEAR(t.fitness, 0.65, 0.01);  // the kept pairs' share
  orbit::align::IcpOptions plain = trimmed;
  plain.trim = 0.0;
  const orbit::align::IcpResult p = orbit::align::icp(source, target, {}, plain, orbit::align::cpuPoser(source));
  EXPECT_GT(angleBetween(p.transform.rotation, truth.rotation), orbit::math::radians(0.5))
      << "the outliers should have pulled the untrimmed registration off";
  // A maximum distance too small for any pair: nothing is solved.
  orbit::align::IcpOptions tiny = trimmed;
  tiny.maxDistance = 1e-9;
  const orbit::align::IcpResult none = orbit::align::icp(source, target, {}, tiny, orbit::align::cpuPoser(source));
  EXPECT_EQ(none.iterations, 0);
  EXPECT_EQ(none.stopped, "too few pairs");
  EXPECT_EQ(none.fitness, 0.0);
}

TEST(Icp, BadOptionsAreRefused) {
  std::mt19937_64 rng(6);
  const std::vector<Vec3> p = randomPoints(rng, 20);
  const auto poser = orbit::align::cpuPoser(p);
  orbit::align::IcpOptions o;
  o.trim = 1.0;
  EXPECT_THROW(orbit::align::icp(p, p, {}, o, poser), InputError);
  o = {};
  o.maxDistance = 0.0;
  EXPECT_THROW(orbit::align::icp(p, p, {}, o, poser), InputError);
  o = {};
  o.method = orbit::align::Method::PointToPlane;
  EXPECT_THROW(orbit::align::icp(p, p, {}, o, poser), InputError);  // no normals
  EXPECT_THROW(orbit::align::icp({p.data(), 2}, p, {}, {}, poser), InputError);
}

// Point files are read in 64 KiB blocks: lines that straddle two blocks (or several, a long
// comment), CRLF endings, a last line without its newline, and an error's line number far into
// the file, against the numbers the test wrote.
TEST(PointFile, LinesAcrossReadingBlocksAreReadWhole) {
  const orbit::testing::TempDir dir;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::string text = "# " + std::string(200'000, 'c') + "\n";  // a comment longer than three blocks
  std::vector<Vec3> expected(30'000), normals(expected.size());
  char line[160];
  for (std::size_t i = 0; i < expected.size(); ++i) {
    expected[i] = Vec3(u(rng), u(rng), u(rng));
    normals[i] = glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0.0, 0.0, 30.0));
    std::snprintf(line, sizeof line, "%.17g\t%.17g %.17g  %.17g %.17g %.17g%s", expected[i].x, expected[i].y,
                  expected[i].z, normals[i].x, normals[i].y, normals[i].z, i % 3 == 0 ? "\r\n" : "\n");
    text += line;
  }
  text.pop_back();  // the last line ends without a newline
  ASSERT_GT(text.size(), std::size_t{20} << 16);
  const orbit::scene::PointCloud cloud = orbit::scene::loadPointCloud(dir.write("points.xyz", text).string());
  ASSERT_EQ(cloud.points.size(), expected.size());
  ASSERT_EQ(cloud.normals.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(cloud.points[i], expected[i]) << "point " << i;  // %.17g round-trips exactly
    ASSERT_NEAR(glm::distance(cloud.normals[i], normals[i]), 0.0, 1e-15) << "normal " << i;
  }
  text += "\n1 2 three\n";
  try {
    orbit::scene::loadPointCloud(dir.write("bad.xyz", text).string());
    FAIL() << "a bad line was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xyz: line 30002: 'three' is not a number"), std::string::npos)
        << e.what();
  }
  // Normals of any magnitude come out unit, those whose squares underflow too.
  const orbit::scene::PointCloud tiny = orbit::scene::loadPointCloud(
      dir.write("tiny.xyz", "0 0 0 0 0 1e-160\n1 0 0 -1e-300 0 0\n0 1 0 1e30 1e30 0\n").string());
  ASSERT_EQ(tiny.normals.size(), 3u);
  EXPECT_EQ(tiny.normals[0], Vec3(0.0, 0.0, 1.0));
  EXPECT_EQ(tiny.normals[1], Vec3(-1.0, 0.0, 0.0));
  EXPECT_NEAR(glm::distance(tiny.normals[2], Vec3(std::sqrt(0.5), std::sqrt(0.5), 0.0)), 0.0, 1e-15);
  // What is not a UTF-8 file of points is refused before any line is read.
  const auto refused = [](const std::string& path) {
    try {
      orbit::scene::loadPointCloud(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  EXPECT_NE(refused(dir.write("utf16.xyz", std::string("\xFF\xFE"
                                                       "1\0 \0"
                                                       "2\0 \0"
                                                       "3\0",
                                                       12))
                        .string())
                .find("is UTF-16"),
            std::string::npos);
  EXPECT_NE(refused(dir.path().string()).find("is a directory"), std::string::npos);
  EXPECT_NE(refused(dir.file("missing.xyz")).find("does not exist"), std::string::npos);
}

}  // namespace registration_test
