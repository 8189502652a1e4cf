#include <cmath>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_reading.hpp"

namespace orbit::scene {
namespace {

/// The sampler channel `c` of `a` names, and its JSON path.
std::pair<const tinygltf::AnimationSampler&, std::string> channelSampler(const tinygltf::Animation& a, std::size_t c,
                                                                         const std::string& path,
                                                                         const std::string& file) {
  const tinygltf::AnimationChannel& channel = a.channels[c];
  if (channel.sampler < 0 || std::size_t(channel.sampler) >= a.samplers.size())
    failAt(file, path + ".sampler", "sampler " + std::to_string(channel.sampler) + " does not exist");
  return {a.samplers[std::size_t(channel.sampler)],
          path.substr(0, path.find(".channels")) + ".samplers[" + std::to_string(channel.sampler) + "]"};
}

math::Interpolation samplerInterpolation(const tinygltf::AnimationSampler& sampler, const std::string& file,
                                         const std::string& samplerPath) {
  try {
    return math::parseInterpolation(sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation);
  } catch (const InputError& e) {
    failAt(file, samplerPath + ".interpolation", e.what());
  }
}

/// Takes the sampler's numbers from what the file's channels may still read, before anything is
/// read (counts as the accessors declare them).
void takeKeyBudget(const tinygltf::Model& model, const tinygltf::AnimationSampler& sampler, const std::string& file,
                   const std::string& samplerPath, std::size_t& keyBudget) {
  const std::size_t numbers = declaredCount(model, sampler.input) + declaredCount(model, sampler.output) * 4;
  if (numbers > keyBudget)
    failAt(file, samplerPath,
           "the file's animation channels together pass " + std::to_string(kMaxGltfKeyNumbers) + " key numbers");
  keyBudget -= numbers;
}

/// The sampler's output as rotations: glTF's [x, y, z, w] turned into (w, x, y, z). Key values
/// are rotations (tangents are not): made unit here, as float storage and exporters leave them
/// only nearly so; keys further than kUnitTolerance from unit length are one warning for the
/// sampler, saying how many and how far.
math::QuatTrack rotationKeys(math::Interpolation interpolation, std::vector<double> times, const AccessorData& values,
                             const std::string& what, std::vector<std::string>& warnings) {
  math::QuatTrack track{interpolation, std::move(times), {}};
  const bool cubic = interpolation == math::Interpolation::CubicSpline;
  std::size_t keys = 0, off = 0;
  double farthest = 1.0;
  for (std::size_t k = 0; k < values.count(); ++k) {
    const double* v = &values.values[4 * k];
    math::Quat q(v[3], v[0], v[1], v[2]);  // [x, y, z, w] -> (w, x, y, z)
    const bool keyValue = !cubic || k % 3 == 1;
    const double n = glm::length(q);
    if (keyValue && std::isfinite(n) && n > 0.0) {
      ++keys;
      if (std::abs(n - 1.0) > kUnitTolerance) {
        ++off;
        if (std::abs(n - 1.0) > std::abs(farthest - 1.0)) farthest = n;
      }
      q /= n;
    }
    track.values.push_back(q);
  }
  if (off > 0)
    warnings.push_back(what + ".output: " + std::to_string(off) + " of its " + std::to_string(keys) +
                       " rotation keys are further than " + formatTolerance() + " from unit length (one has length " +
                       std::to_string(farthest) + "), normalized");
  math::checkTrack(track, what);
  return track;
}

math::Vec3Track vectorKeys(math::Interpolation interpolation, std::vector<double> times, const AccessorData& values,
                           const std::string& what) {
  math::Vec3Track track{interpolation, std::move(times), {}};
  for (std::size_t k = 0; k < values.count(); ++k)
    track.values.emplace_back(values.values[3 * k], values.values[3 * k + 1], values.values[3 * k + 2]);
  math::checkTrack(track, what);
  return track;
}

/// One channel's keys: the sampler's input times and output values (key values of unit length
/// or normalized with a warning).
void readChannel(const tinygltf::Model& model, const tinygltf::Animation& a, std::size_t c, const std::string& path,
                 GltfChannel& out, GltfAsset& asset, std::size_t& keyBudget) {
  const auto [sampler, samplerPath] = channelSampler(a, c, path, asset.file);
  const math::Interpolation interpolation = samplerInterpolation(sampler, asset.file, samplerPath);
  takeKeyBudget(model, sampler, asset.file, samplerPath, keyBudget);
  AccessorData times = readAccessor(model, sampler.input,
                                    {.what = samplerPath + ".input",
                                     .types = {TINYGLTF_TYPE_SCALAR},
                                     .componentTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT}},
                                    asset.file);
  if (!times.values.empty() && times.values.front() < 0.0)
    failAt(asset.file, samplerPath + ".input", "key times must not be negative");
  const bool rotation = out.path == GltfPath::Rotation;
  const AccessorData values = readAccessor(
      model, sampler.output,
      rotation ? AccessorUse{.what = samplerPath + ".output (a rotation)",
                             .types = {TINYGLTF_TYPE_VEC4},
                             .componentTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                             .integersNormalized = true}
               : AccessorUse{.what = samplerPath + ".output",
                             .types = {TINYGLTF_TYPE_VEC3},
                             .componentTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT}},
      asset.file);
  const std::string what = asset.file + ": " + samplerPath;
  if (rotation)
    out.rotations = rotationKeys(interpolation, std::move(times.values), values, what, asset.warnings);
  else
    out.vectors = vectorKeys(interpolation, std::move(times.values), values, what);
}

}  // namespace

