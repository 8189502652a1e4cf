#include "scene/obj_loader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <string_view>
#include <utility>

#include <tiny_obj_loader.h>
#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "base/input_files.hpp"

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

/// True when `field` is a whole number as OBJ files write them: [+-] digits [. digits] or
/// [+-] . digits, then an optional exponent of at most nine digits. tinyobjloader reads such a
/// field whole; anything else it reads as 0 ("nan", "abc", ".", "-", "1e") or in part ("1.2.3"
/// is 1.2, "1,5" is 1), without a word.
bool isObjNumber(std::string_view f) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  std::size_t i = 0, digits = 0;
  if (i < f.size() && (f[i] == '+' || f[i] == '-')) ++i;
  for (; i < f.size() && digit(f[i]); ++i) ++digits;
  if (i < f.size() && f[i] == '.')
    for (++i; i < f.size() && digit(f[i]); ++i) ++digits;
  if (digits == 0) return false;
  if (i < f.size() && (f[i] == 'e' || f[i] == 'E')) {
    ++i;
    if (i < f.size() && (f[i] == '+' || f[i] == '-')) ++i;
    std::size_t exponent = 0;
    for (; i < f.size() && digit(f[i]); ++i) ++exponent;
    if (exponent == 0 || exponent > 9) return false;
  }
  return i == f.size();
}

/// The most corners one OBJ face may have (real files: a few, a CAD cap now and then dozens).
constexpr std::size_t kMaxFaceCorners = 1024;

