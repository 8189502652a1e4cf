#include "render/scene_posing.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "base/error.hpp"
#include "render/frame_setup.hpp"
#include "scene/gltf_animation.hpp"

namespace orbit::render {

std::string animationOption(std::size_t entry) { return "animation (meshes[" + std::to_string(entry) + "])"; }

ScenePosing::ScenePosing(const scene::Scene& scene, const LoadedMeshes& loaded) : entries_(scene.meshes) {
  std::map<std::size_t, int> rigOf;  // entry -> rig
  std::map<const scene::GltfAsset*, std::shared_ptr<const scene::GltfAsset>> skeletons;
  for (const ScenePart& part : sceneParts(scene, loaded)) {
    Object object{part.entry, -1, part.node};
    if (part.asset) {
      const auto [it, fresh] = rigOf.try_emplace(part.entry, int(rigs_.size()));
      if (fresh) {
        std::shared_ptr<const scene::GltfAsset>& skeleton = skeletons[part.asset];
        if (!skeleton) {
          auto copy = std::make_shared<scene::GltfAsset>();
          copy->file = part.asset->file;
          copy->nodes = part.asset->nodes;
          copy->animations = part.asset->animations;
          skeleton = std::move(copy);
        }
        const scene::GltfAnimation* chosen =
            scene::chooseAnimation(*part.asset, scene.meshes[part.entry].animation, animationOption(part.entry));
        rigs_.push_back({skeleton, chosen ? int(chosen - part.asset->animations.data()) : -1});
      }
      object.rig = it->second;
    }
    objects_.push_back(object);
  }
}

const scene::GltfAnimation* ScenePosing::animationOf(const Rig& rig) const {
  return rig.animation < 0 ? nullptr : &rig.nodes->animations[std::size_t(rig.animation)];
}

std::vector<math::AffineTransform> ScenePosing::partTransforms(double time) const {
  std::vector<std::vector<math::Mat4>> worlds(rigs_.size());
  for (std::size_t r = 0; r < rigs_.size(); ++r)
    worlds[r] = scene::nodeWorlds(*rigs_[r].nodes, animationOf(rigs_[r]), time);
  std::vector<math::AffineTransform> out;
  for (const Object& o : objects_) {
    if (o.rig < 0) {
      out.emplace_back();
      continue;
    }
    const scene::GltfAsset& asset = *rigs_[std::size_t(o.rig)].nodes;
    try {
      out.push_back(math::affine(worlds[std::size_t(o.rig)][o.node]));
    } catch (const InputError& e) {  // an animation that scales past what a double holds
      throw InputError(asset.file + ": " + asset.nodes[o.node].path + " at time " + std::to_string(time) + ": " +
                       e.what());
    }
  }
  return out;
}

std::vector<math::AffineTransform> ScenePosing::transforms(double time) const {
  std::vector<math::AffineTransform> out = partTransforms(time);
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const math::AffineTransform entry = math::affine(instanceTransform(entries_[objects_[i].entry], time));
    out[i] = objects_[i].rig < 0 ? entry : math::compose(entry, out[i]);
  }
  return out;
}

void ScenePosing::setPlacement(std::size_t entry, const math::RigidTransform& placement) {
  scene::MeshInstance& e = entries_.at(entry);
  const math::RigidTransform p = math::checked(placement);
  e.orientation = p.rotation;
  e.position = p.translation;
  e.scale = p.scale;
  e.spin.reset();
}

std::optional<AnimationSpan> ScenePosing::animationSpan() const {
  std::optional<AnimationSpan> span;
  for (const Rig& rig : rigs_) {
    const scene::GltfAnimation* a = animationOf(rig);
    if (!a || a->channels.empty()) continue;
    span = span ? AnimationSpan{std::min(span->start, a->start), std::max(span->end, a->end)}
                : AnimationSpan{a->start, a->end};
  }
  return span;
}

std::vector<double> ScenePosing::extentTimes() const {
  std::set<double> times{0.0};
  for (const Rig& rig : rigs_)
    if (const scene::GltfAnimation* a = animationOf(rig)) {
      const std::vector<double> t = scene::extentTimes(*a);
      times.insert(t.begin(), t.end());
    }
  return {times.begin(), times.end()};
}

}  // namespace orbit::render
