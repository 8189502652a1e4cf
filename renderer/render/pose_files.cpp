#include "render/pose_files.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "base/error.hpp"
#include "base/output_file.hpp"

namespace orbit::render {
void writePoseFiles(const std::string& directory, const PoseFormats& formats, const camera::Intrinsics& intrinsics,
                    std::span<const camera::PosedImage> images, std::optional<double> depthUnitScale) {
  const std::filesystem::path dir(directory);
  if (formats.colmap) {
    const std::filesystem::path colmap = dir / "colmap";
    std::error_code ec;
    std::filesystem::create_directory(colmap, ec);
    if (ec || !std::filesystem::is_directory(colmap))
      throw std::runtime_error("cannot create " + colmap.string() + ": " +
                               (ec ? ec.message() : std::string("a file of that name is in the way")));
    base::writeTextOutput((colmap / "cameras.txt").string(), camera::colmapCamerasText(intrinsics));
    base::writeTextOutput((colmap / "images.txt").string(), camera::colmapImagesText(images));
    base::writeTextOutput((colmap / "points3D.txt").string(), camera::colmapPointsText());
  }
  if (formats.nerf)
    base::writeTextOutput((dir / "transforms.json").string(),
                          camera::nerfTransformsJson(intrinsics, images, depthUnitScale));
}

}  // namespace orbit::render
