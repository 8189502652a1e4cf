#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "base/error.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_reading.hpp"

namespace orbit::scene {

std::string formatTolerance() {
  char text[32];
  std::snprintf(text, sizeof text, "%g", kUnitTolerance);
  return text;
}
namespace {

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

}  // namespace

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

namespace {

using Mat4 = glm::dmat4;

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
    if (std::abs(n - 1.0) > kUnitTolerance)
      warnings.push_back(file + ": " + path + ".rotation: length " + std::to_string(n) + ", further than " +
                         formatTolerance() + " from unit, normalized");
    out.rotation = q / n;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !allFinite(node.scale)) failAt(file, path + ".scale", "must be 3 finite numbers");
    out.scale = {node.scale[0], node.scale[1], node.scale[2]};
  }
}

}  // namespace

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Depth first from each root, with an explicit stack: a hostile chain of nodes must not exhaust
// the call stack.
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
    node.mesh = n.mesh;  // the file's for now: readMeshes() renumbers it
    node.camera = n.camera;
    nodes.push_back(std::move(node));
    fileIndex.push_back(index);
    const int self = static_cast<int>(nodes.size() - 1);
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.emplace_back(*c, self);
  }
  return nodes;
}

const tinygltf::Scene& chosenScene(const tinygltf::Model& model, std::optional<int> scene, const std::string& name) {
  if (model.scenes.empty()) throw InputError(name + ": the file has no scene");
  const int chosen = scene.value_or(model.defaultScene >= 0 ? model.defaultScene : 0);
  if (chosen < 0 || std::size_t(chosen) >= model.scenes.size())
    throw InputError(name + ": scene " + std::to_string(chosen) + " does not exist (the file has " +
                     std::to_string(model.scenes.size()) + ")");
  return model.scenes[std::size_t(chosen)];
}

}  // namespace orbit::scene
