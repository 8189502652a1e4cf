// Textures: PNG files written here byte by byte (stored deflate blocks, so no encoder is
// shared with the decoder under test) decode to the pixels put in, row 0 at the top; bad files
// name themselves; uv sampling follows texture.hpp (v = 0 is the image's bottom); the Spot model
// of ../shared/models loads with its texture when that folder is present.
#include <gtest/gtest.h>

#include "temp_dir.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "base/error.hpp"
#include "scene/obj_loader.hpp"
#include "scene/texture.hpp"

namespace texture_test {

using namespace orbit::scene;
namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

std::uint32_t crc32(const Bytes& data, std::size_t from) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = from; i < data.size(); ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void putBigEndian(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void putChunk(Bytes& png, const char* type, const Bytes& data) {
  putBigEndian(png, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  putBigEndian(png, crc32(png, start));
}

/// A PNG of `width` x `height` pixels of `channels` 8-bit samples (1 grey, 3 RGB, 4 RGBA),
/// `pixels` given row by row from the top, as the PNG specification lays them out.
Bytes makePng(std::uint32_t width, std::uint32_t height, int channels, const Bytes& pixels) {
  Bytes raw;  // each scanline starts with its filter type, 0 (none)
  const std::size_t rowBytes = std::size_t{width} * static_cast<std::size_t>(channels);
  for (std::uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), pixels.begin() + static_cast<std::ptrdiff_t>(y * rowBytes),
               pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * rowBytes));
  }
  Bytes zlib{0x78, 0x01};  // deflate, 32K window; (0x78 << 8 | 0x01) is a multiple of 31
  std::size_t at = 0;
  do {  // stored blocks of at most 65535 bytes
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    zlib.push_back(at + n == raw.size() ? 1 : 0);  // BFINAL, BTYPE = 00
    zlib.push_back(static_cast<std::uint8_t>(n));
    zlib.push_back(static_cast<std::uint8_t>(n >> 8));
    zlib.push_back(static_cast<std::uint8_t>(~n));
    zlib.push_back(static_cast<std::uint8_t>(~n >> 8));
    zlib.insert(zlib.end(), raw.begin() + static_cast<std::ptrdiff_t>(at),
                raw.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  } while (at < raw.size());
  std::uint32_t a = 1, b = 0;  // Adler-32 of the uncompressed data
  for (std::uint8_t byte : raw) {
    a = (a + byte) % 65521u;
    b = (b + a) % 65521u;
  }
  putBigEndian(zlib, b << 16 | a);

  Bytes png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Bytes header;
  putBigEndian(header, width);
  putBigEndian(header, height);
  const std::uint8_t colourType = channels == 1 ? 0 : channels == 3 ? 2 : 6;
  header.insert(header.end(), {8, colourType, 0, 0, 0});  // bit depth, colour type, deflate, filter, no interlace
  putChunk(png, "IHDR", header);
  putChunk(png, "IDAT", zlib);
  putChunk(png, "IEND", {});
  return png;
}

class TextureFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const Bytes& bytes) {
    return temp_.write(name, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())).string();
  }
  orbit::testing::TempDir temp_{"orbit-texture-test"};
  const fs::path& dir_ = temp_.path();
};

// 3 x 2 RGBA, top row red, green, blue; bottom row white, black, half-transparent grey.
const Bytes kPixels{255, 0,   0,   255, 0, 255, 0, 255, 0,   0,   255, 255,
                    255, 255, 255, 255, 0, 0,   0, 255, 128, 128, 128, 64};

TEST_F(TextureFiles, PngDecodesToItsPixelsWithRowZeroAtTheTop) {
  const Texture t = loadTexture(write("rgba.png", makePng(3, 2, 4, kPixels)));
  EXPECT_EQ(t.width, 3u);
  EXPECT_EQ(t.height, 2u);
  EXPECT_EQ(t.rgba, kPixels);
}

TEST_F(TextureFiles, GreyAndRgbGainOpaqueAlpha) {
  const Texture rgb = loadTexture(write("rgb.png", makePng(2, 1, 3, {10, 20, 30, 40, 50, 60})));
  EXPECT_EQ(rgb.rgba, (Bytes{10, 20, 30, 255, 40, 50, 60, 255}));
  const Texture grey = loadTexture(write("grey.png", makePng(1, 2, 1, {7, 200})));
  EXPECT_EQ(grey.rgba, (Bytes{7, 7, 7, 255, 200, 200, 200, 255}));
}

TEST_F(TextureFiles, LargeImagesSpanSeveralDeflateBlocks) {
  // 200 x 120 RGBA: 96,120 bytes of scanlines, two stored blocks.
  Bytes pixels;
  for (std::uint32_t y = 0; y < 120; ++y)
    for (std::uint32_t x = 0; x < 200; ++x)
      pixels.insert(pixels.end(), {static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y),
                                   static_cast<std::uint8_t>(x ^ y), 255});
  const Texture t = loadTexture(write("big.png", makePng(200, 120, 4, pixels)));
  ASSERT_EQ(t.width, 200u);
  ASSERT_EQ(t.height, 120u);
  EXPECT_EQ(t.rgba, pixels);
}

