// Uses the installed headers and libraries the way another project would: an intrinsic Euler
// rotation turned into a quaternion (Orbit::math) and the arcball rotation between two points
// of the ball (Orbit::camera). Prints each as "w x y z" with six decimals.
#include <cmath>
#include <cstdio>

#include "camera/arcball.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"

namespace {

void print(const char* name, const orbit::math::Quat& q) {
  std::printf("%s %.6f %.6f %.6f %.6f\n", name, q.w, q.x, q.y, q.z);
}

}  // namespace

int main() {
  orbit::math::EulerAngles e;
  e.seq = orbit::math::EulerSequence::parse("XYZ");
  e.angles = {0.0, std::acos(-1.0) / 6.0, 0.0};  // 30 degrees about Y
  print("euler", orbit::math::toQuat(e));
  const double arc = std::acos(-1.0) / 6.0;  // 30 degrees along the ball's equator
  print("arcball", orbit::camera::arcRotation({0.0, 0.0, 1.0}, {std::sin(arc), 0.0, std::cos(arc)}));
  return 0;
}
