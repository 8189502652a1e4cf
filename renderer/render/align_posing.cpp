#include "render/align_posing.hpp"

#include "gpu/commands.hpp"

namespace orbit::render {
namespace {

std::vector<math::PackedVertex> packed(std::span<const math::Vec3> points) {
  std::vector<math::PackedVertex> v(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) v[i].position = glm::vec4(glm::vec3(points[i]), 1.0f);
  return v;
}

}  // namespace

GpuPointPoser::GpuPointPoser(const gpu::Context& context, std::span<const math::Vec3> points)
    : context_(&context),
      count_(points.size()),
      pass_(context),
      runner_(context),
      in_(context, std::max<std::size_t>(1, points.size()) * sizeof(math::PackedVertex), gpu::kVertexStreamUsage,
          gpu::MemoryUse::Device),
      out_(context, in_.size(), gpu::kVertexStreamUsage, gpu::MemoryUse::Device),
      readback_(points.size()) {
  const std::vector<math::PackedVertex> v = packed(points);
  gpu::upload(context, in_, v.data(), v.size() * sizeof(math::PackedVertex));
}

void GpuPointPoser::pose(const math::Similarity& transform, std::vector<math::Vec3>& out) {
  runner_.run([&](VkCommandBuffer cmd) { pass_.record(cmd, in_, out_, count_, rigid(transform)); });
  gpu::download(*context_, out_, readback_.data(), readback_.size() * sizeof(math::PackedVertex));
  out.resize(readback_.size());
  for (std::size_t i = 0; i < readback_.size(); ++i) out[i] = math::Vec3(glm::vec3(readback_[i].position));
}

align::Poser cpuFloatPoser(std::span<const math::Vec3> points) {
  auto in = std::make_shared<const std::vector<math::PackedVertex>>(packed(points));
  auto posed = std::make_shared<std::vector<math::PackedVertex>>(points.size());
  return [in, posed](const math::Similarity& t, std::vector<math::Vec3>& out) {
    math::poseVertices(*in, *posed, rigid(t));
    out.resize(posed->size());
    for (std::size_t i = 0; i < posed->size(); ++i) out[i] = math::Vec3(glm::vec3((*posed)[i].position));
  };
}

}  // namespace orbit::render
