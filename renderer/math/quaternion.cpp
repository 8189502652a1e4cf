#include "math/quaternion.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "base/error.hpp"

namespace orbit::math {
namespace {

Vec3 vectorPart(const Quat& q) { return {q.x, q.y, q.z}; }
Quat fromParts(double s, const Vec3& v) { return Quat(s, v.x, v.y, v.z); }

void requireNonZero(const Quat& q, const char* what) {
  if (!isFinite(q)) throw InputError(std::string(what) + ": quaternion is not finite");
  if (q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0)
    throw InputError(std::string(what) + ": quaternion is zero");
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Quat multiply(const Quat& a, const Quat& b) {
  const Vec3 va = vectorPart(a), vb = vectorPart(b);
  return fromParts(a.w * b.w - glm::dot(va, vb), a.w * vb + b.w * va + glm::cross(va, vb));
}

Quat conjugate(const Quat& q) { return Quat(q.w, -q.x, -q.y, -q.z); }

double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

double norm(const Quat& q) {
  const double squared = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  // The plain formula is exact to rounding unless the squares overflow or underflow; only then
  // pay for hypot's rescaling (it is several times slower).
  if (squared > 1e-290 && squared < 1e290) return std::sqrt(squared);
  return std::hypot(std::hypot(q.w, q.x), std::hypot(q.y, q.z));
}

bool isFinite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

Quat normalize(const Quat& q) {
  requireNonZero(q, "normalize");
  const double n = norm(q);
  return Quat(q.w / n, q.x / n, q.y / n, q.z / n);
}

Quat inverse(const Quat& q) {
  requireNonZero(q, "inverse");
  // Scale first so that |q|² neither overflows nor underflows.
  const double n = norm(q);
  const Quat u(q.w / n, q.x / n, q.y / n, q.z / n);
  const Quat c = conjugate(u);
  return Quat(c.w / n, c.x / n, c.y / n, c.z / n);
}

Quat canonical(const Quat& q) {
  bool flip = q.w < 0.0;
  if (q.w == 0.0) {
    const double first = q.x != 0.0 ? q.x : (q.y != 0.0 ? q.y : q.z);
    flip = first < 0.0;
  }
  // Adding 0.0 turns a -0.0 into +0.0, so printed components never read "-0".
  return flip ? Quat(-q.w + 0.0, -q.x + 0.0, -q.y + 0.0, -q.z + 0.0) : Quat(q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0);
}

Vec3 rotate(const Quat& q, const Vec3& v) { return vectorPart(multiply(multiply(q, fromParts(0.0, v)), conjugate(q))); }

Vec3 rotateFast(const Quat& q, const Vec3& v) {
  const Vec3 u = vectorPart(q);
  const Vec3 t = 2.0 * glm::cross(u, v);
  return v + q.w * t + glm::cross(u, t);
}

Quat exp(const Quat& q) {
  const Vec3 v = vectorPart(q);
  const double angle = glm::length(v);
  const double scale = std::exp(q.w);
  // sin(θ)/θ -> 1 as θ -> 0; the series keeps full precision below 1e-4.
  const double sinc = angle < 1e-4 ? 1.0 - angle * angle / 6.0 : std::sin(angle) / angle;
  return fromParts(scale * std::cos(angle), (scale * sinc) * v);
}

Quat log(const Quat& q) {
  requireNonZero(q, "log");
  const Vec3 v = vectorPart(q);
  const double vn = glm::length(v);
  const double n = norm(q);
  // atan2(|v|, s) is accurate at every angle, unlike acos(s / |q|) near 0 and π.
  const double angle = std::atan2(vn, q.w);
  if (vn == 0.0) {
    // Real quaternion: log of a negative real is (ln|s|, π along an arbitrary axis); choose x.
    return q.w > 0.0 ? Quat(std::log(n), 0.0, 0.0, 0.0) : Quat(std::log(n), kPi, 0.0, 0.0);
  }
  return fromParts(std::log(n), (angle / vn) * v);
}

Quat pow(const Quat& q, double t) {
  const Quat l = log(q);
  return exp(Quat(t * l.w, t * l.x, t * l.y, t * l.z));
}

double angleBetween(const Quat& a, const Quat& b) {
  const Quat d = multiply(conjugate(normalize(a)), normalize(b));
  return 2.0 * std::atan2(glm::length(vectorPart(d)), std::abs(d.w));
}

Vec3 anyPerpendicular(const Vec3& v) {
  // Cross with the coordinate axis least aligned with v: never close to parallel.
  const Vec3 a = glm::abs(v);
  const Vec3 other = (a.x <= a.y && a.x <= a.z) ? Vec3(1, 0, 0) : (a.y <= a.z ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  return glm::normalize(glm::cross(v, other));
}

Quat rotationBetween(const Vec3& from, const Vec3& to) {
  if (!finite(from) || !finite(to)) throw InputError("rotationBetween: vector is not finite");
  const double nf = glm::length(from), nt = glm::length(to);
  if (nf == 0.0 || nt == 0.0) throw InputError("rotationBetween: vector is zero");
  const Vec3 u = from / nf, v = to / nt;
  const Vec3 cross = glm::cross(u, v);
  const double sine = std::hypot(cross.x, std::hypot(cross.y, cross.z));
  const double cosine = glm::dot(u, v);
  if (sine < 1e-300) {
    if (cosine > 0.0) return Quat(1.0, 0.0, 0.0, 0.0);
    // Exactly opposite: every axis perpendicular to u gives a shortest (half-turn) rotation.
    const Vec3 axis = anyPerpendicular(u);
    return Quat(0.0, axis.x, axis.y, axis.z);
  }
  // Near 180° the direction of u × v is only known to rounding / sin θ, and any tilt of the
  // axis towards u moves the image of u by twice that tilt. Making the axis exactly
  // perpendicular to u leaves only errors that sin θ scales down, so u lands on v to rounding
  // at every angle (the half-way-vector and <1 + u·v, u × v> forms lose ~1e-13 there).
  Vec3 axis = cross - glm::dot(cross, u) * u;
  axis /= std::hypot(axis.x, std::hypot(axis.y, axis.z));
  const double half = 0.5 * std::atan2(sine, cosine);
  const double sh = std::sin(half);
  return Quat(std::cos(half), axis.x * sh, axis.y * sh, axis.z * sh);
}

}  // namespace orbit::math
