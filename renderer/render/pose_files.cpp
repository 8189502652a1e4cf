#include "render/pose_files.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "base/error.hpp"
#include "base/output_file.hpp"

namespace orbit::render {
namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
  base::writeOutput(path.string(), std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace

PoseFormats parsePoseFormats(const std::string& text) {
  PoseFormats f;
  if (text == "none") return f;
  std::stringstream in(text);
  std::string item;
  bool any = false;
  while (std::getline(in, item, ',')) {
    any = true;
    if (item == "colmap") {
      f.colmap = true;
    } else if (item == "nerf") {
      f.nerf = true;
    } else {
      throw InputError("--poses '" + text + "': expected colmap, nerf, colmap,nerf or none");
    }
  }
  if (!any || text.back() == ',')
    throw InputError("--poses '" + text + "': expected colmap, nerf, colmap,nerf or none");
  return f;
}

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
    writeText(colmap / "cameras.txt", camera::colmapCamerasText(intrinsics));
    writeText(colmap / "images.txt", camera::colmapImagesText(images));
    writeText(colmap / "points3D.txt", camera::colmapPointsText());
  }
  if (formats.nerf) writeText(dir / "transforms.json", camera::nerfTransformsJson(intrinsics, images, depthUnitScale));
}

}  // namespace orbit::render
