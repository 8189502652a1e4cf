#include "golden.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "base/error.hpp"
#include "image/compare.hpp"
#include "image/png.hpp"

namespace orbit::testing {

using namespace orbit::image;
namespace {

namespace fs = std::filesystem;

bool allOpaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return false;
  return true;
}

void createDirectories(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir.string() + ": " + ec.message());
}

/// Writes `image` to `path` (RGB when opaque, so that it reads back equal), returns the path.
std::string save(const Image& image, const fs::path& path) {
  writePngFile(path.string(), image, PngOptions{.alpha = !allOpaque(image), .zlibLevel = 1});
  return path.string();
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g%%", fraction * 100.0);
  return text;
}

std::string sizeOf(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

}  // namespace

GoldenResult checkAgainstGolden(const Image& actual, const std::string& goldenPath, int tolerance,
                                double allowedFraction, const std::string& failureDir) {
  if (tolerance < 0 || tolerance > 255)
    throw InputError("golden check of " + goldenPath + ": tolerance " + std::to_string(tolerance) +
                     " is outside 0..255");
  if (!(allowedFraction >= 0.0 && allowedFraction <= 1.0))
    throw InputError("golden check of " + goldenPath + ": allowed fraction " + std::to_string(allowedFraction) +
                     " is outside 0..1");

  if (const char* update = std::getenv("ORBIT_UPDATE_GOLDENS"); update != nullptr && std::string(update) == "1") {
    createDirectories(fs::path(goldenPath).parent_path());
    save(actual, goldenPath);
    return {true, "updated golden " + goldenPath + " (" + sizeOf(actual) + ") because ORBIT_UPDATE_GOLDENS=1"};
  }

  const fs::path dir(failureDir);
  const std::string stem = fs::path(goldenPath).stem().string();
  const auto failWith = [&](const std::string& what, const Image* expected, const Image* diff) {
    createDirectories(dir);
    std::string written = save(actual, dir / (stem + ".actual.png"));
    if (expected != nullptr) written += ", " + save(*expected, dir / (stem + ".expected.png"));
    if (diff != nullptr) written += ", " + save(*diff, dir / (stem + ".diff.png"));
    return GoldenResult{false, what + "; wrote " + written};
  };

  std::error_code ec;
  if (!fs::exists(goldenPath, ec))
    return failWith("golden " + goldenPath + " is missing (run with ORBIT_UPDATE_GOLDENS=1 to create it)", nullptr,
                    nullptr);
  Image expected;
  try {
    expected = readPng(goldenPath);
  } catch (const InputError& e) {
    return failWith(std::string("cannot read golden: ") + e.what(), nullptr, nullptr);
  }
  if (expected.width != actual.width || expected.height != actual.height)
    return failWith("golden " + goldenPath + " is " + sizeOf(expected) + ", the image is " + sizeOf(actual), &expected,
                    nullptr);

  const ImageDifference d = compareImages(actual, expected, tolerance);
  const std::string counts =
      std::to_string(d.differingPixels) + " of " + std::to_string(std::uint64_t{d.width} * d.height) + " pixels (" +
      percent(d.differingFraction) + ") differ by more than " + std::to_string(tolerance) + " (allowed " +
      percent(allowedFraction) + "), largest channel difference " + std::to_string(d.maxChannelDifference);
  if (d.differingFraction <= allowedFraction) return {true, "matches golden " + goldenPath + ": " + counts};
  return failWith("differs from golden " + goldenPath + ": " + counts, &expected, &d.diff);
}

}  // namespace orbit::testing
