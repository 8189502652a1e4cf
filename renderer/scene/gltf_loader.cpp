#include "scene/gltf_loader.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "base/error.hpp"
#include "base/input_files.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/text_file.hpp"

namespace orbit::scene {
namespace {

using Mat4 = glm::dmat4;

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  return line.empty() ? std::string("not a glTF file") : line;
}

/// tinygltf hands each image's bytes (a file's, a data URI's, a buffer view's) here: they are
/// kept as they are, undecoded (width 0 says so), and decoded by the texture loader only when a
/// material uses the image.
bool keepImageUndecoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  image->width = image->height = 0;
  // A buffer view's bytes are not trusted here (tinygltf does not check the view against its
  // buffer): they are taken, checked, when a material uses the image.
  if (image->bufferView < 0) image->image.assign(bytes, bytes + std::max(size, 0));
  return true;
}

/// The most vertices and indices a file may give, all primitives and nodes together: a small
/// file naming one large accessor from a thousand nodes must not allocate gigabytes. Likewise
/// the numbers all animation channels together may read (times and value components).
constexpr std::size_t kMaxVertices = std::size_t{1} << 25, kMaxIndices = std::size_t{1} << 27;
constexpr std::size_t kMaxKeyNumbers = std::size_t{1} << 24;

tinygltf::Model parseModel(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder) {
  if (bytes.size() > UINT_MAX - 8) throw InputError(name + ": too large for a glTF file");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageUndecoded, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  // tinygltf 2.7's binary chunk check leaves out the chunk header's 8 bytes: a copy with 8 zero
  // bytes after the data keeps its reads inside memory we own (the size passed is the data's).
  std::vector<unsigned char> padded(bytes.begin(), bytes.end());
  padded.resize(bytes.size() + 8, 0);
  const auto size = static_cast<unsigned>(bytes.size());
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, padded.data(), size, folder)
                : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(padded.data()), size,
                                             folder);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {  // e.g. std::out_of_range from a binary chunk's zero-length buffer
    throw InputError(name + ": bad glTF data: " + firstLine(e.what()));
  }
  if (!ok) throw InputError(name + ": " + firstLine(err.empty() ? warn : err));
  // An extension the file says it cannot be read without (Draco, quantized attributes, ...).
  if (!model.extensionsRequired.empty())
    throw InputError(name + ": extensionsRequired: " + model.extensionsRequired.front() +
                     " is needed to read the file, and Orbit does not read it");
  return model;
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// The node's local transform into `out`: its `matrix` (column-major), or its T, R and S. glTF's
/// rotation is [x, y, z, w]; here it becomes the project's (w, x, y, z).
void readLocalTransform(const tinygltf::Node& node, const std::string& file, GltfNode& out,
                        std::vector<std::string>& warnings) {
  const std::string& path = out.path;
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !allFinite(node.matrix))
      failAt(file, path + ".matrix", "must be 16 finite numbers");
    Mat4 m(1.0);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[std::size_t(c * 4 + r)];
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
      failAt(file, path + ".matrix", "its last row must be 0, 0, 0, 1 (an affine transform, as T·R·S gives)");
    out.matrix = m;
    return;
  }
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !allFinite(node.translation))
      failAt(file, path + ".translation", "must be 3 finite numbers");
    out.translation = {node.translation[0], node.translation[1], node.translation[2]};
  }
  if (!node.rotation.empty()) {
    const auto& r = node.rotation;
    if (r.size() != 4 || !allFinite(r)) failAt(file, path + ".rotation", "must be 4 finite numbers [x, y, z, w]");
    glm::dquat q(r[3], r[0], r[1], r[2]);  // [x, y, z, w] -> (w, x, y, z)
    const double n = glm::length(q);
    if (n == 0.0) failAt(file, path + ".rotation", "is the zero quaternion, not a rotation");
    if (std::abs(n - 1.0) > 1e-6)
      warnings.push_back(file + ": " + path + ".rotation: length " + std::to_string(n) + ", normalized");
    out.rotation = q / n;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !allFinite(node.scale)) failAt(file, path + ".scale", "must be 3 finite numbers");
    out.scale = {node.scale[0], node.scale[1], node.scale[2]};
  }
}

