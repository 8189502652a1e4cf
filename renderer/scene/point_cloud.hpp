#pragma once
// Point sets for registration (`orbit align`): an OBJ file's vertices (scene/obj_loader.hpp's
// loadObjPoints: file order, normals from its vn or its faces, its triangles), or a text file of
// one point a line, `x y z` or `x y z nx ny nz` (blank lines and lines starting with # skipped;
// every point with normals or none). Text coordinates are read in double, OBJ ones (by
// tinyobjloader) in float; either must fit a float (registration's k-d tree and posing use
// floats). An OBJ vertex whose normal cannot be told (no face, no vn, or faces that cancel) gets
// the zero vector: point-to-plane ICP leaves such target points out.

#include <cstdint>
#include <string>
#include <vector>

#include "math/types.hpp"

namespace orbit::scene {

struct PointCloud {
  std::vector<math::Vec3> points;
  std::vector<math::Vec3> normals;       ///< unit, one per point, or empty
  std::vector<std::uint32_t> triangles;  ///< an OBJ file's faces (three point indices each)
};

/// Reads `path`: an OBJ file when its name ends in .obj (any case), else a text point file.
/// Throws InputError, one line naming the file (and the line): missing or unreadable, no points,
/// a line that is not 3 or 6 finite numbers, or lines with and without normals mixed.
PointCloud loadPointCloud(const std::string& path);

/// The same for a text point file's content; `what` names it in messages.
PointCloud parsePointText(const std::string& text, const std::string& what);

}  // namespace orbit::scene
