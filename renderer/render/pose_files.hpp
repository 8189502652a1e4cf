#pragma once
// The camera-pose files a sequence command writes beside its frames (camera/pose_export.hpp has
// the formats): DIR/colmap/cameras.txt, images.txt and points3D.txt, and DIR/transforms.json.
// They always describe the whole sequence, whichever slice (--frames-range) of it a process
// renders: every slice writes the same bytes, so slices rendered on many machines merge by
// copying their directories together, and the files are whole from the first frame on.

#include <optional>
#include <span>
#include <string>

#include "camera/pose_export.hpp"

namespace orbit::render {

struct PoseFormats {
  bool colmap = false;
  bool nerf = false;
};

/// Writes the chosen files under `directory` (which must exist; colmap/ is created), each
/// atomically. Throws std::runtime_error naming the file on failure.
void writePoseFiles(const std::string& directory, const PoseFormats& formats, const camera::Intrinsics& intrinsics,
                    std::span<const camera::PosedImage> images, std::optional<double> depthUnitScale = std::nullopt);

}  // namespace orbit::render