/// A relative URI's path: %XX escapes decoded (RFC 3986), as glTF's URIs are written.
std::string decodeUri(const std::string& uri, const std::string& file, const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out += uri[i];
      continue;
    }
    const auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
    if (i + 2 >= uri.size() || !hex(uri[i + 1]) || !hex(uri[i + 2]))
      failAt(file, path + ".uri", "a % not followed by two hexadecimal digits");
    out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  if (out.find('\0') != std::string::npos) failAt(file, path + ".uri", "a NUL byte in the path");
  return out;
}

/// sRGB encoding of a linear channel (glTF's colours are linear; materials hold sRGB).
float srgbFromLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return float(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

/// The nodes of the chosen scene, parents before children (depth first from each root, with an
/// explicit stack: a hostile chain of nodes must not exhaust the call stack), each with its local
/// transform; `fileIndex` maps each to its index in the file. A node met twice is in a cycle or
/// has two parents, which glTF forbids.
std::vector<GltfNode> sceneNodes(const tinygltf::Model& model, const std::vector<int>& roots, const std::string& file,
                                 std::vector<int>& fileIndex, std::vector<std::string>& warnings) {
  std::vector<GltfNode> nodes;
  std::vector<bool> visited(model.nodes.size(), false);
  std::vector<std::pair<int, int>> stack;  // (file index, parent in `nodes`)
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.emplace_back(*r, -1);
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || std::size_t(index) >= model.nodes.size())
      throw InputError(file + ": node " + std::to_string(index) + " does not exist (the file has " +
                       std::to_string(model.nodes.size()) + ")");
    GltfNode node;
    node.path = "nodes[" + std::to_string(index) + "]";
    if (visited[std::size_t(index)])
      failAt(file, node.path, "is reached twice: the node graph has a cycle or a node with two parents");
    visited[std::size_t(index)] = true;
    const tinygltf::Node& n = model.nodes[std::size_t(index)];
    node.parent = parent;
    readLocalTransform(n, file, node, warnings);
    if (n.mesh >= 0 && std::size_t(n.mesh) >= model.meshes.size())
      failAt(file, node.path + ".mesh", "mesh " + std::to_string(n.mesh) + " does not exist");
    if (n.camera >= 0 && std::size_t(n.camera) >= model.cameras.size())
      failAt(file, node.path + ".camera", "camera " + std::to_string(n.camera) + " does not exist");
    node.mesh = n.mesh;  // the file's for now: GltfLoader::readMeshes() renumbers it
    node.camera = n.camera;
    nodes.push_back(std::move(node));
    fileIndex.push_back(index);
    const int self = static_cast<int>(nodes.size() - 1);
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.emplace_back(*c, self);
  }
  return nodes;
}

/// The scene to show: `scene`, or the file's default, or its first.
const tinygltf::Scene& chosenScene(const tinygltf::Model& model, std::optional<int> scene, const std::string& name) {
  if (model.scenes.empty()) throw InputError(name + ": the file has no scene");
  const int chosen = scene.value_or(model.defaultScene >= 0 ? model.defaultScene : 0);
  if (chosen < 0 || std::size_t(chosen) >= model.scenes.size())
    throw InputError(name + ": scene " + std::to_string(chosen) + " does not exist (the file has " +
                     std::to_string(model.scenes.size()) + ")");
  return model.scenes[std::size_t(chosen)];
}

/// The camera's pose from its node's world matrix: the position, and the rotation of the
/// matrix's columns made unit length (a node's scale does not turn a camera). glTF cameras look
/// down -Z with +Y up, as Orbit's do.
camera::Pose cameraPose(const Mat4& world, const std::string& file, const std::string& path) {
  glm::dmat3 r(world);
  for (int c = 0; c < 3; ++c) {
    const double n = glm::length(r[c]);
    if (!(n > 0.0)) failAt(file, path, "the camera's matrix is singular");
    r[c] /= n;
  }
  if (glm::determinant(r) < 0.0) failAt(file, path, "the camera's matrix mirrors: no rotation turns a camera that way");
  const glm::dmat3 squares = glm::transpose(r) * r;  // the identity for a rotation
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (std::abs(squares[c][k] - (c == k ? 1.0 : 0.0)) > 1e-6)
        failAt(file, path,
               "the camera's matrix shears (a non-uniform scale above a turned camera): no rotation does that");
  camera::Pose pose;
  pose.orientation = glm::normalize(glm::quat_cast(r));
  pose.position = glm::dvec3(world[3]);
  return pose;
}

