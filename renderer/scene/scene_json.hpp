#pragma once
// Scene files (docs/design.md, "Scenes"): JSON to the plain-data Scene of scene.hpp. Conventions are
// docs/design.md's: rotations in any form of rotation_json.hpp, angles in degrees (keys end in _deg),
// colours sRGB in 0..1, paths relative to the scene file.
//
// The keys, all optional except meshes and each mesh's "mesh" (defaults: scene.hpp):
//   meshes[]    mesh ("builtin:NAME" with NAME one of builtinMeshNames(), or an OBJ path),
//               position [x,y,z], orientation (rotation), scale (> 0), color [r,g,b],
//               spin {axis (non-zero; stored unit), deg_per_s (required)}; at least one mesh
//   camera      target ("auto" | [x,y,z]), distance ("auto" | > 0), azimuth_deg,
//               elevation_deg (in [-90, 90]), fov_deg (in (0, 180)), up (non-zero; stored
//               unit), orientation (camera-to-world C as a rotation, or {"look_at": p})
//   lights[]    direction (non-zero; stored unit), color [r,g,b], intensity (>= 0); an empty
//               or absent list stays empty (the renderer adds a headlight)
//   background  [r,g,b] or [r,g,b,a], each in 0..1 (alpha defaults to 1)
//   render      width, height (whole numbers 1..16384), samples (1 or 4)
//   flythrough  interp ("slerp" | "squad" | "euler:SEQ"), position_interp ("linear" |
//               "catmull-rom"), keys[] (at least 2) {t (strictly increasing), position,
//               orientation (rotation or {"look_at": p})}; every key needs all three
//
// Choices where docs/design.md leaves room:
//   - An OBJ path is resolved against baseDir (kept as is when absolute) and must name an
//     existing regular file here, so the error can name the JSON path; the loader reads it.
//   - camera.orientation {"look_at": p} makes p the camera's target (the orbit camera always
//     looks at its target); it conflicts with an explicit "target". A rotation there replaces
//     azimuth and elevation, so giving it together with azimuth_deg or elevation_deg is an error.
//   - Unknown keys, wrong types, non-finite numbers and out-of-range values are errors, and so
//     (from loadSceneFile) are duplicate keys, which a JSON library would otherwise drop.
// Every error is an InputError whose message names the JSON path ("meshes[2].orientation.euler.seq:
// ..."), prefixed with the file by loadSceneFile ("scenes/x.json: meshes[0].scale: ...").

#include <cstdint>
#include <string>

#include <string_view>

#include <nlohmann/json_fwd.hpp>  // the whole library only where documents are built or read

#include "scene/scene.hpp"

namespace orbit::scene {

/// Deepest nesting of arrays and objects a scene file may have. A scene needs 6; the limit keeps
/// every walk over the document (parsing, checking, printing a value in a message, destruction)
/// far from the stack's end whatever the file holds.
inline constexpr std::size_t kMaxJsonDepth = 256;

/// Antialiasing by name (docs/performance.md, "Antialiasing by measured quality"): none (one sample), msaa4
/// (4x MSAA, the default) or edge (one sample and the post-process edge filter). Throws
/// InputError "WHERE 'METHOD': expected none, msaa4 or edge".
void applyAntialiasing(RenderSettings& render, const std::string& method, const std::string& where);

/// Largest render width or height a scene may ask for.
inline constexpr std::uint32_t kMaxImageSize = 16384;

/// The scene that `doc` describes, with defaults filled in and OBJ paths resolved against
/// `baseDir` (empty: the current directory). Throws InputError naming the JSON path.
Scene parseScene(const nlohmann::json& doc, const std::string& baseDir);

/// Reads and parses the scene file `path`; OBJ paths are relative to its folder. Throws
/// InputError naming the file when it is missing, a directory, unreadable, empty, not valid JSON
/// (with line and column), has a duplicate key, or fails parseScene().
Scene loadSceneFile(const std::string& path);

/// Parses scene JSON text as loadSceneFile() does (duplicate keys refused, syntax errors with
/// line and column); `name` goes in front of every message, `baseDir` resolves OBJ paths.
Scene parseSceneText(std::string_view text, const std::string& name, const std::string& baseDir);

/// The OBJ file `objPath` as a scene: one mesh at the origin, unscaled, unrotated and in its own
/// materials, with the default scene's camera, lights, background and render settings (no
/// fly-through: the default one is laid out for the default meshes). Throws InputError when the
/// file does not exist or is not a regular file.
Scene sceneForObj(const std::string& objPath);

}  // namespace orbit::scene