namespace screen {

bool blank(char c) { return c == ' ' || c == '\t'; }
bool lineEnd(char c) { return c == '\n' || c == '\r'; }

/// Refuses a face line at `i` (its 'f') of more than kMaxFaceCorners corners: tinyobjloader
/// triangulates a polygon in time growing with the square of its corners (a fuzzed face of
/// 12,298 took more than 10 s).
void checkFaceCorners(std::string_view text, std::size_t i, std::size_t line, const std::string& what) {
  const std::size_t n = text.size();
  std::size_t corners = 0;
  for (std::size_t j = i + 1; j < n && !lineEnd(text[j]) && text[j] != '#';) {
    while (j < n && blank(text[j])) ++j;
    if (j >= n || lineEnd(text[j]) || text[j] == '#') break;
    ++corners;
    while (j < n && !blank(text[j]) && !lineEnd(text[j])) ++j;
  }
  if (corners > kMaxFaceCorners)
    throw InputError(what + ": line " + std::to_string(line) + ": a face of " + std::to_string(corners) +
                     " corners; at most " + std::to_string(kMaxFaceCorners) + " are read");
}

/// Checks the fields of the v, vn or vt line whose keyword (`keyword` characters) starts at `i`:
/// numbers up to a comment, at least `needed`. Returns where the line's fields end.
std::size_t checkNumbers(std::string_view text, std::size_t i, std::size_t keyword, std::size_t needed,
                         std::size_t line, const std::string& what) {
  const std::size_t n = text.size();
  const std::string name(text.substr(i, keyword));
  std::size_t numbers = 0;
  for (i += keyword; i < n && !lineEnd(text[i]);) {
    if (blank(text[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < n && !blank(text[end]) && !lineEnd(text[end])) ++end;
    const std::string_view field = text.substr(i, end - i);
    if (field.front() == '#') break;
    if (!isObjNumber(field))
      throw InputError(what + ": line " + std::to_string(line) + ": '" + std::string(field.substr(0, 40)) +
                       "' is not a number");
    ++numbers;
    i = end;
  }
  if (numbers < needed)
    throw InputError(what + ": line " + std::to_string(line) + ": a '" + name + "' line needs " +
                     std::to_string(needed) + (needed == 1 ? " number" : " numbers") + ", it has " +
                     std::to_string(numbers));
  return i;
}

}  // namespace screen

/// Prepares OBJ text for tinyobjloader, in one pass over its lines (split at \n or \r, as
/// tinyobjloader splits them; the keyword may follow blanks):
///   - skin-weight lines ("vw ...") become comments: nothing here uses them, and tinyobjloader
///     converts their joint numbers to int unchecked, undefined behaviour for "vw 0 1e30 1"
///     (found by the OBJ fuzz target; fuzz/regressions/obj);
///   - the fields of a v, vn or vt line, up to a field that starts a comment (#), must be
///     numbers (isObjNumber), at least three of them (one for vt): otherwise an InputError names
///     the line, where tinyobjloader would read 0 without a word.
void screenObjText(std::string& text, const std::string& what) {
  using screen::blank;
  const std::size_t n = text.size();
  const char* const data = text.data();
  std::size_t line = 1;
  std::size_t nextNewline = 0;  // of the \n at or after i; found again only once passed
  for (std::size_t i = 0; i < n;) {
    while (i < n && blank(text[i])) ++i;
    if (i + 2 < n && text[i] == 'v' && text[i + 1] == 'w' && blank(text[i + 2])) text[i] = '#';
    std::size_t keyword = 0, needed = 0;  // the keyword's length, and the numbers it needs
    if (i + 1 < n && text[i] == 'v' && blank(text[i + 1])) {
      keyword = 1;
      needed = 3;
    } else if (i + 2 < n && text[i] == 'v' && (text[i + 1] == 'n' || text[i + 1] == 't') && blank(text[i + 2])) {
      keyword = 2;
      needed = text[i + 1] == 'n' ? 3 : 1;
    }
    if (i + 1 < n && text[i] == 'f' && blank(text[i + 1])) screen::checkFaceCorners(text, i, line, what);
    if (keyword > 0) i = screen::checkNumbers(text, i, keyword, needed, line, what);
    // On to the next line: memchr finds a \n fast; a \r before it that is not part of \r\n
    // ends a line too (old Mac files).
    if (nextNewline < i || nextNewline == 0) {
      const void* found = std::memchr(data + i, '\n', n - i);
      nextNewline = found != nullptr ? static_cast<std::size_t>(static_cast<const char*>(found) - data) : n;
    }
    const void* cr = std::memchr(data + i, '\r', nextNewline - i);
    const std::size_t crAt = cr != nullptr ? static_cast<std::size_t>(static_cast<const char*>(cr) - data) : n;
    i = (crAt + 1 < nextNewline ? crAt : nextNewline) + 1;
    ++line;
  }
}

/// An istream's view of a string, without the copy std::istringstream makes.
class TextBuffer : public std::streambuf {
 public:
  explicit TextBuffer(std::string& text) { setg(text.data(), text.data(), text.data() + text.size()); }
};

}  // namespace

namespace {

/// The file's text, checked to be a readable regular file; noted as an input.
std::string readObjText(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(what + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(what + " is a directory, not a file");

  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + ": cannot be opened");
  base::noteInputFile(path);
  std::string text;
  if (const std::uintmax_t size = fs::file_size(path, ec); !ec) text.reserve(static_cast<std::size_t>(size));
  std::array<char, 1 << 16> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0)
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(what + ": error while reading the file");
  return text;
}

}  // namespace

LoadedMesh loadObj(const std::string& path) {
  const std::string what = "OBJ '" + path + "'";
  return parseObj(readObjText(path, what), fs::path(path).parent_path(), what);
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
    Material mat{m.name, glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]), ""};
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
  out.mesh.materials.push_back(Material{"default", glm::vec3(0.8f), ""});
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
      const glm::dvec3 n = glm::cross(b - a, c - a);
      for (int k = 0; k < 3; ++k) sum[out.triangles[t + std::size_t(k)]] += n;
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
  const std::string what = "OBJ '" + path + "'";
  return parseObjPoints(readObjText(path, what), what);
}

}  // namespace orbit::scene
