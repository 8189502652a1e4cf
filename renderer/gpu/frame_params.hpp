#pragma once
// What one frame asks of the renderer: the camera, what is shown, the lights, the clear colour
// and every object's transform.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gpu/shown.hpp"
#include "math/types.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::gpu {

/// A directional light in linear colour (intensity folded in); light travels along direction.
struct FrameLight {
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  glm::vec3 color{1.0f};
};

struct FrameParams {
  math::Mat4 viewProjection{1.0};  ///< world -> Vulkan clip space
  math::Vec3 eye{0.0};
  math::Vec3 viewAxis{0.0, 0.0, -1.0};  ///< unit, where the camera looks (the surface pass's depth)
  glm::vec2 depthRange{0.1f, 100.0f};   ///< near and far planes (Shown::Depth's grey scale)
  Shown shown = Shown::Lit;
  std::vector<FrameLight> lights;  ///< at most kMaxLights
  glm::vec3 ambient{0.03f};        ///< linear
  /// Linear rgb and alpha. With alpha < 1 give it premultiplied (rgb·alpha): the picture is
  /// converted to straight alpha after readback (image/alpha.hpp).
  glm::vec4 clear{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<math::AffineTransform> transforms;  ///< one per object of the geometry
};

}  // namespace orbit::gpu
