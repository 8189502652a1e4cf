#include <algorithm>

#include "image/srgb.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_reading.hpp"

namespace orbit::scene {

Material gltfMaterial(const tinygltf::Model& model, int material, const std::string& path, const std::string& file,
                      const std::string& folder, std::map<std::string, Texture>& textures) {
  Material m;
  m.name = "default";
  m.diffuse = glm::vec3(1.0f);  // glTF's default baseColorFactor
  m.doubleSided = false;        // the default material's, and every material's unless it says
  if (material < 0) return m;
  if (std::size_t(material) >= model.materials.size())
    failAt(file, path + ".material", "material " + std::to_string(material) + " does not exist");
  const tinygltf::Material& g = model.materials[std::size_t(material)];
  const std::string pbr = "materials[" + std::to_string(material) + "].pbrMetallicRoughness";
  const std::vector<double>& f = g.pbrMetallicRoughness.baseColorFactor;
  if (f.size() != 4 || !allFinite(f)) failAt(file, pbr + ".baseColorFactor", "must be 4 finite numbers");
  m.name = g.name;
  m.doubleSided = g.doubleSided;
  // glTF's colours are linear; materials hold sRGB (as OBJ's Kd).
  const auto srgb = [](double c) { return image::srgbFromLinear(float(std::clamp(c, 0.0, 1.0))); };
  m.diffuse = {srgb(f[0]), srgb(f[1]), srgb(f[2])};
  const int texture = g.pbrMetallicRoughness.baseColorTexture.index;
  if (texture < 0) return m;
  const int image = std::size_t(texture) < model.textures.size() ? model.textures[std::size_t(texture)].source : -1;
  if (image < 0 || std::size_t(image) >= model.images.size())
    failAt(file, pbr + ".baseColorTexture", "texture " + std::to_string(texture) + " has no image");
  m.diffuseSampling = textureSampling(model, model.textures[std::size_t(texture)].sampler, file);
  m.diffuseTexture = imageTexture(model, image, file, folder, textures);
  return m;
}

int texCoordSet(const tinygltf::Model& model, int material, const std::string& file) {
  if (material < 0) return 0;  // gltfMaterial has checked that it exists
  const tinygltf::TextureInfo& t = model.materials[std::size_t(material)].pbrMetallicRoughness.baseColorTexture;
  if (t.index < 0) return 0;
  if (t.texCoord < 0 || t.texCoord > 255)
    failAt(file, "materials[" + std::to_string(material) + "].pbrMetallicRoughness.baseColorTexture.texCoord",
           "must be a set number from 0 to 255");
  return t.texCoord;
}

}  // namespace orbit::scene
