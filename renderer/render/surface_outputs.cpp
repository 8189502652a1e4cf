#include "render/surface_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "image/exr.hpp"
#include "image/image.hpp"
#include "image/png.hpp"
#include "render/frame_files.hpp"
#include "render/option_error.hpp"

namespace orbit::render {
namespace {

constexpr double kPngMax = 65535.0;

std::string formatNumber(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

/// The 16-bit depth PNG: round(depth·scale), 0 where nothing is seen.
std::vector<std::uint8_t> depthPng(const image::SurfaceMaps& maps, double scale, const std::string& path) {
  std::vector<std::uint16_t> values(maps.pixels(), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (maps.id[i] == 0) continue;
    const double v = std::round(double(maps.depth(i)) * scale);
    if (!(v <= kPngMax))
      throw InternalError(path + ": depth " + formatNumber(maps.depth(i)) + " at pixel (" +
                          std::to_string(i % maps.width) + ", " + std::to_string(i / maps.width) +
                          ") times the depth PNG scale " + formatNumber(scale) +
                          " is past 65535 (checkSurfaceLimits should have refused the scale)");
    values[i] = static_cast<std::uint16_t>(v);
  }
  return image::encodeGray16Png(maps.width, maps.height, values);
}

/// The normals in the camera's axes (C⁻¹·n), when asked for: 3 floats a pixel.
std::vector<float> cameraNormals(const image::SurfaceMaps& maps, const math::Quat& camera) {
  const glm::mat3 toCamera(glm::mat3_cast(glm::conjugate(glm::normalize(camera))));
  std::vector<float> out(3 * maps.pixels());
  for (std::size_t i = 0; i < maps.pixels(); ++i) {
    const float* w = maps.normal(i);
    const glm::vec3 n = toCamera * glm::vec3(w[0], w[1], w[2]);
    for (int c = 0; c < 3; ++c) out[3 * i + c] = n[c];
  }
  return out;
}

/// round(255·(n·0.5 + 0.5)), clamped to 0..255: floor(127.5·n + 128), which rounds halves up
/// as lround does for these positive values, without a library call per channel.
std::uint8_t normalByte(float n) { return static_cast<std::uint8_t>(std::clamp(127.5f * n + 128.0f, 0.0f, 255.0f)); }

/// `normals`: a pixel's normal every `stride` floats.
std::vector<std::uint8_t> normalPng(const image::SurfaceMaps& maps, const float* normals, std::size_t stride) {
  image::Image picture(maps.width, maps.height);
  for (std::size_t i = 0; i < maps.pixels(); ++i) {
    std::uint8_t* p = picture.rgba.data() + 4 * i;
    if (maps.id[i] == 0) continue;  // black: no unit normal maps there
    for (int c = 0; c < 3; ++c) p[c] = normalByte(normals[stride * i + c]);
  }
  image::PngOptions png;  // RGB: the fourth byte is dropped
  png.runLengths = true;
  return image::encodePng(picture, png);
}

std::vector<std::uint8_t> maskPng(const image::SurfaceMaps& maps) {
  std::vector<std::uint16_t> ids(maps.pixels());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::uint16_t>(maps.id[i]);  // <= 65535: checked
  return image::encodeGray16Png(maps.width, maps.height, ids);
}

}  // namespace

void checkSurfaceLimits(const SurfaceOptions& options, double farPlane, const camera::Intrinsics& intrinsics,
                        std::size_t meshCount) {
  if (options.outputs.mask && meshCount > 65535)
    throw OptionError(Option::MaskOutput, "the scene has " + std::to_string(meshCount) +
                                              " meshes, more than a 16-bit mask can tell apart (65535)");
  if (!options.depthPngScale) return;
  const double scale = *options.depthPngScale;
  const double corner = std::hypot(1.0, intrinsics.cx / intrinsics.fx, intrinsics.cy / intrinsics.fy);
  const double farthest = options.rayDepth ? farPlane * corner : farPlane;
  if (std::round(farthest * scale) > kPngMax)
    throw OptionError(Option::DepthPngScale,
                      "depths here reach " + formatNumber(farthest) +
                          (options.rayDepth ? " scene units (the far plane, along the corner's ray), and "
                                            : " scene units (the far plane), and ") +
                          formatNumber(scale) + " times that is " + formatNumber(farthest * scale) +
                          ", past the 16-bit PNG's 65535; at most " +
                          formatNumber(std::floor(kPngMax / farthest * 1e3) / 1e3) + " fits");
}

std::vector<std::string> framePaths(const std::string& colorPath, const SurfaceOptions& options) {
  std::vector<std::string> paths{colorPath};
  if (options.outputs.depth) paths.push_back(framePath(colorPath, FrameFile::DepthExr));
  if (options.outputs.depth && options.depthPngScale) paths.push_back(framePath(colorPath, FrameFile::DepthPng));
  if (options.outputs.normal) {
    paths.push_back(framePath(colorPath, FrameFile::NormalExr));
    paths.push_back(framePath(colorPath, FrameFile::NormalPng));
  }
  if (options.outputs.mask) paths.push_back(framePath(colorPath, FrameFile::MaskPng));
  return paths;
}

std::string depthFileFor(const std::string& colorFile, const SurfaceOptions& options) {
  if (!options.outputs.depth) return {};
  return framePath(colorFile, options.depthPngScale ? FrameFile::DepthPng : FrameFile::DepthExr);
}

std::string maskFileFor(const std::string& colorFile, const SurfaceOptions& options) {
  return options.outputs.mask ? framePath(colorFile, FrameFile::MaskPng) : std::string();
}

std::vector<EncodedFile> encodeSurfaceFiles(const std::string& colorPath, const image::SurfaceMaps& maps,
                                            const math::Quat& camera, const SurfaceOptions& options) {
  std::vector<EncodedFile> files;
  const OutputSet& out = options.outputs;
  if (out.depth) {
    const image::ExrChannelView z{"Z", maps.texels.data() + 3, 4};
    files.push_back({framePath(colorPath, FrameFile::DepthExr),
                     image::encodeExr(maps.width, maps.height, {&z, 1}, options.exrCompression)});
    if (options.depthPngScale) {
      const std::string path = framePath(colorPath, FrameFile::DepthPng);
      files.push_back({path, depthPng(maps, *options.depthPngScale, path)});
    }
  }
  if (out.normal) {
    // World normals straight from the pass's texels (4 floats a pixel), camera ones turned (3).
    const std::vector<float> turned = options.cameraNormals ? cameraNormals(maps, camera) : std::vector<float>();
    const float* normals = options.cameraNormals ? turned.data() : maps.texels.data();
    const std::size_t stride = options.cameraNormals ? 3 : 4;
    const image::ExrChannelView xyz[3] = {
        {"X", normals, stride}, {"Y", normals + 1, stride}, {"Z", normals + 2, stride}};
    files.push_back({framePath(colorPath, FrameFile::NormalExr),
                     image::encodeExr(maps.width, maps.height, xyz, options.exrCompression)});
    files.push_back({framePath(colorPath, FrameFile::NormalPng), normalPng(maps, normals, stride)});
  }
  if (out.mask) files.push_back({framePath(colorPath, FrameFile::MaskPng), maskPng(maps)});
  return files;
}

std::string objectsJson(const scene::Scene& scene) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const std::string& source = scene.meshes[i].source;
    const std::string name =
        source.rfind("builtin:", 0) == 0 ? source.substr(8) : std::filesystem::path(source).stem().string();
    objects.push_back({{"id", i + 1}, {"name", name}, {"source", source}, {"index", i}});
  }
  nlohmann::ordered_json j{{"background", 0}, {"objects", objects}};
  return j.dump(2) + "\n";
}

}  // namespace orbit::render
