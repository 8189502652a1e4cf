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
/// file naming one large accessor from a thousand nodes must not allocate gigabytes.
constexpr std::size_t kMaxVertices = std::size_t{1} << 25, kMaxIndices = std::size_t{1} << 27;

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

/// The node's local transform: its `matrix` (column-major), or T·R·S. glTF's rotation is
/// [x, y, z, w]; here it becomes the project's (w, x, y, z).
Mat4 localMatrix(const tinygltf::Node& node, const std::string& file, const std::string& path,
                 std::vector<std::string>& warnings) {
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !allFinite(node.matrix))
      failAt(file, path + ".matrix", "must be 16 finite numbers");
    Mat4 m(1.0);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[std::size_t(c * 4 + r)];
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
      failAt(file, path + ".matrix", "its last row must be 0, 0, 0, 1 (an affine transform, as T·R·S gives)");
    return m;
  }
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !allFinite(node.translation))
      failAt(file, path + ".translation", "must be 3 finite numbers");
    t = {node.translation[0], node.translation[1], node.translation[2]};
  }
  if (!node.rotation.empty()) {
    const auto& r = node.rotation;
    if (r.size() != 4 || !allFinite(r)) failAt(file, path + ".rotation", "must be 4 finite numbers [x, y, z, w]");
    q = glm::dquat(r[3], r[0], r[1], r[2]);  // [x, y, z, w] -> (w, x, y, z)
    const double n = glm::length(q);
    if (n == 0.0) failAt(file, path + ".rotation", "is the zero quaternion, not a rotation");
    if (std::abs(n - 1.0) > 1e-6)
      warnings.push_back(file + ": " + path + ".rotation: length " + std::to_string(n) + ", normalized");
    q /= n;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !allFinite(node.scale)) failAt(file, path + ".scale", "must be 3 finite numbers");
    s = {node.scale[0], node.scale[1], node.scale[2]};
  }
  return glm::translate(Mat4(1.0), t) * glm::mat4_cast(q) * glm::scale(Mat4(1.0), s);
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

/// Visits `root` and every node below it with its world matrix (`parent` times its local ones),
/// depth first with an explicit stack (a hostile chain of nodes must not exhaust the call stack).
/// A node met twice, from this root or an earlier one (`visited`), is in a cycle or has two
/// parents, which glTF forbids.
template <typename Visit>
void walkNodes(const tinygltf::Model& model, int root, const Mat4& parent, std::vector<bool>& visited,
               const std::string& file, std::vector<std::string>& warnings, Visit visit) {
  std::vector<std::pair<int, Mat4>> stack{{root, parent}};
  while (!stack.empty()) {
    const auto [index, above] = stack.back();
    stack.pop_back();
    if (index < 0 || std::size_t(index) >= model.nodes.size())
      throw InputError(file + ": node " + std::to_string(index) + " does not exist (the file has " +
                       std::to_string(model.nodes.size()) + ")");
    const std::string path = "nodes[" + std::to_string(index) + "]";
    if (visited[std::size_t(index)])
      failAt(file, path, "is reached twice: the node graph has a cycle or a node with two parents");
    visited[std::size_t(index)] = true;
    const tinygltf::Node& node = model.nodes[std::size_t(index)];
    const Mat4 world = above * localMatrix(node, file, path, warnings);
    visit(node, path, world);
    for (const int child : node.children) stack.emplace_back(child, world);
  }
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

/// Builds the mesh of one scene: primitives appended one by one, materials once each.
class MeshBuilder {
 public:
  MeshBuilder(const tinygltf::Model& model, std::string file, std::string folder)
      : model_(model), file_(std::move(file)), folder_(std::move(folder)), visited_(model.nodes.size(), false) {}

  void addNode(int index, const Mat4& world);
  LoadedMesh finish();

 private:
  void addPrimitive(const tinygltf::Primitive& p, const std::string& path, const Mat4& world);
  std::uint32_t materialSlot(int material, const std::string& path);
  std::vector<std::uint32_t> triangleIndices(const tinygltf::Primitive& p, std::size_t vertices,
                                             const std::string& path) const;

  const tinygltf::Model& model_;
  std::string file_, folder_;
  LoadedMesh out_;
  std::map<int, std::uint32_t> materials_;  // glTF material (or -1, the default) -> slot
  std::vector<bool> visited_;               // by node: reached already, from any root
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
        if (!out_.textures.count(m.diffuseTexture))
          out_.textures.emplace(m.diffuseTexture, decodeTexture(bytes.data(), bytes.size(), file_ + ": " + imagePath));
      }
    }
  }
  out_.mesh.materials.push_back(m);
  const auto slot = static_cast<std::uint32_t>(out_.mesh.materials.size() - 1);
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

