#pragma once
// OBJ files through tinyobjloader (Debian's libtinyobjloader-dev): polygons triangulated;
// positions, normals and texture coordinates; smooth area-weighted normals when the file has
// none; per-face materials (Kd, map_Kd) from the .mtl files it names.

#include <string>
#include <vector>

#include "scene/mesh.hpp"

namespace orbit::scene {

struct LoadedMesh {
  Mesh mesh;
  /// tinyobjloader's warnings, one line each (a missing .mtl is one), for the caller to print.
  std::vector<std::string> warnings;
};

/// Loads `path`. Throws InputError naming the file when it is missing, a directory, not
/// readable as OBJ, has no triangles, or has indices out of range.
LoadedMesh loadObj(const std::string& path);

}  // namespace orbit::scene
