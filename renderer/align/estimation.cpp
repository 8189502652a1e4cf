#include "align/estimation.hpp"

#include "align/option_error.hpp"

namespace orbit::align {

std::unique_ptr<const TransformationEstimation> makeEstimation(Method method, bool scale,
                                                               std::span<const math::Vec3> targetNormals,
                                                               std::size_t targetPoints) {
  switch (method) {
    case Method::PointToPoint:
      return std::make_unique<const PointToPoint>(scale);
    case Method::PointToPlane:
      if (scale) throw OptionError(Option::Scale, "point-to-plane ICP solves for a rotation and a translation only");
      if (targetNormals.size() != targetPoints)
        throw OptionError(Option::TargetNormals, "point-to-plane ICP needs the target's normals");
      return std::make_unique<const PointToPlane>(targetNormals);
  }
  throw InternalError("makeEstimation: a Method it does not know");
}

}  // namespace orbit::align
