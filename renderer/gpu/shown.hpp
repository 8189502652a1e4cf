#pragma once
// What a frame shows: the lit scene, or (the viewer's look at the surface outputs) the depth,
// normals or object ids that the surface pass writes, in colour (shaders/surface_view.frag).
// The values are the mesh shaders' SHOW specialization constant.

#include <cstdint>

namespace orbit::gpu {

enum class Shown : std::uint32_t { Lit = 0, Depth = 1, Normal = 2, Mask = 3 };

}  // namespace orbit::gpu