/// A texture's sampler (-1: the specification's defaults, linear and repeat). A minifying filter
/// with a mipmap mode is its base filter (textures have no mipmaps here).
TextureSampling textureSampling(const tinygltf::Model& model, int sampler, const std::string& file) {
  TextureSampling out;
  if (sampler < 0) return out;
  const std::string path = "samplers[" + std::to_string(sampler) + "]";
  if (std::size_t(sampler) >= model.samplers.size()) failAt(file, path, "does not exist");
  const tinygltf::Sampler& s = model.samplers[std::size_t(sampler)];
  using Filter = TextureSampling::Filter;
  using Wrap = TextureSampling::Wrap;
  const auto filter = [&](int f, const char* key, bool minifying) {
    switch (f) {
      case -1:
      case TINYGLTF_TEXTURE_FILTER_LINEAR:
        return Filter::Linear;
      case TINYGLTF_TEXTURE_FILTER_NEAREST:
        return Filter::Nearest;
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        if (minifying) return Filter::Nearest;
        break;
      case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
        if (minifying) return Filter::Linear;
        break;
    }
    failAt(file, path + "." + key, std::to_string(f) + " is not a filter the specification allows here");
  };
  const auto wrap = [&](int w, const char* key) {
    switch (w) {
      case TINYGLTF_TEXTURE_WRAP_REPEAT:
        return Wrap::Repeat;
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return Wrap::ClampToEdge;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return Wrap::MirroredRepeat;
    }
    failAt(file, path + "." + key, std::to_string(w) + " is not a wrap mode (33071, 33648 or 10497)");
  };
  out.magnify = filter(s.magFilter, "magFilter", false);
  out.minify = filter(s.minFilter, "minFilter", true);
  out.wrapU = wrap(s.wrapS, "wrapS");
  out.wrapV = wrap(s.wrapT, "wrapT");
  return out;
}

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
  /// n of the TEXCOORD_n that `material`'s base colour texture reads.
  int texCoordSet(int material) const;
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
  Material m;
  m.name = "default";
  m.diffuse = glm::vec3(1.0f);  // glTF's default baseColorFactor
  if (material >= 0) {
    if (std::size_t(material) >= model_.materials.size())
      failAt(file_, path + ".material", "material " + std::to_string(material) + " does not exist");
    const tinygltf::Material& g = model_.materials[std::size_t(material)];
    const std::vector<double>& f = g.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4 || !allFinite(f))
      failAt(file_, "materials[" + std::to_string(material) + "].pbrMetallicRoughness.baseColorFactor",
             "must be 4 finite numbers");
    m.name = g.name;
    m.diffuse = {srgbFromLinear(f[0]), srgbFromLinear(f[1]), srgbFromLinear(f[2])};
    const int texture = g.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0) {
      const int image =
          std::size_t(texture) < model_.textures.size() ? model_.textures[std::size_t(texture)].source : -1;
      if (image < 0 || std::size_t(image) >= model_.images.size())
        failAt(file_, "materials[" + std::to_string(material) + "].pbrMetallicRoughness.baseColorTexture",
               "texture " + std::to_string(texture) + " has no image");
      m.diffuseSampling = textureSampling(model_, model_.textures[std::size_t(texture)].sampler, file_);
      const std::string& uri = model_.images[std::size_t(image)].uri;
      const std::string imagePath = "images[" + std::to_string(image) + "]";
      if (!uri.empty() && uri.rfind("data:", 0) != 0) {
        m.diffuseTexture = (std::filesystem::path(folder_) / decodeUri(uri, file_, imagePath)).string();
        std::error_code ec;
        if (!std::filesystem::is_regular_file(m.diffuseTexture, ec))
          failAt(file_, imagePath + ".uri", "cannot read " + m.diffuseTexture + ": no such file");
      } else {
        // Embedded (a data URI or a buffer view): decoded now, from the bytes tinygltf kept.
        const tinygltf::Image& embedded = model_.images[std::size_t(image)];
        const std::span<const unsigned char> bytes =
            embedded.bufferView >= 0 ? bufferViewBytes(model_, embedded.bufferView, file_, imagePath + ".bufferView")
                                     : std::span<const unsigned char>(embedded.image);
        m.diffuseTexture = file_ + "#" + imagePath;
        if (!textures_.count(m.diffuseTexture))
          textures_.emplace(m.diffuseTexture, decodeTexture(bytes.data(), bytes.size(), file_ + ": " + imagePath));
      }
    }
  }
  mesh_.materials.push_back(m);
  const auto slot = static_cast<std::uint32_t>(mesh_.materials.size() - 1);
  materials_.emplace(material, slot);
  return slot;
}

