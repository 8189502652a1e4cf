#include "math/horn.hpp"

#include <cmath>
#include <vector>

#include "base/error.hpp"
#include "math/quaternion.hpp"
#include "math/scatter.hpp"
#include "math/symmetric_eigen.hpp"

namespace orbit::math {
namespace {

/// Horn's rotation is determined only when each set spreads in a plane at least (math/scatter.hpp).
void requireSpread(std::span<const Vec3> points, std::span<const double> w, const Vec3& centre, const char* which) {
  if (!spansPlane(scatterEigen(points, w, centre)))
    throw InputError(std::string("the ") + which +
                     " points are collinear or fewer than 3 distinct points: the rotation about their line is "
                     "undetermined");
}

}  // namespace

Vec3 apply(const Similarity& x, const Vec3& p) { return x.scale * rotate(x.rotation, p) + x.translation; }

Similarity compose(const Similarity& a, const Similarity& b) {
  return {normalize(multiply(a.rotation, b.rotation)), apply(a, b.translation), a.scale * b.scale};
}

Similarity horn(std::span<const Vec3> source, std::span<const Vec3> target, std::span<const double> weights,
                const HornOptions& options) {
  if (source.size() != target.size())
    throw InputError("Horn's method pairs points by index: " + std::to_string(source.size()) + " source and " +
                     std::to_string(target.size()) + " target points");
  std::vector<double> w(weights.begin(), weights.end());
  if (w.empty()) w.assign(source.size(), 1.0);
  if (w.size() != source.size())
    throw InputError(std::to_string(w.size()) + " weights for " + std::to_string(source.size()) + " points");
  double total = 0.0;
  Vec3 a0(0.0), b0(0.0);
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (!(std::isfinite(w[i]) && w[i] >= 0.0))
      throw InputError("weight " + std::to_string(i) + " is not finite and >= 0");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(source[i][k]) || !std::isfinite(target[i][k]))
        throw InputError("point " + std::to_string(i) + " is not finite");
    total += w[i];
    a0 += w[i] * source[i];
    b0 += w[i] * target[i];
  }
  if (!(total > 0.0)) throw InputError("the weights sum to zero: no point counts");
  a0 /= total;
  b0 /= total;
  requireSpread(source, w, a0, "source");
  requireSpread(target, w, b0, "target");
  // S[r][c] = Σ w a_r b_c of the centred points, and Σ w |a|² for the scale.
  SquareMatrix<3> s{};
  double aa = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Vec3 a = source[i] - a0, b = target[i] - b0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s[r][c] += w[i] * a[r] * b[c];
    aa += w[i] * glm::dot(a, a);
  }
  const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2], syx = s[1][0], syy = s[1][1], syz = s[1][2], szx = s[2][0],
               szy = s[2][1], szz = s[2][2];
  const SquareMatrix<4> n{{{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                           {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                           {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                           {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}}};
  const SymmetricEigen<4> e = symmetricEigen(n);
  const auto& q = e.vectors[0];
  Similarity out;
  out.rotation = canonical(normalize(Quat(q[0], q[1], q[2], q[3])));
  out.scale = options.scale ? e.values[0] / aa : 1.0;
  if (options.scale && !(out.scale > 0.0))
    throw InputError("the scale that fits is not positive: the target is the source turned inside out");
  out.translation = b0 - out.scale * rotate(out.rotation, a0);
  return out;
}

}  // namespace orbit::math