void MeshBuilder::addPrimitive(const tinygltf::Primitive& p, const std::string& path, const Mat4& world) {
  static const char* const kModes[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES)
    failAt(file_, path + ".mode",
           std::string(p.mode >= 0 && p.mode <= 6 ? kModes[p.mode] : "an unknown mode") +
               " is not supported: only TRIANGLES");
  const auto attribute = [&p](const char* name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  };
  if (attribute("POSITION") < 0) failAt(file_, path + ".attributes", "has no POSITION");
  // Within the budget before anything is read (counts as the accessors declare them).
  const std::size_t vertices = declaredCount(model_, attribute("POSITION"));
  const std::size_t indexCount = p.indices >= 0 ? declaredCount(model_, p.indices) : vertices;
  if (vertices > kMaxVertices - out_.mesh.positions.size() || indexCount > kMaxIndices - out_.mesh.indices.size())
    failAt(file_, path,
           "the scene's primitives together pass " + std::to_string(kMaxVertices) + " vertices or " +
               std::to_string(kMaxIndices) + " indices");
  const AccessorData positions = readAccessor(
      model_, attribute("POSITION"), {"POSITION", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}}, file_);
  const std::size_t n = positions.count();
  std::optional<AccessorData> normals, uvs;
  if (attribute("NORMAL") >= 0)
    normals = readAccessor(model_, attribute("NORMAL"),
                           {"NORMAL", {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}}, file_);
  if (attribute("TEXCOORD_0") >= 0)
    uvs = readAccessor(
        model_, attribute("TEXCOORD_0"),
        {"TEXCOORD_0",
         {TINYGLTF_TYPE_VEC2},
         {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
         true},
        file_);
  if ((normals && normals->count() != n) || (uvs && uvs->count() != n))
    failAt(file_, path + ".attributes", "NORMAL or TEXCOORD_0 has a different count than POSITION");
  std::vector<std::uint32_t> tri = triangleIndices(p, n, path);

  // World space: positions by the node's matrix, normals by its inverse transpose; a mirroring
  // matrix reverses the winding, so the triangles are turned round to face out again.
  const glm::dmat3 linear(world);
  const double det = glm::determinant(linear);
  if (!(std::abs(det) > 0.0)) failAt(file_, path, "its node's matrix is singular: the primitive would be flat");
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
  if (det < 0)
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) std::swap(tri[t + 1], tri[t + 2]);
  std::vector<glm::vec3> local(n), localNormals;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec4 q =
        world * glm::dvec4(positions.values[3 * i], positions.values[3 * i + 1], positions.values[3 * i + 2], 1.0);
    local[i] = glm::vec3(q);
  }
  if (normals) {
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec3 v =
          normalMatrix * glm::dvec3(normals->values[3 * i], normals->values[3 * i + 1], normals->values[3 * i + 2]);
      const double len = glm::length(v);
      localNormals.push_back(len > 0.0 ? glm::vec3(v / len) : glm::vec3(0.0f, 0.0f, 1.0f));
    }
  } else {
    localNormals = smoothNormals(local, tri);
  }
  Mesh& mesh = out_.mesh;
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const std::uint32_t slot = materialSlot(p.material, path);
  for (std::size_t i = 0; i < n; ++i) {
    mesh.positions.push_back(local[i]);
    mesh.normals.push_back(localNormals[i]);
    // glTF's v = 0 is the image's top, OBJ's its bottom (the renderer's rule): flipped here.
    mesh.uvs.push_back(uvs ? glm::vec2(float(uvs->values[2 * i]), float(1.0 - uvs->values[2 * i + 1]))
                           : glm::vec2(0.0f));
  }
  for (const std::uint32_t i : tri) mesh.indices.push_back(base + i);
  mesh.triangleMaterial.insert(mesh.triangleMaterial.end(), tri.size() / 3, slot);
}