int MeshBuilder::texCoordSet(int material) const {
  if (material < 0) return 0;  // materialSlot has checked that it exists
  const tinygltf::TextureInfo& t = model_.materials[std::size_t(material)].pbrMetallicRoughness.baseColorTexture;
  if (t.index < 0) return 0;
  if (t.texCoord < 0 || t.texCoord > 255)
    failAt(file_, "materials[" + std::to_string(material) + "].pbrMetallicRoughness.baseColorTexture.texCoord",
           "must be a set number from 0 to 255");
  return t.texCoord;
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
                   {"indices",
                    {TINYGLTF_TYPE_SCALAR},
                    {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                    false,
                    true,
                    false},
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
           "the file's primitives together pass " + std::to_string(kMaxVertices) + " vertices or " +
               std::to_string(kMaxIndices) + " indices");
  vertexBudget_ -= vertices;
  indexBudget_ -= indexCount;
}

PrimitiveData MeshBuilder::readAttributes(const tinygltf::Primitive& p, const std::string& path) {
  const auto attribute = [&p](const std::string& name) { return attributeIndex(p, name); };
  constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
  const std::vector<int> floatOrNormalized = {kFloat, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
  PrimitiveData d;
  d.positions = readAccessor(model_, attribute("POSITION"), {"POSITION", {TINYGLTF_TYPE_VEC3}, {kFloat}}, file_);
  if (attribute("NORMAL") >= 0)
    d.normals = readAccessor(model_, attribute("NORMAL"), {"NORMAL", {TINYGLTF_TYPE_VEC3}, {kFloat}}, file_);
  // The set of texture coordinates the base colour texture names (TEXCOORD_0 unless it says).
  const std::string uvSet = "TEXCOORD_" + std::to_string(texCoordSet(p.material));
  if (attribute(uvSet) >= 0)
    d.uvs = readAccessor(model_, attribute(uvSet), {uvSet, {TINYGLTF_TYPE_VEC2}, floatOrNormalized, true}, file_);
  if (attribute("COLOR_0") >= 0)
    d.colors = readAccessor(model_, attribute("COLOR_0"),
                            {"COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, floatOrNormalized, true}, file_);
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
  mesh_.closed = !mesh_.indices.empty() && isClosed(mesh_);
  validate(mesh_, file_ + ": meshes[" + std::to_string(index) + "]");
  return std::move(mesh_);
}

/// Every node's mesh built once (twice when mirroring and plain nodes share it), and the nodes'
/// mesh numbers changed from the file's to the asset's. Whether a node mirrors is decided at
/// rest (an animation that turns a scale negative shows its triangles from behind).
void readMeshes(const tinygltf::Model& model, const std::string& folder, GltfAsset& asset) {
  const std::vector<math::Mat4> rest = nodeWorlds(asset, nullptr, 0.0);
  std::map<std::pair<int, bool>, int> built;
  std::size_t vertexBudget = kMaxVertices, indexBudget = kMaxIndices;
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

/// One channel's keys: the sampler's input times and output values (glTF's [x, y, z, w]
/// rotations turned into (w, x, y, z), key values of unit length or normalized with a warning).
void readChannel(const tinygltf::Model& model, const tinygltf::Animation& a, std::size_t c, const std::string& path,
                 GltfChannel& out, GltfAsset& asset, std::size_t& keyBudget) {
  const tinygltf::AnimationChannel& channel = a.channels[c];
  if (channel.sampler < 0 || std::size_t(channel.sampler) >= a.samplers.size())
    failAt(asset.file, path + ".sampler", "sampler " + std::to_string(channel.sampler) + " does not exist");
  const tinygltf::AnimationSampler& sampler = a.samplers[std::size_t(channel.sampler)];
  const std::string samplerPath =
      path.substr(0, path.find(".channels")) + ".samplers[" + std::to_string(channel.sampler) + "]";
  math::Interpolation interpolation = math::Interpolation::Linear;
  try {
    interpolation = math::parseInterpolation(sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation);
  } catch (const InputError& e) {
    failAt(asset.file, samplerPath + ".interpolation", e.what());
  }
  const bool rotation = out.path == GltfPath::Rotation;
  // Within the budget before anything is read (counts as the accessors declare them).
  const std::size_t numbers = declaredCount(model, sampler.input) + declaredCount(model, sampler.output) * 4;
  if (numbers > keyBudget)
    failAt(asset.file, samplerPath,
           "the file's animation channels together pass " + std::to_string(kMaxKeyNumbers) + " key numbers");
  keyBudget -= numbers;
  const AccessorData times =
      readAccessor(model, sampler.input,
                   {samplerPath + ".input", {TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT}}, asset.file);
  if (!times.values.empty() && times.values.front() < 0.0)
    failAt(asset.file, samplerPath + ".input", "key times must not be negative");
  const AccessorData values = readAccessor(
      model, sampler.output,
      rotation ? AccessorUse{samplerPath + ".output (a rotation)",
                             {TINYGLTF_TYPE_VEC4},
                             {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                             true}
               : AccessorUse{samplerPath + ".output", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}},
      asset.file);
  const std::string what = asset.file + ": " + samplerPath;
  const bool cubic = interpolation == math::Interpolation::CubicSpline;
  if (rotation) {
    out.rotations = {interpolation, times.values, {}};
    for (std::size_t k = 0; k < values.count(); ++k) {
      const double* v = &values.values[4 * k];
      math::Quat q(v[3], v[0], v[1], v[2]);  // [x, y, z, w] -> (w, x, y, z)
      // Key values are rotations (tangents are not): made unit here, as float storage leaves
      // them only nearly so; one that is far from unit is also a warning.
      const bool keyValue = !cubic || k % 3 == 1;
      const double n = glm::length(q);
      if (keyValue && std::isfinite(n) && n > 0.0) {
        if (std::abs(n - 1.0) > 1e-6)
          asset.warnings.push_back(what + ".output: key " + std::to_string(cubic ? k / 3 : k) + " has length " +
                                   std::to_string(n) + ", normalized");
        q /= n;
      }
      out.rotations.values.push_back(q);
    }
    math::checkTrack(out.rotations, what);
  } else {
    out.vectors = {interpolation, times.values, {}};
    for (std::size_t k = 0; k < values.count(); ++k)
      out.vectors.values.emplace_back(values.values[3 * k], values.values[3 * k + 1], values.values[3 * k + 2]);
    math::checkTrack(out.vectors, what);
  }
}

/// Every animation of the file, with the channels that move nodes of the chosen scene (`nodeOf`:
/// file node index -> asset node, -1 when outside it). Morph-target weights are not played (a
/// warning).
void readAnimations(const tinygltf::Model& model, const std::vector<int>& nodeOf, GltfAsset& asset) {
  std::size_t keyBudget = kMaxKeyNumbers;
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

/// The file's cameras that nodes of the scene use.
void readCameras(const tinygltf::Model& model, GltfAsset& asset) {
  for (const GltfNode& node : asset.nodes) {
    if (node.camera < 0 || asset.cameras.count(node.camera)) continue;
    const tinygltf::Camera& c = model.cameras[std::size_t(node.camera)];
    asset.cameras.emplace(node.camera, GltfCameraModel{c.name, c.type, c.perspective.yfov});
  }
}

/// The whole scene as one mesh in world space: every node's mesh transformed by its matrix
/// (positions), its inverse transpose (normals); mirroring nodes place the turned copy already.
LoadedMesh bake(const GltfAsset& asset, const std::vector<math::Mat4>& worlds) {
  LoadedMesh out;
  out.warnings = asset.warnings;
  out.textures = asset.textures;
  std::map<std::pair<int, std::uint32_t>, std::uint32_t> materialOf;  // (mesh, its slot) -> slot
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    const int m = asset.nodes[i].mesh;
    if (m < 0) continue;
    const Mesh& mesh = asset.meshes[std::size_t(m)];
    if (mesh.positions.size() > kMaxVertices - vertices)
      failAt(asset.file, asset.nodes[i].path,
             "the scene's nodes together place more than " + std::to_string(kMaxVertices) + " vertices");
    vertices += mesh.positions.size();
    const glm::dmat3 linear(worlds[i]);
    if (!(std::abs(glm::determinant(linear)) > 0.0)) continue;  // a zero scale: nothing to see
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const auto base = static_cast<std::uint32_t>(out.mesh.positions.size());
    const bool colored = !mesh.colors.empty() || !out.mesh.colors.empty();  // white where a mesh has none
    if (colored && out.mesh.colors.empty()) out.mesh.colors.assign(base, glm::vec4(1.0f));
    if (colored)
      for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        out.mesh.colors.push_back(mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v]);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      out.mesh.positions.push_back(glm::vec3(worlds[i] * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0)));
      const glm::dvec3 n = normalMatrix * glm::dvec3(mesh.normals[v]);
      const double len = glm::length(n);
      out.mesh.normals.push_back(len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f, 0.0f, 1.0f));
      out.mesh.uvs.push_back(mesh.uvs[v]);
    }
    for (const std::uint32_t index : mesh.indices) out.mesh.indices.push_back(base + index);
    for (const std::uint32_t slot : mesh.triangleMaterial) {
      const auto [it, fresh] = materialOf.try_emplace({m, slot}, std::uint32_t(out.mesh.materials.size()));
      if (fresh) out.mesh.materials.push_back(mesh.materials[slot]);
      out.mesh.triangleMaterial.push_back(it->second);
    }
  }
  if (out.mesh.indices.empty()) throw InputError(asset.file + ": the scene has no triangles");
  if (out.mesh.materials.empty()) out.mesh.materials.push_back(Material{});
  out.mesh.closed = isClosed(out.mesh);
  validate(out.mesh, asset.file);
  return out;
}

}  // namespace

