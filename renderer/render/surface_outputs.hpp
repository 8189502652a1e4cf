#pragma once
// The outputs beside a frame's colour PNG (depth, normals, object ids: `--outputs`), from the
// surface pass's maps (image/surface_maps.hpp), and their files, named after the colour frame:
//   frame_0000.depth.exr   float EXR, channel Z: depth in scene units, +inf where nothing is seen
//   frame_0000.depth.png   with a depth PNG scale S: 16-bit grey, round(depth·S), 0 = nothing
//   frame_0000.normal.exr  float EXR, channels X Y Z: unit normals, world space (or camera space)
//   frame_0000.normal.png  8-bit RGB, round(255·(n·0.5 + 0.5)); black where nothing is seen
//   frame_0000.mask.png    16-bit grey, object ids: 0 = nothing, 1.. = the scene's mesh entries
// and objects.json, which maps each id to its mesh entry. Colour is always written: the pose
// files name it. Everything here is plain CPU work: the sequences do it on their encoding thread
// (frame_writer.hpp), a picture (still_render.hpp) for its one frame on the calling thread.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera_geometry.hpp"
#include "camera/pose_export.hpp"
#include "image/exr.hpp"
#include "image/surface_maps.hpp"
#include "render/frame_files.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

struct OutputSet {
  bool depth = false;
  bool normal = false;
  bool mask = false;
  bool surface() const { return depth || normal || mask; }
};

/// How the surface outputs are written.
struct SurfaceOptions {
  OutputSet outputs;
  bool rayDepth = false;                ///< distance along each pixel's ray, not the optical axis
  bool cameraNormals = false;           ///< Orbit's camera axes (x right, y up, z backward)
  std::optional<double> depthPngScale;  ///< S (> 0): also the 16-bit PNG of round(depth·S)
  image::ExrCompression exrCompression = image::ExrCompression::Rle;  ///< of the EXR files
};

/// Refuses, before anything is drawn, a depth PNG scale that could overflow: every axis depth
/// the frames can hold is below `farPlane` (the largest far plane of the frames), and every ray
/// depth below it times the ray's length at the image's corner (1 / the cosine there, from
/// `intrinsics`), so S times that must stay within 65535. A scene of more than 65535 meshes
/// cannot have a mask. Throws InputError.
void checkSurfaceLimits(const SurfaceOptions& options, double farPlane, const camera::Intrinsics& intrinsics,
                        std::size_t meshCount);

/// The files of the frame whose colour PNG is `colorPath` (that first), in the order written.
std::vector<std::string> framePaths(const std::string& colorPath, const SurfaceOptions& options);
/// transforms.json's depth_file_path and mask_path for the frame `colorFile` (empty when off):
/// the depth PNG when there is one (what nerfstudio reads, with depth_unit_scale_factor 1/S),
/// else the depth EXR.
std::string depthFileFor(const std::string& colorFile, const SurfaceOptions& options);
std::string maskFileFor(const std::string& colorFile, const SurfaceOptions& options);

/// A file's name and its encoded bytes.
struct EncodedFile {
  std::string path;
  std::vector<std::uint8_t> bytes;
};

/// The surface files of one frame (all of framePaths() but the colour PNG), encoded from `maps`
/// seen by a camera of orientation `camera`. Throws InternalError when a depth exceeds the PNG's
/// range after all (checkSurfaceLimits, called first, makes that impossible): a depth is never
/// clipped.
std::vector<EncodedFile> encodeSurfaceFiles(const std::string& colorPath, const image::SurfaceMaps& maps,
                                            const math::Quat& camera, const SurfaceOptions& options);

/// objects.json: {"background": 0, "objects": [{"id": 1, "name": ..., "source": ..., "index": 0}, ...]}.
std::string objectsJson(const scene::Scene& scene);

}  // namespace orbit::render
