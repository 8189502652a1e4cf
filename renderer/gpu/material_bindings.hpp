#pragma once
// The descriptor sets a geometry's draws bind (MeshLayout's set 0): each points at the frame's
// uniform buffer and at one texture with its sampler. Set 0 holds a white texture (for draws
// without one, and for the surface shaders, which read none); then one set per texture binding
// of the geometry. One sampler serves each distinct sampling.

#include <cstddef>
#include <map>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/device_texture.hpp"
#include "gpu/mesh_pipeline.hpp"
#include "gpu/scene_geometry.hpp"
#include "gpu/unique_handle.hpp"
#include "scene/mesh.hpp"

namespace orbit::gpu {

class MaterialBindings {
 public:
  /// `frameUniforms`: the FrameUniforms buffer every set points at (it must outlive the sets).
  MaterialBindings(const Context& context, const MeshLayout& layout, const SceneGeometry& geometry,
                   const Buffer& frameUniforms);
  MaterialBindings(const MaterialBindings&) = delete;
  MaterialBindings& operator=(const MaterialBindings&) = delete;

  /// The set of texture binding `texture` (Draw::texture), or with -1 the white texture's.
  VkDescriptorSet forTexture(int texture) const { return sets_[static_cast<std::size_t>(texture + 1)]; }

 private:
  VkSampler samplerFor(const Context& context, const scene::TextureSampling& sampling);
  void allocateSets(const Context& context, const MeshLayout& layout, std::size_t count);

  DeviceTexture white_;
  std::map<scene::TextureSampling, UniqueSampler> samplers_;  // one per distinct sampling
  UniqueDescriptorPool pool_;                                 // frees sets_ with it
  std::vector<VkDescriptorSet> sets_;                         // [0]: white; [1 + i]: the geometry's texture binding i
};

}  // namespace orbit::gpu
