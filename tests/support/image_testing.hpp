#pragma once
// Small helpers the image tests share: random and filled images, files as bytes, directory
// listings, and the message of an expected exception.

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "base/input_files.hpp"
#include "base/output_file.hpp"
#include "golden.hpp"
#include "image/compare.hpp"
#include "image/image.hpp"
#include "image/png.hpp"
#include "temp_dir.hpp"

namespace orbit::testing::images {

using namespace orbit::image;
using orbit::testing::checkAgainstGolden;
using orbit::testing::GoldenResult;
namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;
using orbit::testing::TempDir;
namespace base = orbit::base;

/// The names in `dir`, sorted.
inline std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline Bytes readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

inline Bytes bytesOf(const std::string& text) { return Bytes(text.begin(), text.end()); }

inline Image randomImage(std::uint32_t w, std::uint32_t h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  Image image(w, h);
  for (std::uint8_t& b : image.rgba) b = static_cast<std::uint8_t>(byte(rng));
  return image;
}

/// `image` with every alpha set to 255.
inline Image opaque(Image image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

/// Image filled with one colour.
inline Image filled(std::uint32_t w, std::uint32_t h, std::array<std::uint8_t, 4> rgba) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = rgba[i % 4];
  return image;
}

inline std::array<int, 4> pixelOf(const Image& image, std::uint32_t x, std::uint32_t y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

/// Runs `f`, expects an exception of type E, returns its message ("" and a failure otherwise).
template <typename E, typename F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type, message: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no exception";
  return "";
}

}  // namespace orbit::testing::images
