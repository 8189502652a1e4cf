#pragma once
// The estimation step of registration, as Open3D's TransformationEstimation: from the pairs of
// the current transform (align/correspondences.hpp, filtered), the next transform, and the
// pairs' RMSE as the estimation reports it. Two implementations: point-to-point (Horn's
// quaternion method, math/horn.hpp, on the source points as given) and point-to-plane (the
// linearized small-angle step about the pairs' centroid, turned back into a unit quaternion by
// the exponential map and composed after the current transform). makeEstimation() is where a
// Method becomes one of them.
//
// An estimation is called once an iteration, never per point; what it solves from is spans of
// the caller's points.

#include <cstddef>
#include <memory>
#include <span>

#include "align/correspondences.hpp"
#include "math/horn.hpp"
#include "math/types.hpp"

namespace orbit::align {

enum class Method { PointToPoint, PointToPlane };

/// The point sets an estimation solves from, one entry a point.
struct PairedSets {
  std::span<const math::Vec3> source;  ///< as given
  std::span<const math::Vec3> moved;   ///< the source under the current transform, in double
  std::span<const math::Vec3> target;
};

class TransformationEstimation {
 public:
  virtual ~TransformationEstimation() = default;
  /// The fewest pairs it solves from.
  virtual std::size_t minimumPairs() const = 0;
  /// The transform that the pairs of `current` lead to (mapping the source onto the target).
  /// Throws InputError when the pairs are degenerate (collapsed onto a line or a point).
  virtual math::Similarity estimate(const PairedSets& sets, const Correspondences& pairs,
                                    const math::Similarity& current) const = 0;
  /// The RMSE of the pairs, as the registration reports it and its convergence test reads it.
  virtual double rmse(const Correspondences& pairs) const = 0;
};

/// Horn's closed form from the pairs (with a uniform scale if `scale`).
class PointToPoint final : public TransformationEstimation {
 public:
  explicit PointToPoint(bool scale) : scale_(scale) {}
  std::size_t minimumPairs() const override { return 3; }
  math::Similarity estimate(const PairedSets& sets, const Correspondences& pairs,
                            const math::Similarity& current) const override;
  /// Over the pairs' distances: what it minimises.
  double rmse(const Correspondences& pairs) const override { return distanceRmse(pairs); }

 private:
  bool scale_;
};

/// min Σ ((ΔR p + τ - q)·n)² over a small rotation and a translation; no scale. Target points
/// whose normal is unknown (the zero vector) take no part in the solve.
class PointToPlane final : public TransformationEstimation {
 public:
  /// `targetNormals`: one a target point (kept by reference: they must outlive this object).
  explicit PointToPlane(std::span<const math::Vec3> targetNormals) : normals_(targetNormals) {}
  std::size_t minimumPairs() const override { return 6; }
  math::Similarity estimate(const PairedSets& sets, const Correspondences& pairs,
                            const math::Similarity& current) const override;
  /// Over the pairs' point distances, not the plane distances it minimises: the distances the
  /// filter ranks the pairs by, and an RMSE that compares with point-to-point's.
  double rmse(const Correspondences& pairs) const override { return distanceRmse(pairs); }

 private:
  std::span<const math::Vec3> normals_;
};

/// The estimation `method` names. Throws OptionError (align/option_error.hpp) for a scale with
/// point-to-plane, or point-to-plane without one normal for each of the `targetPoints`.
std::unique_ptr<const TransformationEstimation> makeEstimation(Method method, bool scale,
                                                               std::span<const math::Vec3> targetNormals,
                                                               std::size_t targetPoints);

}  // namespace orbit::align
