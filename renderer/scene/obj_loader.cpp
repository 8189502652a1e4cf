#include "scene/obj_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <utility>

#include <tiny_obj_loader.h>
#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "base/input_files.hpp"
#include "scene/obj_screen.hpp"
#include "scene/text_file.hpp"

namespace orbit::scene {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

/// Reads each `mtllib` relative to the OBJ's folder, as tinyobjloader's own reader does, and
/// remembers which folder every material came from: map_Kd names are relative to their .mtl
/// file, which need not sit beside the OBJ ("mtllib materials/a.mtl"). Unlike tinyobjloader's
/// reader it does not split the folder at ':' (a search-path separator there).
class MtlReader : public tinyobj::MaterialReader {
 public:
  explicit MtlReader(fs::path objFolder) : objFolder_(std::move(objFolder)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* materialIndex, std::string* warn, std::string* err) override {
    const fs::path file = objFolder_ / name;
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      if (warn) *warn += "material file '" + file.string() + "' not found; faces drawn with the default material\n";
      return false;
    }
    base::noteInputFile(file.string());
    tinyobj::LoadMtl(materialIndex, materials, &in, warn, err);
    folderOf.resize(materials->size(), file.parent_path());
    return true;
  }

  std::vector<fs::path> folderOf;  ///< of each material, by index

 private:
  fs::path objFolder_;
};

/// The file `name` (a map_Kd entry) names relative to `folder`, or nothing when there is no
/// such file. Files written on Windows may separate folders with backslashes.
std::optional<fs::path> findTexture(const fs::path& folder, std::string name) {
  std::error_code ec;
  fs::path candidate = folder / name;
  if (fs::is_regular_file(candidate, ec)) return candidate;
  if (name.find('\\') == std::string::npos) return std::nullopt;
  std::replace(name.begin(), name.end(), '\\', '/');
  candidate = folder / name;
  if (fs::is_regular_file(candidate, ec)) return candidate;
  return std::nullopt;
}

/// An istream's view of a string, without the copy std::istringstream makes.
class TextBuffer : public std::streambuf {
 public:
  explicit TextBuffer(std::string& text) { setg(text.data(), text.data(), text.data() + text.size()); }
};

}  // namespace

LoadedMesh loadObj(const std::string& path) {
  return parseObj(readUserText(path, "OBJ file", /*regularOnly=*/false), fs::path(path).parent_path(),
                  "OBJ '" + path + "'");
}

namespace {

/// What tinyobjloader read, with the folder of each material's .mtl (for its textures).
struct ObjData {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::vector<fs::path> materialFolders;
};

/// Parses `text` (screened first) with tinyobjloader, triangulating; its warnings are appended
/// to `warnings`. Throws InputError for what it cannot read and for faces of one or two vertices.
ObjData readObj(std::string& text, const fs::path& folder, const std::string& what,
                std::vector<std::string>& warnings) {
  screenObjText(text, what);
  TextBuffer buffer(text);
  std::istream in(&buffer);
  MtlReader mtlReader(folder);
  ObjData obj;
  std::string warning, error;
  if (!tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &warning, &error, &in, &mtlReader,
                        /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
    const std::vector<std::string> errors = lines(error);
    throw InputError(what + ": " + (errors.empty() ? std::string("cannot be read") : errors.front()));
  }
  // A face of one or two vertices (a file cut off in the middle of a face line) is dropped with
  // a warning by tinyobjloader; here the file is refused.
  if (warning.find("Degenerated face found") != std::string::npos)
    throw InputError(what + ": a face has fewer than three vertices (a truncated or damaged file?)");
  for (const std::string& w : lines(warning))
    // Our material reader has already named the missing .mtl; tinyobjloader adds a vaguer line.
    if (w.rfind("Failed to load material file(s)", 0) != 0) warnings.push_back(what + ": " + w);
  obj.materialFolders = std::move(mtlReader.folderOf);
  return obj;
}

/// The file's materials, then a default one for faces without: returns the default's index. A
/// texture file that is missing is a warning, as a missing .mtl is: the material keeps its Kd
/// colour and an empty diffuseTexture, so a non-empty one names a file that exists.
std::uint32_t addMaterials(const ObjData& obj, const fs::path& folder, const std::string& what, LoadedMesh& out) {
  for (std::size_t i = 0; i < obj.materials.size(); ++i) {
    const tinyobj::material_t& m = obj.materials[i];
    Material mat = colorMaterial(m.name, glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]));
    if (!m.diffuse_texname.empty()) {
      const fs::path mtlFolder = i < obj.materialFolders.size() ? obj.materialFolders[i] : folder;
      if (const std::optional<fs::path> texture = findTexture(mtlFolder, m.diffuse_texname))
        mat.diffuseTexture = texture->string();
      else
        out.warnings.push_back(what + ": material '" + m.name + "': texture '" +
                               (mtlFolder / m.diffuse_texname).string() + "' not found; drawn with its Kd colour");
    }
    out.mesh.materials.push_back(mat);
  }
  out.mesh.materials.push_back(defaultMaterial());
  return static_cast<std::uint32_t>(out.mesh.materials.size() - 1);
}