bool isGltfPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb";
}

GltfAsset parseGltfAsset(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                         std::optional<int> scene) {
  const tinygltf::Model model = parseModel(bytes, name, folder);
  GltfAsset asset;
  asset.file = name;
  std::vector<int> fileIndex;
  asset.nodes = sceneNodes(model, chosenScene(model, scene, name).nodes, name, fileIndex, asset.warnings);
  std::vector<int> nodeOf(model.nodes.size(), -1);
  for (std::size_t i = 0; i < fileIndex.size(); ++i) nodeOf[std::size_t(fileIndex[i])] = static_cast<int>(i);
  readMeshes(model, folder, asset);
  readAnimations(model, nodeOf, asset);
  readCameras(model, asset);
  return asset;
}

GltfAsset loadGltfAsset(const std::string& path, std::optional<int> scene) {
  const std::string text = readUserText(path, "glTF file", true);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parseGltfAsset(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()), path,
                        folder.empty() ? "." : folder, scene);
}

LoadedMesh bakeGltf(const GltfAsset& asset, const GltfAnimation* animation, double time) {
  return bake(asset, nodeWorlds(asset, animation, time));
}

LoadedMesh parseGltf(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                     std::optional<int> scene) {
  return bakeGltf(parseGltfAsset(bytes, name, folder, scene));
}

