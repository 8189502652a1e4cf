#include <map>
#include <optional>
#include <utility>

#include <glm/mat3x3.hpp>

#include "scene/gltf_accessors.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_reading.hpp"

namespace orbit::scene {
namespace {

/// A primitive's accessors, read and checked against one another.
struct PrimitiveData {
  AccessorData positions;
  std::optional<AccessorData> normals, uvs, colors;
  std::size_t count() const { return positions.count(); }
};

/// The accessor of a primitive's attribute `name`, or -1.
int attributeIndex(const tinygltf::Primitive& p, const std::string& name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

/// Builds one glTF mesh, in its nodes' space: its primitives appended one by one, its materials
/// once each (embedded images decoded into the asset's textures).
class MeshBuilder {
 public:
  MeshBuilder(const tinygltf::Model& model, std::string file, std::string folder,
              std::map<std::string, Texture>& textures, std::size_t& vertexBudget, std::size_t& indexBudget)
      : model_(model),
        file_(std::move(file)),
        folder_(std::move(folder)),
        textures_(textures),
        vertexBudget_(vertexBudget),
        indexBudget_(indexBudget) {}

  /// Mesh `index` of the file; `mirrored`: its triangles turned round, for nodes whose matrix
  /// mirrors (so that they face out once placed).
  Mesh build(int index, bool mirrored);

 private:
  void addPrimitive(const tinygltf::Primitive& p, const std::string& path);
  /// Refuses modes other than TRIANGLES and primitives past the file's vertex budget.
  void checkModeAndBudget(const tinygltf::Primitive& p, const std::string& path);
  PrimitiveData readAttributes(const tinygltf::Primitive& p, const std::string& path);
  /// `colors`, or white where the mesh has colours and this primitive none, for `n` vertices.
  void appendColors(const std::optional<AccessorData>& colors, std::size_t n);
  std::uint32_t materialSlot(int material, const std::string& path);
  std::vector<std::uint32_t> triangleIndices(const tinygltf::Primitive& p, std::size_t vertices,
                                             const std::string& path) const;

  const tinygltf::Model& model_;
  std::string file_, folder_;
  std::map<std::string, Texture>& textures_;
  std::size_t &vertexBudget_, &indexBudget_;  // what the file may still give, all meshes together
  Mesh mesh_;
  std::map<int, std::uint32_t> materials_;  // glTF material (or -1, the default) -> slot
};

std::uint32_t MeshBuilder::materialSlot(int material, const std::string& path) {
  if (const auto it = materials_.find(material); it != materials_.end()) return it->second;
  mesh_.materials.push_back(gltfMaterial(model_, material, path, file_, folder_, textures_));
  const auto slot = static_cast<std::uint32_t>(mesh_.materials.size() - 1);
  materials_.emplace(material, slot);
  return slot;
}

std::vector<std::uint32_t> MeshBuilder::triangleIndices(const tinygltf::Primitive& p, std::size_t vertices,
                                                        const std::string& path) const {
  std::vector<std::uint32_t> indices;
  if (p.indices < 0) {
    if (vertices % 3 != 0) failAt(file_, path, std::to_string(vertices) + " vertices without indices: not triangles");
    for (std::size_t i = 0; i < vertices; ++i) indices.push_back(static_cast<std::uint32_t>(i));
    return indices;
  }
  const AccessorData data =
      readAccessor(model_, p.indices,
                   {.what = "indices",
                    .types = {TINYGLTF_TYPE_SCALAR},
                    .componentTypes = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                    .integersPlain = true,
                    .vertexAttribute = false},
                   file_);
  if (data.values.size() % 3 != 0)
    failAt(file_, path + ".indices", std::to_string(data.values.size()) + " indices: not whole triangles");
  for (std::size_t i = 0; i < data.values.size(); ++i) {
    if (data.values[i] >= double(vertices))
      failAt(file_, path + ".indices",
             "index " + std::to_string(std::uint64_t(data.values[i])) + " (entry " + std::to_string(i) +
                 ") is past the " + std::to_string(vertices) + " vertices");
    indices.push_back(static_cast<std::uint32_t>(data.values[i]));
  }
  return indices;
}

void MeshBuilder::checkModeAndBudget(const tinygltf::Primitive& p, const std::string& path) {
  const int position = attributeIndex(p, "POSITION");
  static const char* const kModes[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES)
    failAt(file_, path + ".mode",
           std::string(p.mode >= 0 && p.mode <= 6 ? kModes[p.mode] : "an unknown mode") +
               " is not supported: only TRIANGLES");
  if (position < 0) failAt(file_, path + ".attributes", "has no POSITION");
  // Within the budget before anything is read (counts as the accessors declare them).
  const std::size_t vertices = declaredCount(model_, position);
  const std::size_t indexCount = p.indices >= 0 ? declaredCount(model_, p.indices) : vertices;
  if (vertices > vertexBudget_ || indexCount > indexBudget_)
    failAt(file_, path,
           "the file's primitives together pass " + std::to_string(kMaxGltfVertices) + " vertices or " +
               std::to_string(kMaxGltfIndices) + " indices");
  vertexBudget_ -= vertices;
  indexBudget_ -= indexCount;
}

PrimitiveData MeshBuilder::readAttributes(const tinygltf::Primitive& p, const std::string& path) {
  const auto attribute = [&p](const std::string& name) { return attributeIndex(p, name); };
  constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
  const std::vector<int> floatOrNormalized = {kFloat, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
  PrimitiveData d;
  d.positions = readAccessor(model_, attribute("POSITION"),
                             {.what = "POSITION", .types = {TINYGLTF_TYPE_VEC3}, .componentTypes = {kFloat}}, file_);
  if (attribute("NORMAL") >= 0)
    d.normals = readAccessor(model_, attribute("NORMAL"),
                             {.what = "NORMAL", .types = {TINYGLTF_TYPE_VEC3}, .componentTypes = {kFloat}}, file_);
  // The set of texture coordinates the base colour texture names (TEXCOORD_0 unless it says).
  const std::string uvSet = "TEXCOORD_" + std::to_string(texCoordSet(model_, p.material, file_));
  if (attribute(uvSet) >= 0)
    d.uvs = readAccessor(
        model_, attribute(uvSet),
        {.what = uvSet, .types = {TINYGLTF_TYPE_VEC2}, .componentTypes = floatOrNormalized, .integersNormalized = true},
        file_);
  if (attribute("COLOR_0") >= 0)
    d.colors = readAccessor(model_, attribute("COLOR_0"),
                            {.what = "COLOR_0",
                             .types = {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                             .componentTypes = floatOrNormalized,
                             .integersNormalized = true},
                            file_);
  const std::size_t n = d.count();
  if ((d.normals && d.normals->count() != n) || (d.uvs && d.uvs->count() != n) || (d.colors && d.colors->count() != n))
    failAt(file_, path + ".attributes", "NORMAL, " + uvSet + " or COLOR_0 has a different count than POSITION");
  return d;
}

void MeshBuilder::appendColors(const std::optional<AccessorData>& colors, std::size_t n) {
  // Vertex colours (linear, as glTF's are): white for the primitives of the mesh that have none.
  if (colors && mesh_.colors.empty()) mesh_.colors.assign(mesh_.positions.size(), glm::vec4(1.0f));
  if (colors) {
    const int c = colors->components;
    for (std::size_t i = 0; i < n; ++i) {
      const double* v = &colors->values[std::size_t(c) * i];
      mesh_.colors.emplace_back(float(v[0]), float(v[1]), float(v[2]), c == 4 ? float(v[3]) : 1.0f);
    }
  } else if (!mesh_.colors.empty()) {
    mesh_.colors.insert(mesh_.colors.end(), n, glm::vec4(1.0f));
  }
}

void MeshBuilder::addPrimitive(const tinygltf::Primitive& p, const std::string& path) {
  checkModeAndBudget(p, path);
  const std::uint32_t slot = materialSlot(p.material, path);  // before the attributes: they need its texCoord
  const PrimitiveData d = readAttributes(p, path);
  const std::size_t n = d.count();
  std::vector<std::uint32_t> tri = triangleIndices(p, n, path);
  std::vector<glm::vec3> local(n), localNormals;
  for (std::size_t i = 0; i < n; ++i)
    local[i] = glm::vec3(float(d.positions.values[3 * i]), float(d.positions.values[3 * i + 1]),
                         float(d.positions.values[3 * i + 2]));
  if (d.normals) {
    for (std::size_t i = 0; i < n; ++i) {
      const double* v = &d.normals->values[3 * i];
      const glm::dvec3 normal(v[0], v[1], v[2]);
      const double len = glm::length(normal);
      localNormals.push_back(len > 0.0 ? glm::vec3(normal / len) : glm::vec3(0.0f, 0.0f, 1.0f));
    }
  } else {
    localNormals = smoothNormals(local, tri);  // from the file's winding, before any turn
  }
  const auto base = static_cast<std::uint32_t>(mesh_.positions.size());
  appendColors(d.colors, n);
  for (std::size_t i = 0; i < n; ++i) {
    mesh_.positions.push_back(local[i]);
    mesh_.normals.push_back(localNormals[i]);
    // glTF's v = 0 is the image's top, OBJ's its bottom (the renderer's rule): flipped here.
    mesh_.uvs.push_back(d.uvs ? glm::vec2(float(d.uvs->values[2 * i]), float(1.0 - d.uvs->values[2 * i + 1]))
                              : glm::vec2(0.0f));
  }
  for (const std::uint32_t i : tri) mesh_.indices.push_back(base + i);
  mesh_.triangleMaterial.insert(mesh_.triangleMaterial.end(), tri.size() / 3, slot);
}

Mesh MeshBuilder::build(int index, bool mirrored) {
  const tinygltf::Mesh& mesh = model_.meshes[std::size_t(index)];
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
    addPrimitive(mesh.primitives[p], "meshes[" + std::to_string(index) + "].primitives[" + std::to_string(p) + "]");
  // A mirroring matrix reverses the winding: the copy such nodes place is turned round.
  if (mirrored)
    for (std::size_t t = 0; t + 2 < mesh_.indices.size(); t += 3) std::swap(mesh_.indices[t + 1], mesh_.indices[t + 2]);
  if (mesh_.materials.empty()) mesh_.materials.push_back(Material{});
  validate(mesh_, file_ + ": meshes[" + std::to_string(index) + "]");
  return std::move(mesh_);
}

}  // namespace

// Whether a node mirrors is decided at rest (an animation that turns a scale negative shows its
// triangles from behind).
void readMeshes(const tinygltf::Model& model, const std::string& folder, GltfAsset& asset) {
  const std::vector<math::Mat4> rest = nodeWorlds(asset, nullptr, 0.0);
  std::map<std::pair<int, bool>, int> built;
  std::size_t vertexBudget = kMaxGltfVertices, indexBudget = kMaxGltfIndices;
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    GltfNode& node = asset.nodes[i];
    if (node.mesh < 0) continue;
    const bool mirrored = glm::determinant(glm::dmat3(rest[i])) < 0.0;
    const auto [it, fresh] = built.try_emplace({node.mesh, mirrored}, int(asset.meshes.size()));
    if (fresh)
      asset.meshes.push_back(
          MeshBuilder(model, asset.file, folder, asset.textures, vertexBudget, indexBudget).build(node.mesh, mirrored));
    node.mesh = it->second;
  }
}

}  // namespace orbit::scene
