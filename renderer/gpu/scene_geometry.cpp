#include "gpu/scene_geometry.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include <glm/vec2.hpp>

#include "base/error.hpp"
#include "image/srgb.hpp"

namespace orbit::gpu {

/// A distinct mesh's triangles of one material: a range of indices().
struct MaterialRange {
  std::uint32_t material = 0;
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
};

struct SceneGeometry::Gathered {
  std::vector<math::PackedVertex> vertices;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> colors;
  std::vector<std::uint32_t> indices;
  std::vector<MeshRange> meshes;
  std::vector<std::vector<MaterialRange>> materials;  // per distinct mesh
  std::vector<ObjectRange> objects;
  std::vector<InstanceBlock> blocks;
  std::uint64_t posedCount = 0;
  std::vector<Draw> draws;
  std::vector<const scene::Texture*> textures;  // distinct, in first-use order
  std::vector<TextureBinding> bindings;         // distinct (texture, sampling), in first-use order
};

namespace {

template <class T>
Buffer makeFilled(const Context& context, const std::vector<T>& data, VkBufferUsageFlags usage) {
  Buffer buffer(context, data.size() * sizeof(T), usage, MemoryUse::Device);
  upload(context, buffer, data.data(), data.size() * sizeof(T));
  return buffer;
}

/// Each distinct mesh once, in first-use order, and which one every object uses.
std::vector<const scene::Mesh*> distinctMeshes(std::span<const GeometryObject> objects,
                                               std::vector<std::uint32_t>* use) {
  std::vector<const scene::Mesh*> meshes;
  std::map<const scene::Mesh*, std::uint32_t> index;
  for (const GeometryObject& o : objects) {
    const auto [it, added] = index.emplace(o.mesh, static_cast<std::uint32_t>(meshes.size()));
    if (added) meshes.push_back(o.mesh);
    if (use) use->push_back(it->second);
  }
  return meshes;
}

constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint32_t>::max() - 1;

/// Appends one mesh's vertices, coordinates and material-sorted triangles (stable within a
/// material), indices numbered from the mesh's first vertex.
void appendMesh(SceneGeometry::Gathered& g, const scene::Mesh& mesh) {
  g.meshes.push_back({static_cast<std::uint32_t>(g.vertices.size()), static_cast<std::uint32_t>(mesh.positions.size()),
                      static_cast<std::uint32_t>(g.colors.size())});
  g.colors.insert(g.colors.end(), mesh.colors.begin(), mesh.colors.end());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    math::PackedVertex v;
    v.position = glm::vec4(mesh.positions[i], 0.0f);
    v.normal = glm::vec4(mesh.normals[i], 0.0f);
    g.vertices.push_back(v);
    g.uvs.push_back(mesh.uvs[i]);
  }
  std::vector<std::uint32_t> order(mesh.triangleCount());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return mesh.triangleMaterial[a] < mesh.triangleMaterial[b];
  });
  std::vector<MaterialRange>& ranges = g.materials.emplace_back();
  for (std::size_t k = 0; k < order.size();) {
    MaterialRange range{mesh.triangleMaterial[order[k]], static_cast<std::uint32_t>(g.indices.size()), 0};
    for (; k < order.size() && mesh.triangleMaterial[order[k]] == range.material; ++k)
      for (int c = 0; c < 3; ++c) g.indices.push_back(mesh.indices[order[k] * 3 + c]);
    range.indexCount = static_cast<std::uint32_t>(g.indices.size()) - range.firstIndex;
    ranges.push_back(range);
  }
}

/// The objects of each distinct mesh consecutive in posed() and in the posing order.
void placeObjects(SceneGeometry::Gathered& g, std::span<const std::uint32_t> meshOf) {
  g.objects.resize(meshOf.size());
  std::vector<std::vector<std::uint32_t>> users(g.meshes.size());
  for (std::uint32_t o = 0; o < meshOf.size(); ++o) users[meshOf[o]].push_back(o);
  std::uint32_t slot = 0;
  for (std::uint32_t m = 0; m < g.meshes.size(); ++m) {
    InstanceBlock block{g.meshes[m].firstVertex, g.meshes[m].vertexCount, g.posedCount, 0, slot};
    for (const std::uint32_t o : users[m]) {
      g.objects[o] = {static_cast<std::uint32_t>(g.posedCount), g.meshes[m].vertexCount, m, slot++, o + 1};
      g.posedCount += g.meshes[m].vertexCount;
      ++block.instanceCount;
    }
    g.blocks.push_back(block);
  }
}

}  // namespace

