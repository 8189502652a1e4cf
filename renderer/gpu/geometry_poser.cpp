#include "gpu/geometry_poser.hpp"

#include <optional>
#include <span>
#include <string>

#include "base/error.hpp"

namespace orbit::gpu {

GeometryPoser::GeometryPoser(const Context& context, const SceneGeometry& geometry, Posing posing)
    : context_(&context),
      geometry_(&geometry),
      posing_(posing),
      rotate_(posing == Posing::Gpu ? std::make_unique<RotatePass>(context) : nullptr) {
  if (posing == Posing::Cpu) cpuPosed_.resize(geometry.posedVertexCount());
}

void GeometryPoser::pose(CommandRunner& runner, const std::vector<math::AffineTransform>& transforms) {
  const auto objects = geometry_->objects();
  if (transforms.size() != objects.size())
    throw InternalError("a frame needs " + std::to_string(objects.size()) + " object transforms, got " +
                        std::to_string(transforms.size()));
  const auto& posedWith = geometry_->posedWith();
  if (posedWith && *posedWith == transforms) return;
  geometry_->setPosedWith(std::nullopt);  // until the new posing has completed
  if (posing_ == Posing::Gpu) {
    // Transforms in the posing order: each distinct mesh's objects consecutive (scene_geometry.hpp).
    std::vector<GpuTransform> rows(transforms.size());
    for (std::size_t i = 0; i < objects.size(); ++i) rows[objects[i].slot] = toGpu(transforms[i]);
    runner.run([&](VkCommandBuffer cmd) {
      rotate_->recordInstanced(cmd, geometry_->source(), geometry_->posed(), geometry_->posingBlocks(), rows);
    });
    geometry_->setPosedWith(transforms);
    return;
  }
  const auto in = geometry_->vertices();
  const auto meshes = geometry_->meshes();
  for (std::size_t i = 0; i < objects.size(); ++i)
    math::poseVertices(in.subspan(meshes[objects[i].mesh].firstVertex, objects[i].vertexCount),
                       std::span(cpuPosed_).subspan(objects[i].firstVertex, objects[i].vertexCount), transforms[i]);
  upload(*context_, geometry_->posed(), cpuPosed_.data(), cpuPosed_.size() * sizeof(math::PackedVertex));
  geometry_->setPosedWith(transforms);
}

}  // namespace orbit::gpu