/// One output vertex per distinct (position, normal, uv) triple of a file's face corners. The
/// output vertices at one position form a chain (firstAt, nextAt): a file rarely gives one
/// position more than a few normal/uv pairs, so a lookup walks one or two links (a std::map of
/// triples took most of the load time of a million-triangle file).
class VertexWelder {
 public:
  explicit VertexWelder(std::size_t positionCount) : firstAt_(positionCount, kNone) {}

  /// The output vertex of corner `i`, and whether it is new.
  std::pair<std::uint32_t, bool> findOrAdd(const tinyobj::index_t& i) {
    std::uint32_t& first = firstAt_[static_cast<std::size_t>(i.vertex_index)];
    const std::pair<int, int> attributes{i.normal_index, i.texcoord_index};
    for (std::uint32_t v = first; v != kNone; v = nextAt_[v])
      if (attributesOf_[v] == attributes) return {v, false};
    const auto v = static_cast<std::uint32_t>(attributesOf_.size());
    attributesOf_.push_back(attributes);
    nextAt_.push_back(first);
    first = v;
    return {v, true};
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> firstAt_, nextAt_;
  std::vector<std::pair<int, int>> attributesOf_;  // (normal, uv) index of each output vertex
};

/// The triangles as the file welds them: position indices of the file, kept alongside the
/// output so that computed normals are shared by every vertex at one position.
struct Welding {
  std::vector<std::uint32_t> positionIndex;      ///< of each output vertex
  std::vector<std::uint32_t> trianglePositions;  ///< of each triangle corner
  bool allHaveNormals = true;
};

/// Appends the output vertex of corner `i` (position, normal or zero, uv or zero).
void appendVertex(const tinyobj::attrib_t& attrib, const tinyobj::index_t& i, Mesh& mesh) {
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
}

/// Every triangle of every shape into `mesh` (indices, welded vertices, materials). Throws
/// InputError for an index out of range or a face that was not triangulated.
Welding addTriangles(const ObjData& obj, std::uint32_t fallbackMaterial, const std::string& what, Mesh& mesh) {
  const std::size_t positionCount = obj.attrib.vertices.size() / 3;
  const std::size_t normalCount = obj.attrib.normals.size() / 3;
  const std::size_t uvCount = obj.attrib.texcoords.size() / 2;
  VertexWelder welder(positionCount);
  Welding w;
  std::size_t cornerCount = 0;
  for (const tinyobj::shape_t& shape : obj.shapes) cornerCount += shape.mesh.indices.size();
  mesh.indices.reserve(cornerCount);
  w.trianglePositions.reserve(cornerCount);
  for (const tinyobj::shape_t& shape : obj.shapes) {
    const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      if (shape.mesh.num_face_vertices[f] != 3) throw InputError(what + ": a face could not be triangulated");
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t& i = idx[3 * f + k];
        if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= positionCount ||
            i.normal_index >= static_cast<int>(normalCount) || i.texcoord_index >= static_cast<int>(uvCount))
          throw InputError(what + ": face " + std::to_string(f + 1) + " of '" + shape.name +
                           "' has an index out of range");
        w.allHaveNormals = w.allHaveNormals && i.normal_index >= 0;
        const auto [vertex, inserted] = welder.findOrAdd(i);
        if (inserted) {
          appendVertex(obj.attrib, i, mesh);
          w.positionIndex.push_back(static_cast<std::uint32_t>(i.vertex_index));
        }
        mesh.indices.push_back(vertex);
        w.trianglePositions.push_back(static_cast<std::uint32_t>(i.vertex_index));
      }
      const int m = shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[f];
      mesh.triangleMaterial.push_back(m >= 0 && static_cast<std::uint32_t>(m) < fallbackMaterial
                                          ? static_cast<std::uint32_t>(m)
                                          : fallbackMaterial);
    }
  }
  return w;
}

