#include "scene/obj_loader.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include <tiny_obj_loader.h>

#include "math/error.hpp"

namespace orbit::scene {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

}  // namespace

LoadedMesh loadObj(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string what = "OBJ '" + path + "'";
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(what + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(what + " is a directory, not a file");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = fs::path(path).parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    const std::vector<std::string> errors = lines(reader.Error());
    throw InputError(what + ": " + (errors.empty() ? std::string("cannot be read") : errors.front()));
  }
  LoadedMesh out;
  out.warnings = lines(reader.Warning());
  for (std::string& w : out.warnings) w = what + ": " + w;

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const std::size_t positionCount = attrib.vertices.size() / 3;
  const std::size_t normalCount = attrib.normals.size() / 3;
  const std::size_t uvCount = attrib.texcoords.size() / 2;

  Mesh& mesh = out.mesh;
  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    Material mat{m.name, glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]), ""};
    if (!m.diffuse_texname.empty()) mat.diffuseTexture = (fs::path(config.mtl_search_path) / m.diffuse_texname).string();
    mesh.materials.push_back(mat);
  }
  const auto fallbackMaterial = static_cast<std::uint32_t>(mesh.materials.size());
  mesh.materials.push_back(Material{"default", glm::vec3(0.8f), ""});

  // One output vertex per distinct (position, normal, uv) triple; position indices are kept
  // alongside so that computed normals are shared by every vertex at one position.
  std::map<std::tuple<int, int, int>, std::uint32_t> vertexOf;
  std::vector<std::uint32_t> positionIndex;  // of each output vertex
  std::vector<std::uint32_t> trianglePositions;
  bool allHaveNormals = true;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      if (shape.mesh.num_face_vertices[f] != 3) throw InputError(what + ": a face could not be triangulated");
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t& i = idx[3 * f + k];
        if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= positionCount ||
            i.normal_index >= static_cast<int>(normalCount) || i.texcoord_index >= static_cast<int>(uvCount))
          throw InputError(what + ": face " + std::to_string(f + 1) + " of '" + shape.name + "' has an index out of range");
        allHaveNormals = allHaveNormals && i.normal_index >= 0;
        const auto key = std::make_tuple(i.vertex_index, i.normal_index, i.texcoord_index);
        auto [it, inserted] = vertexOf.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
        if (inserted) {
          const float* p = &attrib.vertices[3 * static_cast<std::size_t>(i.vertex_index)];
          mesh.positions.emplace_back(p[0], p[1], p[2]);
          if (i.normal_index >= 0) {
            const float* n = &attrib.normals[3 * static_cast<std::size_t>(i.normal_index)];
            mesh.normals.emplace_back(n[0], n[1], n[2]);
          } else {
            mesh.normals.emplace_back(0.0f);
          }
          if (i.texcoord_index >= 0) {
            const float* t = &attrib.texcoords[2 * static_cast<std::size_t>(i.texcoord_index)];
            mesh.uvs.emplace_back(t[0], t[1]);
          } else {
            mesh.uvs.emplace_back(0.0f);
          }
          positionIndex.push_back(static_cast<std::uint32_t>(i.vertex_index));
        }
        mesh.indices.push_back(it->second);
        trianglePositions.push_back(static_cast<std::uint32_t>(i.vertex_index));
      }
      const int m = shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[f];
      mesh.triangleMaterial.push_back(m >= 0 && static_cast<std::uint32_t>(m) < fallbackMaterial
                                          ? static_cast<std::uint32_t>(m)
                                          : fallbackMaterial);
    }
  }
  if (mesh.indices.empty()) throw InputError(what + " has no faces (empty, or not an OBJ file)");

  if (!allHaveNormals) {
    std::vector<glm::vec3> filePositions(positionCount);
    for (std::size_t i = 0; i < positionCount; ++i)
      filePositions[i] = glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
    const std::vector<glm::vec3> smooth = smoothNormals(filePositions, trianglePositions);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) mesh.normals[v] = smooth[positionIndex[v]];
  } else {
    for (glm::vec3& n : mesh.normals) {
      const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  }
  validate(mesh, what);
  return out;
}

}  // namespace orbit::scene
