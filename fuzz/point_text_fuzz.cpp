// Fuzz target: `orbit align`'s text point files (scene/point_cloud.hpp's parsePointText, the
// parser behind point files read a block at a time), then what registration does with the
// points first: the k-d tree over them, each point's own nearest neighbour, normals fitted to
// three neighbours (align/normals.hpp) and Horn's method of the set onto itself. Any text either
// is refused with an InputError or gives finite points within a float's range, unit normals, a
// zero distance from each point to the tree, unit or zero fitted normals, and a unit rotation.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "align/nearest.hpp"
#include "align/normals.hpp"
#include "base/error.hpp"
#include "fuzz_checks.hpp"
#include "grow_mutator.hpp"
#include "math/horn.hpp"
#include "scene/point_cloud.hpp"

namespace {

using orbit::fuzz::finite;
using orbit::fuzz::require;
using orbit::fuzz::requireUnit;

void checkRegistration(const orbit::scene::PointCloud& cloud) {
  const orbit::align::NearestPoints tree(cloud.points);
  for (std::size_t i = 0; i < cloud.points.size() && i < 64; ++i)
    require(tree.nearest(cloud.points[i]).distance2 == 0.0, "a point is not at distance 0 from itself");
  if (cloud.points.size() >= 3)
    for (const orbit::math::Vec3& n : orbit::align::estimateNormals(cloud.points, tree, 3)) {
      const double length = glm::length(n);
      require(length == 0.0 || std::abs(length - 1.0) < 1e-9, "a fitted normal neither unit nor zero");
    }
  try {
    const orbit::math::Similarity s = orbit::math::horn(cloud.points, cloud.points, {}, {});
    requireUnit(s.rotation, "Horn's rotation is not unit");
    require(finite(s.translation), "Horn's translation is not finite");
  } catch (const orbit::InputError&) {  // collinear, or fewer than 3 distinct points
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const orbit::scene::PointCloud cloud = orbit::scene::parsePointText(text, "fuzz.xyz");
    require(!cloud.points.empty(), "no points, and no error");
    require(cloud.normals.empty() || cloud.normals.size() == cloud.points.size(), "normals for some points only");
    for (const orbit::math::Vec3& p : cloud.points)
      require(finite(p) && std::abs(p.x) <= 3.5e38 && std::abs(p.y) <= 3.5e38 && std::abs(p.z) <= 3.5e38,
              "a point past a float's range");
    for (const orbit::math::Vec3& n : cloud.normals)
      require(std::abs(glm::length(n) - 1.0) < 1e-12, "a normal that is not unit");
    checkRegistration(cloud);
  } catch (const orbit::InputError&) {
  }
  return 0;
}