TEST_F(TextureFiles, SamplingTakesVZeroAtTheBottomAndRepeats) {
  const Texture t = loadTexture(write("rgba.png", makePng(3, 2, 4, kPixels)));
  using Texel = std::array<std::uint8_t, 4>;
  const Texel red{255, 0, 0, 255}, blue{0, 0, 255, 255}, white{255, 255, 255, 255}, grey{128, 128, 128, 64};
  EXPECT_EQ(sampleNearest(t, {0.1f, 0.9f}), red);    // top left of the picture
  EXPECT_EQ(sampleNearest(t, {0.9f, 0.9f}), blue);   // top right
  EXPECT_EQ(sampleNearest(t, {0.1f, 0.1f}), white);  // bottom left
  EXPECT_EQ(sampleNearest(t, {0.9f, 0.1f}), grey);   // bottom right
  // Pixel centres: column i, row j (from the top) at u = (i + 0.5) / 3, v = 1 - (j + 0.5) / 2.
  for (std::uint32_t j = 0; j < 2; ++j)
    for (std::uint32_t i = 0; i < 3; ++i) {
      const Texel texel =
          sampleNearest(t, {(static_cast<float>(i) + 0.5f) / 3.0f, 1.0f - (static_cast<float>(j) + 0.5f) / 2.0f});
      const std::size_t at = (j * 3 + i) * 4;
      EXPECT_EQ(texel, (Texel{kPixels[at], kPixels[at + 1], kPixels[at + 2], kPixels[at + 3]})) << i << ", " << j;
    }
  EXPECT_EQ(sampleNearest(t, {1.1f, 2.9f}), red);  // repeat addressing
  EXPECT_EQ(sampleNearest(t, {-0.1f, -0.9f}), grey);
  EXPECT_THROW(sampleNearest(Texture{}, {0.5f, 0.5f}), std::invalid_argument);
}

TEST_F(TextureFiles, BadFilesNameThemselvesAndTheReason) {
  Bytes truncated = makePng(3, 2, 4, kPixels);
  truncated.resize(40);  // the signature, IHDR and a piece of IDAT
  Bytes wrongSize = makePng(3, 2, 4, kPixels);
  wrongSize[23] = 200;  // IHDR's height (bytes 20..23) says 200 rows: the data runs out; CRC fixed below
  const std::uint32_t crc = crc32(Bytes(wrongSize.begin() + 12, wrongSize.begin() + 29), 0);
  for (int k = 0; k < 4; ++k)
    wrongSize[29 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
  const std::string text = "this is not an image\n";
  const std::vector<std::string> bad{(dir_ / "missing.png").string(),
                                     dir_.string(),
                                     write("empty.png", {}),
                                     write("text.png", Bytes(text.begin(), text.end())),
                                     write("truncated.png", truncated),
                                     write("wrong_size.png", wrongSize)};
  for (const std::string& path : bad) {
    try {
      loadTexture(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const orbit::InputError& e) {
      const std::string message = e.what();
      const std::string prefix = path + ": cannot read texture: ";
      EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
      EXPECT_GT(message.size(), prefix.size()) << "no reason given: " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  std::vector<std::string> warnings;
  EXPECT_FALSE(tryLoadTexture(bad.front(), warnings).has_value());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings.front().find(bad.front()), std::string::npos) << warnings.front();
  const std::optional<Texture> good = tryLoadTexture(write("ok.png", makePng(3, 2, 4, kPixels)), warnings);
  ASSERT_TRUE(good.has_value());
  EXPECT_EQ(good->rgba, kPixels);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(Texture, SharedSpotModelLoadsWithItsTexture) {
  const fs::path models = ORBIT_SHARED_MODELS;
  if (!fs::exists(models))
    GTEST_SKIP() << "no " << models << " (a fresh clone has no ../shared): Spot's texture not tested";
  const LoadedMesh loaded = loadObj((models / "spot_textured" / "spot.obj").string());
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Mesh& m = loaded.mesh;
  std::string texturePath;
  for (std::uint32_t material : m.triangleMaterial) {
    ASSERT_FALSE(m.materials[material].diffuseTexture.empty()) << "a face of Spot without its texture";
    texturePath = m.materials[material].diffuseTexture;
  }
  EXPECT_TRUE(fs::is_regular_file(texturePath)) << texturePath;
  EXPECT_TRUE(fs::equivalent(texturePath, models / "spot_textured" / "spot_texture.png")) << texturePath;
  const Texture t = loadTexture(texturePath);
  EXPECT_GE(t.width, 64u);
  EXPECT_GE(t.height, 64u);
  EXPECT_LE(t.width, 8192u);
  EXPECT_LE(t.height, 8192u);
  ASSERT_EQ(t.rgba.size(), std::size_t{t.width} * t.height * 4);
  // A picture, not a flat colour: the red channel takes many values.
  std::array<bool, 256> seen{};
  for (std::size_t i = 0; i < t.rgba.size(); i += 4) seen[t.rgba[i]] = true;
  EXPECT_GT(std::count(seen.begin(), seen.end(), true), 32);
  // uvs in [0, 1], but for the 4 of the file's 3,225 that overshoot a little (down to -0.052,
  // up to 1.0007): repeat addressing (texture.hpp) wraps those few.
  std::size_t outside = 0;
  for (const glm::vec2& uv : m.uvs) {
    ASSERT_GE(std::min(uv.x, uv.y), -0.1f);
    ASSERT_LE(std::max(uv.x, uv.y), 1.1f);
    if (std::min(uv.x, uv.y) < 0.0f || std::max(uv.x, uv.y) > 1.0f) ++outside;
  }
  EXPECT_LE(outside * 500, m.uvs.size()) << outside << " of " << m.uvs.size() << " uvs outside [0, 1]";
}

}  // namespace texture_test
