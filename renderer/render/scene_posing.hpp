#pragma once
// Where every object of the scene is at a time t (render/scene_loading.hpp's parts, in order):
// its mesh entry's transform (orientation, spin at t, scale, position), and for a glTF entry
// also its node's world matrix at t of the entry's animation (scene/gltf_animation.hpp),
// composed in double precision: world = entry ∘ node. The GPU poses each object's vertices by
// its transform (gpu/rotate_pass.hpp), one per node and primitive group, as for any object.
//
// It keeps what posing needs (the entries, the glTF node graphs and animations) and none of the
// meshes, so that it outlives the host copies the set-up frees.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "math/vertex_transform.hpp"
#include "render/scene_loading.hpp"
#include "scene/gltf_asset.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

/// How messages name the animation choice of scene entry `entry`.
std::string animationOption(std::size_t entry);

/// The time span of the scene's animations: the earliest start and the latest end.
struct AnimationSpan {
  double start = 0.0;
  double end = 0.0;
};

class ScenePosing {
 public:
  ScenePosing() = default;
  /// The scene's parts as sceneParts(scene, loaded) lists them (their animations must exist:
  /// loadMeshes() checked them).
  ScenePosing(const scene::Scene& scene, const LoadedMeshes& loaded);

  /// One transform per object, at scene time `time` (seconds).
  std::vector<math::AffineTransform> transforms(double time) const;

  /// The span of the animations the scene's glTF entries play; none when nothing is animated
  /// (spins have no end).
  std::optional<AnimationSpan> animationSpan() const;

  /// Scene times that bound where the objects go: {0} when nothing is animated, else every
  /// key of every played animation and times between them (scene::extentTimes).
  std::vector<double> extentTimes() const;

  std::size_t objectCount() const { return objects_.size(); }

  /// Places scene entry `entry` at `placement` from now on (no spin): the viewer moves the source
  /// of `orbit view --align` as registration finds it.
  void setPlacement(std::size_t entry, const math::RigidTransform& placement);
  /// The scene entry (index into scene.meshes) object `object` belongs to.
  std::size_t entryOf(std::size_t object) const { return objects_.at(object).entry; }
  /// Each object's transform within its entry (its node's world matrix; the identity for a
  /// plain mesh entry) at `time`.
  std::vector<math::AffineTransform> partTransforms(double time) const;

 private:
  struct Rig {
    std::shared_ptr<const scene::GltfAsset> nodes;  ///< the file's nodes and animations, no meshes
                                                    ///< (one copy for every entry of the file)
    int animation = -1;                             ///< index into nodes->animations, -1: at rest
  };
  struct Object {
    std::size_t entry = 0;
    int rig = -1;  ///< -1: a plain mesh entry
    std::size_t node = 0;
  };
  const scene::GltfAnimation* animationOf(const Rig& rig) const;

  std::vector<scene::MeshInstance> entries_;
  std::vector<Rig> rigs_;
  std::vector<Object> objects_;
};

}  // namespace orbit::render
