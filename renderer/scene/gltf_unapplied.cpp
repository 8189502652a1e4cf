#include <string>
#include <vector>

#include "scene/gltf_reading.hpp"

namespace orbit::scene {
namespace {

/// "3 materials", "1 material".
std::string count(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

/// What the file's materials use that the diffuse shading does not apply, each with how many.
std::vector<std::string> unappliedMaterialParts(const tinygltf::Model& model) {
  std::size_t normal = 0, occlusion = 0, emissive = 0, metallicRoughness = 0, alpha = 0;
  for (const tinygltf::Material& m : model.materials) {
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    normal += m.normalTexture.index >= 0;
    occlusion += m.occlusionTexture.index >= 0;
    const bool glows = m.emissiveTexture.index >= 0 ||
                       (m.emissiveFactor.size() == 3 &&
                        (m.emissiveFactor[0] != 0.0 || m.emissiveFactor[1] != 0.0 || m.emissiveFactor[2] != 0.0));
    emissive += glows;
    metallicRoughness +=
        pbr.metallicRoughnessTexture.index >= 0 || pbr.metallicFactor != 1.0 || pbr.roughnessFactor != 1.0;
    alpha += !m.alphaMode.empty() && m.alphaMode != "OPAQUE";
  }
  std::vector<std::string> parts;
  const auto add = [&parts](std::size_t n, const std::string& what, const std::string& note = "") {
    if (n > 0) parts.push_back(what + " (" + count(n, "material") + (note.empty() ? "" : ", " + note) + ")");
  };
  add(normal, "normal textures");
  add(occlusion, "occlusion textures");
  add(emissive, "emission");
  add(metallicRoughness, "metallic-roughness");
  add(alpha, "alpha mode MASK or BLEND", "drawn opaque");
  return parts;
}

}  // namespace

void warnUnapplied(const tinygltf::Model& model, std::vector<std::string>& warnings, const std::string& file) {
  std::vector<std::string> parts;
  if (!model.skins.empty())
    parts.push_back("skins (" + count(model.skins.size(), "skin") + ", drawn in the bind pose)");
  std::size_t morphed = 0;
  for (const tinygltf::Mesh& mesh : model.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) morphed += !p.targets.empty();
  if (morphed > 0) parts.push_back("morph targets (" + count(morphed, "primitive") + ", drawn without them)");
  for (std::string& part : unappliedMaterialParts(model)) parts.push_back(std::move(part));
  if (!model.extensionsUsed.empty()) {
    std::string names = "extensions";
    for (const std::string& e : model.extensionsUsed) names += " " + e;
    parts.push_back(names);
  }
  if (parts.empty()) return;
  std::string line = file + ": not applied:";
  for (std::size_t i = 0; i < parts.size(); ++i) line += (i == 0 ? " " : "; ") + parts[i];
  warnings.push_back(line);
}

}  // namespace orbit::scene
