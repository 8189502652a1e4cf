// Shoemake's arcball against arcball.hpp and docs/design.md ("Conventions", binding): the screen to
// ball mapping, the double-angle drag, a drag that depends only on its endpoints, constraint
// axes, and unit length over many drags. Expected values come from the formulas as stated
// (worked by hand or recomputed here), never from the code under test.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "camera/arcball.hpp"
#include "camera/camera_geometry.hpp"
#include "camera/orbit_controller.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

namespace orbit::camera {
namespace arcball_test {

using math::Quat;
using math::Vec3;
using orbit::testing::rotationDiff;

constexpr double kTol = 1e-12;

void expectNear(const Vec3& a, const Vec3& b, double tol = kTol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Vec3 vectorPart(const Quat& q) { return {q.x, q.y, q.z}; }

/// The rotation angle in [0, π] of a unit quaternion, from its components.
double rotationAngle(const Quat& q) { return 2.0 * std::atan2(glm::length(vectorPart(q)), std::abs(q.w)); }

/// docs/design.md's ball mapping written out again: pixel -> ball, radius min(w, h) / 2, y up.
Vec3 designBallPoint(double w, double h, double x, double y) {
  const double r = std::min(w, h) / 2.0;
  const Vec3 p{(x - w / 2.0) / r, (h / 2.0 - y) / r, 0.0};
  const double r2 = p.x * p.x + p.y * p.y;
  if (r2 >= 1.0) return p / std::sqrt(r2);
  return {p.x, p.y, std::sqrt(1.0 - r2)};
}

const Viewport kWide{800.0, 600.0};  // radius 300, centre (400, 300)
const Viewport kTall{600.0, 800.0};  // radius 300, centre (300, 400)

TEST(ArcballBallPoint, FarAndNonFinitePointsStayOnTheBall) {
  // Far beyond the window the point is on the rim, in its direction, without overflow.
  expectNear(ballPoint(kWide, 1e300, 300.0), {1.0, 0.0, 0.0});
  expectNear(ballPoint(kWide, 400.0, -1e300), {0.0, 1.0, 0.0});
  expectNear(ballPoint(kWide, std::nan(""), 10.0), {0.0, 0.0, 1.0});
  expectNear(ballPoint(kWide, std::numeric_limits<double>::infinity(), 10.0), {0.0, 0.0, 1.0});
}

TEST(ArcballBallPoint, CentreIsTheFrontOfTheBall) {
  expectNear(ballPoint(kWide, 400.0, 300.0), {0.0, 0.0, 1.0});
  expectNear(ballPoint(kTall, 300.0, 400.0), {0.0, 0.0, 1.0});
}

TEST(ArcballBallPoint, RimHasZeroDepth) {
  expectNear(ballPoint(kWide, 700.0, 300.0), {1.0, 0.0, 0.0});
  expectNear(ballPoint(kWide, 100.0, 300.0), {-1.0, 0.0, 0.0});
  expectNear(ballPoint(kWide, 400.0, 0.0), {0.0, 1.0, 0.0});
  expectNear(ballPoint(kWide, 400.0, 600.0), {0.0, -1.0, 0.0});
  // (0.6, 0.8) is on the rim; 0.6² + 0.8² rounds to within an ulp of 1, and the depth is the
  // square root of that rounding error, hence the looser tolerance on z.
  const Vec3 p = ballPoint(kWide, 400.0 + 180.0, 300.0 - 240.0);
  EXPECT_NEAR(p.x, 0.6, kTol);
  EXPECT_NEAR(p.y, 0.8, kTol);
  EXPECT_NEAR(p.z, 0.0, 3e-8);
}

TEST(ArcballBallPoint, OutsideTheBallGoesToTheRimAlongTheSameDirection) {
  // Three and four radii out: direction (0.6, 0.8), pulled onto the unit circle.
  expectNear(ballPoint(kWide, 400.0 + 900.0, 300.0 - 1200.0), {0.6, 0.8, 0.0});
  // Far outside, in every direction, including past the viewport's corners.
  for (int i = 0; i < 36; ++i) {
    const double a = i * math::kPi / 18.0;
    for (double reach : {1.5, 10.0, 1e6}) {
      const Vec3 p = ballPoint(kWide, 400.0 + 300.0 * reach * std::cos(a), 300.0 - 300.0 * reach * std::sin(a));
      EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
      EXPECT_EQ(p.z, 0.0);
      EXPECT_NEAR(p.x, std::cos(a), 1e-9);
      EXPECT_NEAR(p.y, std::sin(a), 1e-9);
    }
  }
}

TEST(ArcballBallPoint, ScreenYDownIsBallYUp) {
  const double z = std::sqrt(0.75);
  expectNear(ballPoint(kWide, 400.0, 150.0), {0.0, 0.5, z});   // above the centre on screen
  expectNear(ballPoint(kWide, 400.0, 450.0), {0.0, -0.5, z});  // below it
  expectNear(ballPoint(kWide, 550.0, 300.0), {0.5, 0.0, z});   // x is not flipped
}

TEST(ArcballBallPoint, NonSquareViewportUsesTheShorterSideAsDiameter) {
  const double z = std::sqrt(0.75);
  // Wide: 150 px right of the centre is half the radius 300 (not 150 / 400 = 0.375).
  expectNear(ballPoint(kWide, 550.0, 300.0), {0.5, 0.0, z});
  expectNear(ballPoint(kWide, 700.0, 300.0), {1.0, 0.0, 0.0});
  // Tall: the radius is min(600, 800) / 2 = 300 vertically too.
  expectNear(ballPoint(kTall, 300.0, 250.0), {0.0, 0.5, z});
  expectNear(ballPoint(kTall, 300.0, 100.0), {0.0, 1.0, 0.0});
  expectNear(ballPoint(kTall, 600.0, 400.0), {1.0, 0.0, 0.0});
}

TEST(ArcballBallPoint, AlwaysUnitLengthFacingTheViewer) {
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> x(-400.0, 1200.0), y(-300.0, 900.0);
  for (int i = 0; i < 2000; ++i) {
    const double px = x(rng), py = y(rng);
    const Vec3 p = ballPoint(kWide, px, py);
    ASSERT_NEAR(glm::length(p), 1.0, 1e-15);
    ASSERT_GE(p.z, 0.0);
    ASSERT_LT(orbit::testing::maxAbsDiff(p, designBallPoint(800.0, 600.0, px, py)), 1e-15);
  }
}

TEST(Arcball, DragFromTheCentreToTheRimIsAHalfTurn) {
  Arcball ball(kWide);
  ball.begin(400.0, 300.0);
  // (0,0,1) x (1,0,0) = (0,1,0), dot 0: the half turn about +Y.
  EXPECT_LT(rotationDiff(ball.update(700.0, 300.0), Quat(0.0, 0.0, 1.0, 0.0)), 1e-15);
  // Up to the top rim: (0,0,1) x (0,1,0) = (-1,0,0), a half turn about the x axis.
  EXPECT_LT(rotationDiff(ball.update(400.0, 0.0), Quat(0.0, -1.0, 0.0, 0.0)), 1e-15);
  // Beyond the rim the ball point stays on the rim: still a half turn.
  EXPECT_NEAR(rotationAngle(ball.update(5000.0, 300.0)), math::kPi, 1e-15);
}

TEST(Arcball, TurnsByTwiceTheArcAboutTheCrossProduct) {
  Arcball ball(kWide);
  ball.begin(400.0, 300.0);
  // Half a radius to the right: an arc of 30°, so a 60° turn about +Y; the front of the model
  // (+Z, facing the viewer) swings to the right (+X).
  const Quat q = ball.update(550.0, 300.0);
  EXPECT_LT(rotationDiff(q, Quat(std::sqrt(3.0) / 2.0, 0.0, 0.5, 0.0)), 1e-15);
  expectNear(math::rotate(q, {0.0, 0.0, 1.0}), {std::sin(math::kPi / 3.0), 0.0, std::cos(math::kPi / 3.0)});

  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0);
  for (int i = 0; i < 2000; ++i) {
    const double x0 = x(rng), y0 = y(rng), x1 = x(rng), y1 = y(rng);
    const Vec3 p0 = designBallPoint(800.0, 600.0, x0, y0), p1 = designBallPoint(800.0, 600.0, x1, y1);
    ball.begin(x0, y0);
    const Quat d = ball.update(x1, y1);
    ASSERT_NEAR(math::norm(d), 1.0, 1e-15);
    const double arc = std::atan2(glm::length(glm::cross(p0, p1)), glm::dot(p0, p1));
    // The double-angle property: twice the arc, folded into [0, π] as a rotation angle.
    const double expected = std::min(2.0 * arc, 2.0 * math::kPi - 2.0 * arc);
    ASSERT_NEAR(rotationAngle(d), expected, 1e-12);
    if (arc > 1e-6 && arc < math::kPi / 2.0 - 1e-6) {
      ASSERT_LT(glm::length(glm::cross(glm::normalize(vectorPart(d)), glm::normalize(glm::cross(p0, p1)))), 1e-12);
      ASSERT_GT(glm::dot(vectorPart(d), glm::cross(p0, p1)), 0.0);  // same sense, not just the same line
    }
    ball.end();
  }
}

TEST(Arcball, IsIdentityWhenNotDragging) {
  Arcball ball(kWide);
  EXPECT_FALSE(ball.dragging());
  EXPECT_EQ(ball.update(700.0, 300.0), Quat(1.0, 0.0, 0.0, 0.0));
  ball.begin(400.0, 300.0);
  EXPECT_TRUE(ball.dragging());
  ball.end();
  EXPECT_FALSE(ball.dragging());
  EXPECT_EQ(ball.update(700.0, 300.0), Quat(1.0, 0.0, 0.0, 0.0));
}

TEST(Arcball, DependsOnlyOnTheDragsEndpoints) {
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> x(-100.0, 900.0), y(-100.0, 700.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double x0 = x(rng), y0 = y(rng), x1 = x(rng), y1 = y(rng);
    Arcball wandering(kWide), direct(kWide);
    wandering.begin(x0, y0);
    for (int i = 0; i < 500; ++i) wandering.update(x(rng), y(rng));
    direct.begin(x0, y0);
    ASSERT_LT(rotationDiff(wandering.update(x1, y1), direct.update(x1, y1)), kTol);

    // The same through the controller, which could have accumulated step by step: a wiggly
    // drag with many motion events ends where a single jump to the same pixel does.
    const Bookmark start{{0.5, -1.0, 2.0}, 3.0, orbitOrientation(0.4, 0.3)};
    OrbitController many(kWide, start), once(kWide, start);
    many.grabBegin(x0, y0);
    for (int i = 0; i < 500; ++i) many.grabUpdate(x(rng), y(rng));
    many.grabUpdate(x1, y1);
    once.grabBegin(x0, y0);
    once.grabUpdate(x1, y1);
    ASSERT_LT(rotationDiff(many.bookmark().orientation, once.bookmark().orientation), kTol);
  }
}

/// True when q is the identity or a rotation about `axis` (either sense).
::testing::AssertionResult isAbout(const Quat& q, const Vec3& axis) {
  const Vec3 v = vectorPart(q);
  const double off = glm::length(glm::cross(v, axis));
  if (off < kTol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "vector part (" << v.x << ", " << v.y << ", " << v.z
                                       << ") is off the axis by " << off;
}

TEST(ArcballConstraint, CameraAxesGiveRotationsAboutTheChosenAxis) {
  const std::vector<Vec3> axes{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  Arcball ball(kWide);
  ball.setConstraintAxes(axes);
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> x(-200.0, 1000.0), y(-200.0, 800.0);
  int used[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    ball.begin(x(rng), y(rng));
    ASSERT_TRUE(ball.activeAxis().has_value());
    const std::size_t k = *ball.activeAxis();
    ++used[k];
    const Quat q = ball.update(x(rng), y(rng));
    ASSERT_NEAR(math::norm(q), 1.0, 1e-15);
    ASSERT_TRUE(isAbout(q, axes[k]));
    ball.end();
  }
  // Every axis was picked somewhere, so the check above covered all three.
  EXPECT_GT(used[0], 100);
  EXPECT_GT(used[1], 100);
  EXPECT_GT(used[2], 100);
}

TEST(ArcballConstraint, ATiltedAxisGivesRotationsAboutIt) {
  for (const Vec3 axis : {glm::normalize(Vec3(1.0, 2.0, 3.0)), glm::normalize(Vec3(-0.3, 0.1, 0.95)),
                          glm::normalize(Vec3(0.7, -0.7, 0.1))}) {
    Arcball ball(kWide);
    ball.setConstraintAxes({axis});
    std::mt19937 rng(9u);
    std::uniform_real_distribution<double> x(-200.0, 1000.0), y(-200.0, 800.0);
    for (int i = 0; i < 2000; ++i) {
      ball.begin(x(rng), y(rng));
      ASSERT_EQ(ball.activeAxis(), std::optional<std::size_t>(0));
      ASSERT_TRUE(isAbout(ball.update(x(rng), y(rng)), axis));
    }
  }
}

TEST(ArcballConstraint, ConstraintsTakeEffectAtTheNextPress) {
  Arcball ball(kWide);
  ball.begin(400.0, 300.0);
  ball.setConstraintAxes({{0.0, 0.0, 1.0}});
  EXPECT_FALSE(ball.activeAxis().has_value());  // the drag in progress stays free
  ball.end();
  ball.begin(400.0, 300.0);
  EXPECT_EQ(ball.activeAxis(), std::optional<std::size_t>(0));
  ball.setConstraintAxes({});
  ball.begin(400.0, 300.0);
  EXPECT_FALSE(ball.activeAxis().has_value());
}

TEST(ArcballConstraint, ConstrainToAxisLandsOnTheGreatCircleFacingTheViewer) {
  std::mt19937 rng(13u);
  std::uniform_real_distribution<double> x(-200.0, 1000.0), y(-200.0, 800.0);
  orbit::testing::RandomRotations rnd(17u);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 axis = rnd.unitVector();
    const Vec3 p = ballPoint(kWide, x(rng), y(rng));
    const Vec3 c = constrainToAxis(p, axis);
    ASSERT_NEAR(glm::length(c), 1.0, 1e-15);
    ASSERT_NEAR(glm::dot(c, axis), 0.0, 1e-14);
    ASSERT_GE(c.z, 0.0);
  }
  // A point already on the circle stays put.
  expectNear(constrainToAxis(glm::normalize(Vec3(0.3, 0.0, 0.8)), {0.0, 1.0, 0.0}),
             glm::normalize(Vec3(0.3, 0.0, 0.8)));
  // A point on the axis itself still gets a point of the circle, not NaN.
  const Vec3 onAxis = constrainToAxis({0.0, 0.0, 1.0}, {0.0, 0.0, 1.0});
  EXPECT_NEAR(glm::length(onAxis), 1.0, 1e-15);
  EXPECT_NEAR(onAxis.z, 0.0, 1e-15);
}

TEST(ArcballConstraint, NearestAxisIsTheOneWhoseCirclePassesClosest) {
  const std::vector<Vec3> axes{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  // Just above the horizontal line through the centre: on (nearly) the circle around +Y.
  EXPECT_EQ(nearestAxis(ballPoint(kWide, 520.0, 294.0), axes), 1u);
  // Just right of the vertical line: the circle around +X.
  EXPECT_EQ(nearestAxis(ballPoint(kWide, 406.0, 180.0), axes), 0u);
  // Near the rim: the circle around the view axis +Z, which is the rim itself.
  EXPECT_EQ(nearestAxis(ballPoint(kWide, 400.0 + 200.0, 300.0 - 210.0), axes), 2u);
  // Arcball::begin uses that choice.
  Arcball ball(kWide);
  ball.setConstraintAxes(axes);
  ball.begin(520.0, 294.0);
  EXPECT_EQ(ball.activeAxis(), std::optional<std::size_t>(1));

  // For coordinate axes no projection falls behind the ball, so the nearest circle is the one
  // around the axis most nearly perpendicular to p: the smallest |p·axis|.
  std::mt19937 rng(19u);
  std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p = designBallPoint(800.0, 600.0, x(rng), y(rng));
    const double c[3] = {std::abs(p.x), std::abs(p.y), std::abs(p.z)};
    const std::size_t best = static_cast<std::size_t>(std::min_element(c, c + 3) - c);
    const double second = std::min(c[(best + 1) % 3], c[(best + 2) % 3]);
    if (second - c[best] < 1e-6) continue;  // a near tie: either answer is right
    ++checked;
    ASSERT_EQ(nearestAxis(p, axes), best) << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_GT(checked, 4900);
}

TEST(ArcballConstraint, NearestAxisPicksACloseTiltedCircle) {
  // Two tilted axes; p is built on the first one's circle (p ⟂ a0), well off the second's.
  const Vec3 a0 = glm::normalize(Vec3(1.0, 1.0, 0.2));
  const Vec3 a1 = glm::normalize(Vec3(-1.0, 1.0, 0.1));
  const Vec3 top = glm::normalize(Vec3(0.0, 0.0, 1.0) - a0 * a0.z);  // the circle's point nearest the viewer
  const Vec3 side = glm::cross(a0, top);
  const Vec3 p = std::cos(0.8) * top + std::sin(0.8) * side;
  ASSERT_NEAR(glm::dot(p, a0), 0.0, 1e-15);
  ASSERT_GT(p.z, 0.0);
  ASSERT_GT(std::abs(glm::dot(p, a1)), 0.3);
  EXPECT_EQ(nearestAxis(p, {a0, a1}), 0u);
  EXPECT_EQ(nearestAxis(p, {a1, a0}), 1u);
}

TEST(Arcball, TenThousandDragsKeepTheCameraUnitLength) {
  const Viewport viewport{640.0, 480.0};
  const Bookmark start{{0.0, 0.0, 0.0}, 4.0, orbitOrientation(0.3, 0.2)};
  OrbitController controller(viewport, start);
  ASSERT_EQ(controller.mode(), OrbitMode::Free);
  std::mt19937 rng(20240601u);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0), step(-20.0, 20.0);
  double worstNorm = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double x0 = x(rng), y0 = y(rng);
    controller.grabBegin(x0, y0);
    controller.grabUpdate(x0 + step(rng), y0 + step(rng));
    controller.grabEnd();
    worstNorm = std::max(worstNorm, std::abs(math::norm(controller.bookmark().orientation) - 1.0));
    ASSERT_LT(worstNorm, 1e-12) << "after drag " << i;
  }
  // Renormalized after every drag, C stays at rounding level; products left unnormalized drift
  // to about 4e-13 over these same drags, so this bound tells the two apart.
  EXPECT_LT(worstNorm, 1e-15);
  // The camera is still on its sphere about the target.
  EXPECT_NEAR(glm::length(controller.pose().position - start.target), 4.0, 1e-11);
  EXPECT_EQ(controller.bookmark().distance, 4.0);
}

}  // namespace arcball_test
}  // namespace orbit::camera
