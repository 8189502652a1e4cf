#pragma once
// What a frame's surface pass (gpu/surface_target.hpp) reads back beside the picture: for every
// pixel, the one surface seen through its centre (never a blend of several: the pass draws at
// one sample). Row 0 is the top of the picture, as in image.hpp.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace orbit::image {

struct SurfaceMaps {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  /// Four floats a pixel, as the pass writes them (read back in one copy): the world-space unit
  /// normal, facing the camera (an open mesh's inside shows its normal turned toward the viewer,
  /// as it is lit), then the depth in scene units, along the camera's optical axis or along the
  /// pixel's ray when the pass was asked for ray distances. 0, 0, 0, +inf where no surface is seen.
  std::vector<float> texels;
  /// 0 where no surface is seen, 1 + the object's index (the scene's mesh entries in order).
  std::vector<std::uint32_t> id;

  std::size_t pixels() const { return std::size_t(width) * height; }
  float depth(std::size_t pixel) const { return texels[4 * pixel + 3]; }
  const float* normal(std::size_t pixel) const { return texels.data() + 4 * pixel; }
};

inline constexpr float kBackgroundDepth = std::numeric_limits<float>::infinity();

}  // namespace orbit::image