void MeshBuilder::addNode(int root, const Mat4& rootParent) {
  walkNodes(model_, root, rootParent, visited_, file_, out_.warnings,
            [this](const tinygltf::Node& node, const std::string& path, const Mat4& world) {
              if (node.mesh < 0) return;
              if (std::size_t(node.mesh) >= model_.meshes.size())
                failAt(file_, path + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
              const tinygltf::Mesh& mesh = model_.meshes[std::size_t(node.mesh)];
              for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
                addPrimitive(mesh.primitives[p],
                             "meshes[" + std::to_string(node.mesh) + "].primitives[" + std::to_string(p) + "]", world);
            });
}

LoadedMesh MeshBuilder::finish() {
  if (out_.mesh.indices.empty()) throw InputError(file_ + ": the scene has no triangles");
  if (out_.mesh.materials.empty()) out_.mesh.materials.push_back(Material{});
  out_.mesh.closed = isClosed(out_.mesh);
  validate(out_.mesh, file_);
  return std::move(out_);
}

}  // namespace

bool isGltfPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb";
}

LoadedMesh parseGltf(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                     std::optional<int> scene) {
  const tinygltf::Model model = parseModel(bytes, name, folder);
  MeshBuilder builder(model, name, folder);
  for (const int root : chosenScene(model, scene, name).nodes) builder.addNode(root, Mat4(1.0));
  return builder.finish();
}

std::vector<GltfCamera> parseGltfCameras(std::span<const unsigned char> bytes, const std::string& name,
                                         const std::string& folder, std::optional<int> scene) {
  const tinygltf::Model model = parseModel(bytes, name, folder);
  std::vector<GltfCamera> cameras;
  std::vector<bool> visited(model.nodes.size(), false);
  std::vector<std::string> warnings;
  for (const int root : chosenScene(model, scene, name).nodes)
    walkNodes(
        model, root, Mat4(1.0), visited, name, warnings,
        [&](const tinygltf::Node& node, const std::string& path, const Mat4& world) {
          if (node.camera < 0) return;
          if (std::size_t(node.camera) >= model.cameras.size())
            failAt(name, path + ".camera", "camera " + std::to_string(node.camera) + " does not exist");
          const tinygltf::Camera& c = model.cameras[std::size_t(node.camera)];
          const std::string cameraPath = "cameras[" + std::to_string(node.camera) + "]";
          if (c.type != "perspective")
            failAt(name, cameraPath,
                   (c.type == "orthographic" ? "an " : "a ") + c.type + " camera is not supported: only perspective");
          const double yfov = c.perspective.yfov;
          if (!(yfov > 0.0 && yfov < M_PI)) failAt(name, cameraPath + ".perspective.yfov", "must be in (0, pi)");
          cameras.push_back({c.name, node.camera, yfov, cameraPose(world, name, path)});
        });
  return cameras;
}

std::vector<GltfCamera> loadGltfCameras(const std::string& path, std::optional<int> scene) {
  const std::string text = readUserText(path, "glTF file", true);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parseGltfCameras(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()), path,
                          folder.empty() ? "." : folder, scene);
}

LoadedMesh loadGltf(const std::string& path, std::optional<int> scene) {
  const std::string text = readUserText(path, "glTF file", true);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parseGltf(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()), path,
                   folder.empty() ? "." : folder, scene);
}

}  // namespace orbit::scene
