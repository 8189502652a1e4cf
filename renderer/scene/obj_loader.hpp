#pragma once
// OBJ files through tinyobjloader (Debian's libtinyobjloader-dev): polygons triangulated;
// positions, normals and texture coordinates; smooth area-weighted normals when the file has
// none; per-face materials (Kd, map_Kd) from the .mtl files it names.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/loaded_mesh.hpp"

namespace orbit::scene {

/// Loads `path`. Throws InputError naming the file when it is missing, a directory, not
/// readable as OBJ, has no triangles, or has indices out of range.
LoadedMesh loadObj(const std::string& path);

/// Parses OBJ `text` as loadObj() parses a file: `folder` is where its mtllib (and, through
/// them, map_Kd) names are looked up, and `what` goes in front of every message and warning
/// ("OBJ 'bunny.obj'"). Throws InputError as loadObj() does for what is wrong with the text.
LoadedMesh parseObj(std::string text, const std::filesystem::path& folder, const std::string& what);

/// An OBJ file as points, for registration: its `v` positions in file order (so that two files
/// pair by index), a normal each (the mean of the `vn` its face corners give it; when a corner
/// has none, the area-weighted normal of its faces; unit, or zero where it cannot be told; none
/// at all for a file without faces) and its triangles by position index (polygons
/// triangulated). Materials are not read.
struct ObjPoints {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;       ///< one per position (unit or zero), or empty
  std::vector<std::uint32_t> triangles;  ///< three position indices each
};
ObjPoints loadObjPoints(const std::string& path);
ObjPoints parseObjPoints(std::string text, const std::string& what);

}  // namespace orbit::scene
