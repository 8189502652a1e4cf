#pragma once
// Posing a glTF scene (scene/gltf_asset.hpp) at a time: each animated channel sampled as the
// glTF 2.0 specification's interpolation appendix says (math/keyframes.hpp: STEP, LINEAR with
// the short-path slerp, CUBICSPLINE with tangents scaled by the key interval, clamped outside
// the keys), each node's local T·R·S rebuilt with the sampled parts, and the local transforms
// composed parent first, all in double precision. No file access and no Vulkan: the loader read
// the file once.

#include <optional>
#include <string>
#include <vector>

#include "math/types.hpp"
#include "scene/gltf_asset.hpp"

namespace orbit::scene {

/// The node's local matrix at rest: its `matrix`, or T·R·S.
math::Mat4 restMatrix(const GltfNode& node);

/// Every node's world matrix (into the file's world) at time `t` of `animation`, or at rest when
/// it is null. Indexed as asset.nodes.
std::vector<math::Mat4> nodeWorlds(const GltfAsset& asset, const GltfAnimation* animation, double t);

/// The animation `choice` names: its name, or its index in the file; "none" for no animation.
/// Empty choice: the file's first animation, or none when it has none. Throws InputError naming
/// `what` (the option or key) and listing the animations when the file has no such one.
const GltfAnimation* chooseAnimation(const GltfAsset& asset, const std::optional<std::string>& choice,
                                     const std::string& what);

/// Sample times that follow an animation's motion: every key time of every channel, and for each
/// key interval `between` evenly spaced times inside it (cubic splines overshoot their keys),
/// fewer when that would pass `limit` times in all (never fewer than the keys).
std::vector<double> extentTimes(const GltfAnimation& animation, int between = 4, std::size_t limit = 4096);

}  // namespace orbit::scene
