#include "gpu/scene_geometry.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include <glm/vec2.hpp>

#include "gpu/rotate_pass.hpp"
#include "image/srgb.hpp"
#include "base/error.hpp"

namespace orbit::gpu {
struct SceneGeometry::Gathered {
  std::vector<math::PackedVertex> vertices;
  std::vector<glm::vec2> uvs;
  std::vector<std::uint32_t> indices;
  std::vector<ObjectRange> objects;
  std::vector<Draw> draws;
  std::vector<const scene::Texture*> textures;  // distinct, in first-use order
};

namespace {

template <class T>
Buffer makeFilled(const Context& context, const std::vector<T>& data, VkBufferUsageFlags usage) {
  Buffer buffer(context, data.size() * sizeof(T), usage, MemoryUse::Device);
  upload(context, buffer, data.data(), data.size() * sizeof(T));
  return buffer;
}

}  // namespace

SceneGeometry::Gathered SceneGeometry::gather(std::span<const GeometryObject> objects) {
  SceneGeometry::Gathered g;
  std::size_t vertexTotal = 0, indexTotal = 0;
  for (const GeometryObject& o : objects) {
    vertexTotal += o.mesh->positions.size();
    indexTotal += o.mesh->indices.size();
  }
  if (indexTotal == 0) throw InputError("the scene has no triangles to draw");
  if (vertexTotal >= std::numeric_limits<std::uint32_t>::max() || indexTotal >= std::numeric_limits<std::uint32_t>::max())
    throw InputError("the scene has " + std::to_string(vertexTotal) + " vertices; at most 4294967294 fit");
  g.vertices.reserve(vertexTotal);
  g.uvs.reserve(vertexTotal);
  g.indices.reserve(indexTotal);
  std::map<const scene::Texture*, int> textureSlot;

  for (std::uint32_t objectIndex = 0; objectIndex < objects.size(); ++objectIndex) {
    const GeometryObject& object = objects[objectIndex];
    const scene::Mesh& mesh = *object.mesh;
    const auto base = static_cast<std::uint32_t>(g.vertices.size());
    const float objectBits = math::objectIndexBits(objectIndex);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      math::PackedVertex v;
      v.position = glm::vec4(mesh.positions[i], objectBits);
      v.normal = glm::vec4(mesh.normals[i], 0.0f);
      g.vertices.push_back(v);
      g.uvs.push_back(mesh.uvs[i]);
    }
    g.objects.push_back({base, static_cast<std::uint32_t>(mesh.positions.size())});

    // Triangles regrouped by material, keeping their order within a material (stable).
    std::vector<std::uint32_t> order(mesh.triangleCount());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return mesh.triangleMaterial[a] < mesh.triangleMaterial[b];
    });
    for (std::size_t k = 0; k < order.size();) {
      const std::uint32_t material = mesh.triangleMaterial[order[k]];
      Draw draw;
      draw.firstIndex = static_cast<std::uint32_t>(g.indices.size());
      draw.cullBackFaces = mesh.closed;
      for (; k < order.size() && mesh.triangleMaterial[order[k]] == material; ++k)
        for (int c = 0; c < 3; ++c) g.indices.push_back(base + mesh.indices[order[k] * 3 + c]);
      draw.indexCount = static_cast<std::uint32_t>(g.indices.size()) - draw.firstIndex;
      draw.linearColor = glm::vec4(image::linearFromSrgb(object.color.value_or(mesh.materials[material].diffuse)), 1.0f);
      const scene::Texture* texture = material < object.textures.size() ? object.textures[material] : nullptr;
      if (texture != nullptr) {
        auto [it, added] = textureSlot.emplace(texture, static_cast<int>(g.textures.size()));
        if (added) g.textures.push_back(texture);
        draw.texture = it->second;
      }
      g.draws.push_back(draw);
    }
  }
  return g;
}

SceneGeometry::SceneGeometry(const Context& context, std::span<const GeometryObject> objects)
    : SceneGeometry(context, gather(objects)) {}

SceneGeometry::SceneGeometry(const Context& context, Gathered&& g)
    : vertices_(std::move(g.vertices)),
      objects_(std::move(g.objects)),
      draws_(std::move(g.draws)),
      source_(makeFilled(context, vertices_, kVertexStreamUsage)),
      posed_(context, vertices_.size() * sizeof(math::PackedVertex), kVertexStreamUsage, MemoryUse::Device),
      uvs_(makeFilled(context, g.uvs, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT)),
      indices_(makeFilled(context, g.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT)) {
  for (const scene::Texture* t : g.textures)
    textures_.push_back(std::make_unique<Texture>(context, t->width, t->height, t->rgba));
}

}  // namespace orbit::gpu