LoadedMesh loadGltf(const std::string& path, std::optional<int> scene) { return bakeGltf(loadGltfAsset(path, scene)); }

std::vector<GltfCamera> gltfCameras(const GltfAsset& asset, const std::vector<math::Mat4>& worlds) {
  std::vector<GltfCamera> cameras;
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    const GltfNode& node = asset.nodes[i];
    if (node.camera < 0) continue;
    const GltfCameraModel& c = asset.cameras.at(node.camera);
    const std::string cameraPath = "cameras[" + std::to_string(node.camera) + "]";
    if (c.type != "perspective")
      failAt(asset.file, cameraPath,
             (c.type == "orthographic" ? "an " : "a ") + c.type + " camera is not supported: only perspective");
    if (!(c.yfov > 0.0 && c.yfov < M_PI)) failAt(asset.file, cameraPath + ".perspective.yfov", "must be in (0, pi)");
    cameras.push_back({c.name, node.camera, c.yfov, cameraPose(worlds[i], asset.file, node.path)});
  }
  return cameras;
}

camera::Pose gltfCameraPose(const GltfAsset& asset, std::size_t node, const math::Mat4& world) {
  return cameraPose(world, asset.file, asset.nodes.at(node).path);
}

std::vector<GltfCamera> parseGltfCameras(std::span<const unsigned char> bytes, const std::string& name,
                                         const std::string& folder, std::optional<int> scene) {
  const GltfAsset asset = parseGltfAsset(bytes, name, folder, scene);
  return gltfCameras(asset, nodeWorlds(asset, nullptr, 0.0));
}

std::vector<GltfCamera> loadGltfCameras(const std::string& path, std::optional<int> scene) {
  const GltfAsset asset = loadGltfAsset(path, scene);
  return gltfCameras(asset, nodeWorlds(asset, nullptr, 0.0));
}

}  // namespace orbit::scene
