#include "scene/gltf_animation.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"

namespace orbit::scene {
namespace {

math::Mat4 trs(const math::Vec3& t, const math::Quat& r, const math::Vec3& s) {
  return glm::translate(math::Mat4(1.0), t) * glm::mat4_cast(r) * glm::scale(math::Mat4(1.0), s);
}

bool isIndex(const std::string& text) {
  return !text.empty() && text.size() < 10 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

math::Mat4 restMatrix(const GltfNode& node) {
  return node.matrix ? *node.matrix : trs(node.translation, node.rotation, node.scale);
}

std::vector<math::Mat4> nodeWorlds(const GltfAsset& asset, const GltfAnimation* animation, double t) {
  // The animated parts of each node, then each node's local matrix, then parents first.
  struct Parts {
    math::Vec3 t, s;
    math::Quat r;
    bool animated = false;
  };
  std::vector<Parts> parts(asset.nodes.size());
  for (std::size_t i = 0; i < asset.nodes.size(); ++i)
    parts[i] = {.t = asset.nodes[i].translation, .s = asset.nodes[i].scale, .r = asset.nodes[i].rotation};
  if (animation) {
    for (const GltfChannel& c : animation->channels) {
      Parts& p = parts.at(c.node);
      p.animated = true;
      switch (c.path) {
        case GltfPath::Translation: p.t = math::sample(c.vectors, t); break;
        case GltfPath::Rotation: p.r = math::sample(c.rotations, t); break;
        case GltfPath::Scale: p.s = math::sample(c.vectors, t); break;
      }
    }
  }
  std::vector<math::Mat4> world(asset.nodes.size());
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    const GltfNode& node = asset.nodes[i];
    const math::Mat4 local = parts[i].animated ? trs(parts[i].t, parts[i].r, parts[i].s) : restMatrix(node);
    world[i] = node.parent < 0 ? local : world[std::size_t(node.parent)] * local;
  }
  return world;
}

const GltfAnimation* chooseAnimation(const GltfAsset& asset, const std::optional<std::string>& choice,
                                     const std::string& what) {
  if (!choice) return asset.animations.empty() ? nullptr : &asset.animations.front();
  if (*choice == "none") return nullptr;
  for (const GltfAnimation& a : asset.animations)
    if (isIndex(*choice) ? a.index == std::stoi(*choice) : a.name == *choice) return &a;
  std::string listed = asset.animations.empty() ? "it has none" : "it has";
  for (const GltfAnimation& a : asset.animations)
    listed += " " + std::to_string(a.index) + (a.name.empty() ? "" : " '" + a.name + "'");
  throw InputError(what + " '" + *choice + "': " + asset.file + " has no animation of that name or number (" + listed +
                   ")");
}

std::vector<double> extentTimes(const GltfAnimation& animation, int between, std::size_t limit) {
  std::set<double> keys;
  for (const GltfChannel& c : animation.channels) {
    const std::vector<double>& times = c.path == GltfPath::Rotation ? c.rotations.times : c.vectors.times;
    keys.insert(times.begin(), times.end());
  }
  // Every key; between two keys `between` times, or fewer when the keys are many.
  const std::vector<double> sorted(keys.begin(), keys.end());
  const int inside = sorted.size() > 1 ? std::clamp(int(limit / sorted.size()) - 1, 0, between) : 0;
  std::vector<double> out;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    out.push_back(sorted[k]);
    if (k + 1 < sorted.size())
      for (int j = 1; j <= inside; ++j) out.push_back(sorted[k] + (sorted[k + 1] - sorted[k]) * j / (inside + 1));
  }
  return out;
}

}  // namespace orbit::scene