/// Smooth normals where the file gives none (shared at each of its positions), else the file's
/// normals made unit.
void finishNormals(const tinyobj::attrib_t& attrib, const Welding& w, Mesh& mesh) {
  if (!w.allHaveNormals) {
    const std::size_t positionCount = attrib.vertices.size() / 3;
    std::vector<glm::vec3> filePositions(positionCount);
    for (std::size_t i = 0; i < positionCount; ++i)
      filePositions[i] = glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
    const std::vector<glm::vec3> smooth = smoothNormals(filePositions, w.trianglePositions);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) mesh.normals[v] = smooth[w.positionIndex[v]];
    return;
  }
  // In double: the square of a large float component (1e30) would overflow. A normal that is
  // not finite stays so, for validate() to refuse.
  for (glm::vec3& n : mesh.normals) {
    const glm::dvec3 d(n);
    const double len = glm::length(d);
    if (std::isfinite(len)) n = len > 0.0 ? glm::vec3(d / len) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace

LoadedMesh parseObj(std::string text, const std::filesystem::path& folder, const std::string& what) {
  LoadedMesh out;
  const ObjData obj = readObj(text, folder, what, out.warnings);
  const std::uint32_t fallbackMaterial = addMaterials(obj, folder, what, out);
  const Welding welding = addTriangles(obj, fallbackMaterial, what, out.mesh);
  if (out.mesh.indices.empty()) throw InputError(what + " has no faces (empty, or not an OBJ file)");
  finishNormals(obj.attrib, welding, out.mesh);
  out.mesh.closed =
      isClosed(welding.trianglePositions, obj.attrib.vertices.size() / 3);  // welded by the file's v indices
  validate(out.mesh, what);
  return out;
}

ObjPoints parseObjPoints(std::string text, const std::string& what) {
  std::vector<std::string> warnings;
  const ObjData obj = readObj(text, "/nonexistent", what, warnings);  // materials are not needed
  ObjPoints out;
  const std::size_t n = obj.attrib.vertices.size() / 3;
  for (std::size_t i = 0; i < n; ++i)
    out.positions.emplace_back(obj.attrib.vertices[3 * i], obj.attrib.vertices[3 * i + 1], obj.attrib.vertices[3 * i + 2]);
  // Each position's normal: the mean of the vn its face corners give it, or, when some has none,
  // the area-weighted normal of its faces.
  std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
  bool everyCornerHasNormal = true;
  for (const tinyobj::shape_t& shape : obj.shapes)
    for (const tinyobj::index_t& i : shape.mesh.indices) {
      if (i.vertex_index < 0 || std::size_t(i.vertex_index) >= n)
        throw InputError(what + ": a face names vertex " + std::to_string(i.vertex_index + 1) + " of " +
                         std::to_string(n));
      out.triangles.push_back(static_cast<std::uint32_t>(i.vertex_index));
      if (i.normal_index < 0 || std::size_t(i.normal_index) * 3 + 2 >= obj.attrib.normals.size()) {
        everyCornerHasNormal = false;
        continue;
      }
      const float* vn = &obj.attrib.normals[std::size_t(i.normal_index) * 3];
      sum[std::size_t(i.vertex_index)] += glm::dvec3(vn[0], vn[1], vn[2]);
    }
  if (out.triangles.empty()) return out;  // a point cloud: no normals
  if (!everyCornerHasNormal) {  // area-weighted: the faces' cross products summed at their corners
    std::fill(sum.begin(), sum.end(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < out.triangles.size(); t += 3) {
      const glm::dvec3 &a = out.positions[out.triangles[t]], &b = out.positions[out.triangles[t + 1]],
                       &c = out.positions[out.triangles[t + 2]];
      const glm::dvec3 face = glm::cross(b - a, c - a);
      for (int k = 0; k < 3; ++k) sum[out.triangles[t + std::size_t(k)]] += face;
    }
  }
  // Unit, or zero where it cannot be told (a vertex of no face, vn 0 0 0, faces that cancel).
  for (const glm::dvec3& s : sum) {
    const double len = glm::length(s);
    out.normals.push_back(len > 0.0 && std::isfinite(len) ? s / len : glm::dvec3(0.0));
  }
  return out;
}

ObjPoints loadObjPoints(const std::string& path) {
  return parseObjPoints(readUserText(path, "OBJ file", /*regularOnly=*/false), "OBJ '" + path + "'");
}

}  // namespace orbit::scene