// Morph-target weights are not played (a warning).
void readAnimations(const tinygltf::Model& model, const std::vector<int>& nodeOf, GltfAsset& asset) {
  std::size_t keyBudget = kMaxGltfKeyNumbers;
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    const tinygltf::Animation& a = model.animations[i];
    GltfAnimation animation;
    animation.name = a.name;
    animation.index = static_cast<int>(i);
    bool timed = false;
    for (std::size_t c = 0; c < a.channels.size(); ++c) {
      const std::string path = "animations[" + std::to_string(i) + "].channels[" + std::to_string(c) + "]";
      const tinygltf::AnimationChannel& channel = a.channels[c];
      const std::string& property = channel.target_path;
      if (property == "weights") {
        asset.warnings.push_back(asset.file + ": " + path + ": morph target weights are not played");
        continue;
      }
      if (property != "translation" && property != "rotation" && property != "scale")
        failAt(asset.file, path + ".target.path",
               "'" + property + "': expected translation, rotation, scale or weights");
      if (channel.target_node < 0) {  // optional: an extension (KHR_animation_pointer) says what it moves
        asset.warnings.push_back(asset.file + ": " + path + ": no target node, not played");
        continue;
      }
      if (std::size_t(channel.target_node) >= model.nodes.size())
        failAt(asset.file, path + ".target.node", "node " + std::to_string(channel.target_node) + " does not exist");
      const int node = nodeOf[std::size_t(channel.target_node)];
      if (node < 0) continue;  // a node of another scene
      if (asset.nodes[std::size_t(node)].matrix)
        failAt(asset.file, path + ".target.node",
               asset.nodes[std::size_t(node)].path + " has a matrix: glTF animates only nodes given by T, R and S");
      GltfChannel out;
      out.node = std::size_t(node);
      out.path = property == "translation" ? GltfPath::Translation
                 : property == "rotation"  ? GltfPath::Rotation
                                           : GltfPath::Scale;
      for (const GltfChannel& other : animation.channels)
        if (other.node == out.node && other.path == out.path)
          failAt(asset.file, path + ".target",
                 "a second channel on " + asset.nodes[out.node].path + "." + property + " (glTF allows one)");
      readChannel(model, a, c, path, out, asset, keyBudget);
      const std::vector<double>& times = out.path == GltfPath::Rotation ? out.rotations.times : out.vectors.times;
      animation.start = timed ? std::min(animation.start, times.front()) : times.front();
      animation.end = timed ? std::max(animation.end, times.back()) : times.back();
      timed = true;
      animation.channels.push_back(std::move(out));
    }
    asset.animations.push_back(std::move(animation));
  }
}

}  // namespace orbit::scene
