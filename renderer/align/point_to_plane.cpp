#include <array>

#include "align/estimation.hpp"
#include "base/error.hpp"
#include "math/axis_angle.hpp"
#include "math/quaternion.hpp"
#include "math/symmetric_eigen.hpp"

namespace orbit::align {
namespace {

bool known(const math::Vec3& normal) { return glm::dot(normal, normal) > 0.5; }

/// The normal equations of the linearized problem: with ΔR p ≈ p + ω × p, rows [(p - c) × n, n]
/// and residuals (p - q)·n over the pairs whose target normal is known, about the centre c.
struct NormalEquations {
  math::SquareMatrix<6> ata{};  ///< its upper triangle
  std::array<double, 6> atb{};
};

NormalEquations normalEquations(const PairedSets& sets, std::span<const math::Vec3> normals,
                                const Correspondences& pairs, const math::Vec3& centre) {
  NormalEquations e;
  for (const Correspondence& pair : pairs) {
    const math::Vec3 n = normals[pair.target];
    if (glm::dot(n, n) <= 0.5) continue;
    const math::Vec3 p = sets.moved[pair.source], q = sets.target[pair.target];
    const math::Vec3 c = glm::cross(p - centre, n);
    const double row[6] = {c.x, c.y, c.z, n.x, n.y, n.z};
    const double r = glm::dot(p - q, n);
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) e.ata[i][j] += row[i] * row[j];
      e.atb[i] -= row[i] * r;
    }
  }
  return e;
}

/// The least-squares solution through the eigen-decomposition: directions the pairs do not
/// constrain (as for a plane seen alone) are left still.
std::array<double, 6> solve(const NormalEquations& e) {
  const math::SymmetricEigen<6> eigen = math::symmetricEigen(e.ata);
  std::array<double, 6> x{};
  for (int k = 0; k < 6; ++k) {
    if (!(eigen.values[k] > 1e-12 * eigen.values[0])) continue;
    double along = 0.0;
    for (int i = 0; i < 6; ++i) along += eigen.vectors[k][i] * e.atb[i];
    for (int i = 0; i < 6; ++i) x[i] += along / eigen.values[k] * eigen.vectors[k][i];
  }
  return x;
}

}  // namespace

// About the pairs' centroid c (better conditioned than the world's origin for clouds far from
// it): p' = c + ΔR (p - c) + τ, with ΔR = exp(ω) exactly, a unit quaternion, composed after
// `current`.
math::Similarity PointToPlane::estimate(const PairedSets& sets, const Correspondences& pairs,
                                        const math::Similarity& current) const {
  math::Vec3 centre(0.0);
  std::size_t used = 0;
  for (const Correspondence& pair : pairs)
    if (known(normals_[pair.target])) centre += sets.moved[pair.source], ++used;
  if (used < 6) throw InputError("fewer than 6 pairs with target normals");
  centre /= double(used);
  const std::array<double, 6> x = solve(normalEquations(sets, normals_, pairs, centre));
  math::Similarity step;
  step.rotation = math::normalize(math::toQuat(math::RotationVector{math::Vec3(x[0], x[1], x[2])}));
  step.translation = centre - math::rotate(step.rotation, centre) + math::Vec3(x[3], x[4], x[5]);
  return math::compose(step, current);
}

}  // namespace orbit::align
