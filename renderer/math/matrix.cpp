#include "math/matrix.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/matrix.hpp>

#include "base/error.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

bool finite(const Mat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

double frobenius(const Mat3& m) {
  double sum = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) sum += m[c][r] * m[c][r];
  return std::sqrt(sum);
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// Refuses what has no nearest rotation: non-finite, degenerate and reflecting matrices.
void requireProperLinearMap(const Mat3& m) {
  if (!finite(m)) throw InputError("matrix is not finite");
  const double det = glm::determinant(m);
  const double scale = frobenius(m) / std::sqrt(3.0);  // 1 for a rotation
  if (!(std::abs(det) > 1e-12 * scale * scale * scale))
    throw InputError("matrix is degenerate (determinant " + formatNumber(det) + "), not a rotation");
  if (det < 0.0) throw InputError("matrix is a reflection (determinant " + formatNumber(det) + "), not a rotation");
}

/// The unit quaternion of an exact rotation matrix (Shepperd): solve for the largest component
/// from the diagonal, then the other three from sums and differences of off-diagonal pairs, so
/// no square root of a small difference is ever taken.
Quat shepperd(const Mat3& r) {
  const double r00 = at(r, 0, 0), r11 = at(r, 1, 1), r22 = at(r, 2, 2);
  const double trace = r00 + r11 + r22;
  Quat q;
  if (trace >= r00 && trace >= r11 && trace >= r22) {
    const double w4 = 2.0 * std::sqrt(1.0 + trace);  // 4w
    q = Quat(0.25 * w4, (at(r, 2, 1) - at(r, 1, 2)) / w4, (at(r, 0, 2) - at(r, 2, 0)) / w4,
             (at(r, 1, 0) - at(r, 0, 1)) / w4);
  } else if (r00 >= r11 && r00 >= r22) {
    const double x4 = 2.0 * std::sqrt(1.0 + r00 - r11 - r22);
    q = Quat((at(r, 2, 1) - at(r, 1, 2)) / x4, 0.25 * x4, (at(r, 0, 1) + at(r, 1, 0)) / x4,
             (at(r, 0, 2) + at(r, 2, 0)) / x4);
  } else if (r11 >= r22) {
    const double y4 = 2.0 * std::sqrt(1.0 - r00 + r11 - r22);
    q = Quat((at(r, 0, 2) - at(r, 2, 0)) / y4, (at(r, 0, 1) + at(r, 1, 0)) / y4, 0.25 * y4,
             (at(r, 1, 2) + at(r, 2, 1)) / y4);
  } else {
    const double z4 = 2.0 * std::sqrt(1.0 - r00 - r11 + r22);
    q = Quat((at(r, 1, 0) - at(r, 0, 1)) / z4, (at(r, 0, 2) + at(r, 2, 0)) / z4, (at(r, 1, 2) + at(r, 2, 1)) / z4,
             0.25 * z4);
  }
  return canonical(normalize(q));
}

}  // namespace

Mat3 rotationX(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return mat3FromRows({{{1, 0, 0}, {0, c, -s}, {0, s, c}}});
}

Mat3 rotationY(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return mat3FromRows({{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}});
}

Mat3 rotationZ(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return mat3FromRows({{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}});
}

Mat3 toMat3(const Quat& q) {
  const Quat u = normalize(q);
  const double w = u.w, x = u.x, y = u.y, z = u.z;
  return mat3FromRows({{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                        {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                        {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}});
}

Mat4 toMat4(const Quat& q) { return Mat4(toMat3(q)); }

double orthonormalityError(const Mat3& m) {
  const Mat3 g = glm::transpose(m) * m;
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(g[c][r] - (r == c ? 1.0 : 0.0)));
  return worst;
}

Mat3 nearestRotation(const Mat3& m) {
  requireProperLinearMap(m);
  // Newton's iteration for the orthogonal polar factor, X <- (g X + X⁻ᵀ / g) / 2, with Higham's
  // scaling g = sqrt(|X⁻¹| / |X|) while far from converged; quadratic convergence after that.
  // With det > 0 the polar factor is a rotation, the nearest one in the Frobenius norm.
  Mat3 x = m;
  for (int i = 0; i < 100; ++i) {
    const Mat3 inv = glm::inverse(x);
    const double change = orthonormalityError(x);
    const double g = change > 1e-3 ? std::sqrt(frobenius(inv) / frobenius(x)) : 1.0;
    const Mat3 next = 0.5 * (g * x + glm::transpose(inv) / g);
    const double step = frobenius(next - x);
    x = next;
    if (step < 1e-15) break;
  }
  return x;
}

Mat3 checkedRotation(const Mat3& m) {
  requireProperLinearMap(m);
  const double err = orthonormalityError(m);
  if (!(err <= kOrthonormalTolerance))
    throw InputError("matrix is not a rotation: it is " + formatNumber(err) +
                     " away from orthonormal (max |M^T M - I|), beyond the tolerance " +
                     formatNumber(kOrthonormalTolerance));
  return nearestRotation(m);
}

Quat toQuat(const Mat3& m) { return shepperd(checkedRotation(m)); }

Quat toQuat(const Mat4& m) {
  const double tol = 1e-9;
  if (!(std::abs(m[0][3]) <= tol && std::abs(m[1][3]) <= tol && std::abs(m[2][3]) <= tol &&
        std::abs(m[3][3] - 1.0) <= tol))
    throw InputError("4x4 matrix is not affine: its bottom row is not (0, 0, 0, 1)");
  return toQuat(Mat3(m));
}

}  // namespace orbit::math