GeometryBytes estimateGeometry(std::span<const GeometryObject> objects) {
  GeometryBytes bytes;
  for (const scene::Mesh* mesh : distinctMeshes(objects, nullptr)) {
    bytes.meshVertices += mesh->positions.size() * (sizeof(math::PackedVertex) + sizeof(glm::vec2)) +
                          mesh->colors.size() * sizeof(glm::vec4);
    bytes.indices += mesh->indices.size() * sizeof(std::uint32_t);
  }
  std::map<const scene::Texture*, bool> seen;
  for (const GeometryObject& o : objects) {
    bytes.posedVertices += o.mesh->positions.size() * sizeof(math::PackedVertex);
    for (const scene::Texture* t : o.textures)
      if (t != nullptr && seen.emplace(t, true).second) bytes.textures += std::uint64_t{t->width} * t->height * 4;
  }
  return bytes;
}

SceneGeometry::Gathered SceneGeometry::gather(std::span<const GeometryObject> objects) {
  SceneGeometry::Gathered g;
  std::vector<std::uint32_t> meshOf;
  const std::vector<const scene::Mesh*> meshes = distinctMeshes(objects, &meshOf);
  std::uint64_t vertexTotal = 0, indexTotal = 0, posedTotal = 0;
  for (const scene::Mesh* mesh : meshes) {
    vertexTotal += mesh->positions.size();
    indexTotal += mesh->indices.size();
  }
  for (const GeometryObject& o : objects) posedTotal += o.mesh->positions.size();
  if (indexTotal == 0) throw InputError("the scene has no triangles to draw");
  if (posedTotal > kMaxCount || indexTotal > kMaxCount)
    throw InputError("the scene has " + std::to_string(posedTotal) + " vertices to pose; at most " +
                     std::to_string(kMaxCount) + " fit");
  g.vertices.reserve(vertexTotal);
  g.uvs.reserve(vertexTotal);
  g.indices.reserve(indexTotal);
  for (const scene::Mesh* mesh : meshes) appendMesh(g, *mesh);
  placeObjects(g, meshOf);
  for (std::size_t o = 0; o < objects.size(); ++o)
    if (objects[o].id != 0) g.objects[o].id = objects[o].id;

  std::map<const scene::Texture*, std::uint32_t> textureSlot;
  std::map<std::pair<std::uint32_t, scene::TextureSampling>, int> bindingSlot;
  for (std::uint32_t o = 0; o < objects.size(); ++o) {
    const GeometryObject& object = objects[o];
    const scene::Mesh& mesh = *object.mesh;
    for (const MaterialRange& range : g.materials[meshOf[o]]) {
      Draw draw;
      draw.object = o;
      draw.firstIndex = range.firstIndex;
      draw.indexCount = range.indexCount;
      const std::optional<bool> doubleSided = mesh.materials[range.material].doubleSided;
      draw.cullBackFaces = doubleSided ? !*doubleSided : mesh.closed;
      draw.colored = !mesh.colors.empty();
      const glm::vec3 srgb = object.color.value_or(mesh.materials[range.material].diffuse);
      draw.linearColor = glm::vec4(image::linearFromSrgb(srgb), 1.0f);
      const scene::Texture* texture =
          range.material < object.textures.size() ? object.textures[range.material] : nullptr;
      if (texture != nullptr) {
        const auto [it, added] = textureSlot.emplace(texture, static_cast<std::uint32_t>(g.textures.size()));
        if (added) g.textures.push_back(texture);
        const TextureBinding binding{it->second, mesh.materials[range.material].diffuseSampling};
        const auto [b, fresh] =
            bindingSlot.emplace(std::pair(binding.texture, binding.sampling), static_cast<int>(g.bindings.size()));
        if (fresh) g.bindings.push_back(binding);
        draw.texture = b->second;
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
      meshes_(std::move(g.meshes)),
      objects_(std::move(g.objects)),
      draws_(std::move(g.draws)),
      blocks_(std::move(g.blocks)),
      posedCount_(g.posedCount),
      bindings_(std::move(g.bindings)),
      source_(makeFilled(context, vertices_, kVertexStreamUsage)),
      posed_(context, posedCount_ * sizeof(math::PackedVertex), kVertexStreamUsage, MemoryUse::Device),
      uvs_(makeFilled(context, g.uvs, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT)),
      colors_(makeFilled(context, g.colors.empty() ? std::vector<glm::vec4>{glm::vec4(1.0f)} : g.colors,
                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT)),
      indices_(makeFilled(context, g.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT)) {
  for (const scene::Texture* t : g.textures)
    textures_.push_back(std::make_unique<DeviceTexture>(context, t->width, t->height, t->rgba));
}

}  // namespace orbit::gpu
