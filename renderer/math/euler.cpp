#include "math/euler.hpp"

#include <cctype>
#include <cmath>

#include "base/error.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

constexpr std::array<EulerSequence, 24> makeAllSequences() {
  constexpr Axis X = Axis::X, Y = Axis::Y, Z = Axis::Z;
  constexpr std::array<std::array<Axis, 3>, 12> orders{{{X, Y, Z},
                                                        {X, Z, Y},
                                                        {Y, X, Z},
                                                        {Y, Z, X},
                                                        {Z, X, Y},
                                                        {Z, Y, X},
                                                        {X, Y, X},
                                                        {X, Z, X},
                                                        {Y, X, Y},
                                                        {Y, Z, Y},
                                                        {Z, X, Z},
                                                        {Z, Y, Z}}};
  std::array<EulerSequence, 24> all{};
  for (std::size_t i = 0; i < 12; ++i) {
    all[i] = EulerSequence{orders[i], false};
    all[i + 12] = EulerSequence{orders[i], true};
  }
  return all;
}
constexpr std::array<EulerSequence, 24> kAllSequences = makeAllSequences();

int index(Axis a) { return static_cast<int>(a); }

/// Component x, y or z of q by axis index (glm::dquat's operator[] depends on its storage order).
double component(const Quat& q, int axis) { return axis == 0 ? q.x : (axis == 1 ? q.y : q.z); }

Quat axisQuat(Axis axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), axis == Axis::X ? s : 0.0, axis == Axis::Y ? s : 0.0, axis == Axis::Z ? s : 0.0);
}

/// Wraps an angle into [-π, π].
double wrap(double a) { return std::remainder(a, 2.0 * kPi) + 0.0; }

}  // namespace

EulerSequence EulerSequence::parse(std::string_view name) {
  const auto fail = [&] {
    return InputError("unknown Euler sequence '" + std::string(name) +
                      "': expected three of x, y, z with no axis twice in a row, all lowercase "
                      "(extrinsic) or all uppercase (intrinsic), e.g. xyz or ZYX");
  };
  if (name.size() != 3) throw fail();
  const bool upper = std::isupper(static_cast<unsigned char>(name[0])) != 0;
  EulerSequence seq;
  seq.intrinsic = upper;
  for (std::size_t i = 0; i < 3; ++i) {
    const char c = name[i];
    const char base = upper ? 'X' : 'x';
    if (c != base && c != base + 1 && c != base + 2) throw fail();
    seq.axes[i] = static_cast<Axis>(c - base);
  }
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) throw fail();
  return seq;
}

std::string EulerSequence::name() const {
  std::string s(3, ' ');
  for (std::size_t i = 0; i < 3; ++i) s[i] = static_cast<char>((intrinsic ? 'X' : 'x') + index(axes[i]));
  return s;
}

std::span<const EulerSequence> allEulerSequences() { return kAllSequences; }

Mat3 axisRotation(Axis axis, double angle) {
  switch (axis) {
    case Axis::X:
      return rotationX(angle);
    case Axis::Y:
      return rotationY(angle);
    case Axis::Z:
      break;
  }
  return rotationZ(angle);
}

Mat3 toMat3(const EulerAngles& e) {
  const Mat3 first = axisRotation(e.seq.axes[0], e.angles[0]);
  const Mat3 second = axisRotation(e.seq.axes[1], e.angles[1]);
  const Mat3 third = axisRotation(e.seq.axes[2], e.angles[2]);
  // Intrinsic turns compose on the right (about the moving axes), extrinsic on the left.
  return e.seq.intrinsic ? first * second * third : third * second * first;
}

Quat toQuat(const EulerAngles& e) {
  for (double a : e.angles)
    if (!std::isfinite(a)) throw InputError("Euler angle is not finite");
  const Quat first = axisQuat(e.seq.axes[0], e.angles[0]);
  const Quat second = axisQuat(e.seq.axes[1], e.angles[1]);
  const Quat third = axisQuat(e.seq.axes[2], e.angles[2]);
  return e.seq.intrinsic ? multiply(multiply(first, second), third) : multiply(multiply(third, second), first);
}

EulerAngles toEuler(const Quat& quat, EulerSequence seq) {
  const Quat q = normalize(quat);
  // Work in the extrinsic order (i, j, k): R = Rk(γ) Rj(β) Ri(α). An intrinsic sequence IJK
  // (a, b, c) is the extrinsic sequence KJI with (α, β, γ) = (c, b, a).
  const int i = index(seq.intrinsic ? seq.axes[2] : seq.axes[0]);
  const int j = index(seq.axes[1]);
  const int m = 3 - i - j;                               // the axis that is neither i nor j
  const double eps = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;  // +1 when (i, j, m) is cyclic
  const bool proper = seq.isProperEuler();
  const double w = q.w, qi = component(q, i), qj = component(q, j), qm = component(q, m);

  // For a proper sequence i j i, q = qi(γ) qj(β) qi(α) has
  //   w = cos(β/2) cos Σ,  qi = cos(β/2) sin Σ,  qj = sin(β/2) cos Δ,  qm = -ε sin(β/2) sin Δ
  // with Σ = (α + γ)/2 and Δ = (α - γ)/2. A Tait-Bryan sequence i j k becomes the proper one
  // i j i after multiplying by (1 + J)/√2 on the left (a quarter turn about j takes axis i
  // to axis k): then β' = β + π/2 and γ' = ε γ. a, b, c, d below are those four products, up
  // to the common factor √2 that atan2 ignores.
  double a, b, c, d;
  if (proper) {
    a = w, b = qi, c = qj, d = -eps * qm;
  } else {
    a = w - qj, b = qi + eps * qm, c = qj + w, d = qi - eps * qm;
  }
  const double beta = 2.0 * std::atan2(std::hypot(c, d), std::hypot(a, b));  // in [0, π]
  const double sum = std::atan2(b, a);                                       // Σ, defined unless cos(β/2) = 0
  const double diff = std::atan2(d, c);                                      // Δ, defined unless sin(β/2) = 0

  EulerAngles out{seq, {0.0, 0.0, 0.0}, false};
  double alpha, gamma;
  const bool lockLow = beta <= kGimbalLockTolerance;
  const bool lockHigh = beta >= kPi - kGimbalLockTolerance;
  if (lockLow || lockHigh) {
    // Only α + γ (at β = 0) or α - γ (at β = π) is defined. The angle printed third gets 0:
    // γ for an extrinsic sequence, α (printed third after the reversal) for an intrinsic one.
    out.gimbalLock = true;
    if (!seq.intrinsic) {
      gamma = 0.0;
      alpha = lockLow ? 2.0 * sum : 2.0 * diff;
    } else {
      alpha = 0.0;
      gamma = lockLow ? 2.0 * sum : -2.0 * diff;
    }
  } else {
    alpha = sum + diff;
    gamma = sum - diff;
  }
  double middle = beta;
  if (!proper) {
    middle = beta - 0.5 * kPi;
    gamma *= eps;
  }
  alpha = wrap(alpha);
  gamma = wrap(gamma);
  middle += 0.0;
  out.angles =
      seq.intrinsic ? std::array<double, 3>{gamma, middle, alpha} : std::array<double, 3>{alpha, middle, gamma};
  return out;
}

}  // namespace orbit::math
