// PNG encoding and decoding (png.hpp). The tests do not trust libpng to judge itself: encoded
// files are taken apart here by the PNG specification (signature, chunk layout, CRC-32, IHDR
// fields, zlib stored blocks when written at level 0, the Sub filter), and the decoder is fed
// PNG files built here byte by byte from the same specification.

#include "image_testing.hpp"

using namespace orbit::testing::images;

namespace png_test {

// ---- the PNG format, from the specification (W3C PNG, 2nd edition; RFC 1950, RFC 1951) --------

/// CRC-32 as PNG defines it (polynomial 0xEDB88320, reflected, initial and final xor ~0).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t adler32(const Bytes& data) {
  std::uint32_t a = 1;
  std::uint32_t b = 0;
  for (std::uint8_t byte : data) {
    a = (a + byte) % 65521u;
    b = (b + a) % 65521u;
  }
  return (b << 16) | a;
}

void putBe32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | std::uint32_t{p[3]};
}

const Bytes kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

void putChunk(Bytes& png, const std::string& type, const Bytes& data) {
  putBe32(png, static_cast<std::uint32_t>(data.size()));
  const std::size_t typeAt = png.size();
  png.insert(png.end(), type.begin(), type.end());
  png.insert(png.end(), data.begin(), data.end());
  putBe32(png, crc32(png.data() + typeAt, png.size() - typeAt));
}

/// A zlib stream holding `raw` in stored (uncompressed) deflate blocks.
Bytes zlibStored(const Bytes& raw) {
  Bytes z = {0x78, 0x01};  // deflate, 32K window; 0x7801 is a multiple of 31
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(raw.size() - pos, 65535);
    const bool last = pos + n == raw.size();
    z.push_back(last ? 1 : 0);  // BFINAL, BTYPE = 00
    z.push_back(static_cast<std::uint8_t>(n & 0xFF));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n & 0xFF));
    z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xFF));
    z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
             raw.begin() + static_cast<std::ptrdiff_t>(pos + n));
    pos += n;
  } while (pos < raw.size());
  putBe32(z, adler32(raw));
  return z;
}

struct Chunk {
  std::string type;
  Bytes data;
};

/// A PNG file: IHDR, the given chunks (PLTE, tRNS...), one IDAT with `scanlines` (each row
/// already prefixed with its filter byte) in stored blocks, IEND.
Bytes makePng(std::uint32_t w, std::uint32_t h, int bitDepth, int colorType, const Bytes& scanlines,
              const std::vector<Chunk>& before = {}, int interlace = 0) {
  Bytes png = kSignature;
  Bytes ihdr;
  putBe32(ihdr, w);
  putBe32(ihdr, h);
  ihdr.push_back(static_cast<std::uint8_t>(bitDepth));
  ihdr.push_back(static_cast<std::uint8_t>(colorType));
  ihdr.push_back(0);  // compression: deflate
  ihdr.push_back(0);  // filter method 0
  ihdr.push_back(static_cast<std::uint8_t>(interlace));
  putChunk(png, "IHDR", ihdr);
  for (const Chunk& c : before) putChunk(png, c.type, c.data);
  putChunk(png, "IDAT", zlibStored(scanlines));
  putChunk(png, "IEND", {});
  return png;
}

/// Splits a PNG file into chunks, checking the signature, every length and every CRC.
std::vector<Chunk> parseChunks(const Bytes& png) {
  std::vector<Chunk> chunks;
  EXPECT_GE(png.size(), 8u);
  if (png.size() < 8) return chunks;
  EXPECT_TRUE(std::equal(kSignature.begin(), kSignature.end(), png.begin())) << "PNG signature";
  std::size_t pos = 8;
  while (pos < png.size()) {
    EXPECT_LE(pos + 12, png.size()) << "chunk header at " << pos << " runs past the end";
    if (pos + 12 > png.size()) break;
    const std::uint32_t length = be32(&png[pos]);
    EXPECT_LE(pos + 12 + length, png.size()) << "chunk at " << pos << " runs past the end";
    if (pos + 12 + length > png.size()) break;
    Chunk c{std::string(png.begin() + static_cast<std::ptrdiff_t>(pos + 4),
                        png.begin() + static_cast<std::ptrdiff_t>(pos + 8)),
            Bytes(png.begin() + static_cast<std::ptrdiff_t>(pos + 8),
                  png.begin() + static_cast<std::ptrdiff_t>(pos + 8 + length))};
    EXPECT_EQ(be32(&png[pos + 8 + length]), crc32(&png[pos + 4], 4 + length)) << "CRC of " << c.type;
    chunks.push_back(std::move(c));
    pos += 12 + length;
  }
  return chunks;
}

/// The data of a zlib stream made only of stored blocks (what zlib level 0 writes).
std::optional<Bytes> inflateStored(const Bytes& z) {
  if (z.size() < 6 || (z[0] & 0x0F) != 8 || ((z[0] << 8) | z[1]) % 31 != 0) return std::nullopt;
  Bytes raw;
  std::size_t pos = 2;
  for (bool last = false; !last;) {
    if (pos + 5 > z.size()) return std::nullopt;
    last = (z[pos] & 1) != 0;
    if (((z[pos] >> 1) & 3) != 0) return std::nullopt;  // not a stored block
    const std::size_t n = z[pos + 1] | (z[pos + 2] << 8);
    const std::size_t nn = z[pos + 3] | (z[pos + 4] << 8);
    if ((n ^ nn) != 0xFFFF || pos + 5 + n > z.size()) return std::nullopt;
    raw.insert(raw.end(), z.begin() + static_cast<std::ptrdiff_t>(pos + 5),
               z.begin() + static_cast<std::ptrdiff_t>(pos + 5 + n));
    pos += 5 + n;
  }
  if (pos + 4 != z.size() || be32(&z[pos]) != adler32(raw)) return std::nullopt;
  return raw;
}

/// Undoes PNG filter type 1 (Sub) on every row, checking the filter byte: Recon(x) = Filt(x) +
/// Recon(x - bpp), bytes to the left of the row counting as 0.
Bytes unfilterSub(const Bytes& scanlines, std::size_t rowBytes, std::size_t bpp, std::uint32_t height) {
  Bytes out;
  EXPECT_EQ(scanlines.size(), (rowBytes + 1) * height);
  if (scanlines.size() != (rowBytes + 1) * height) return out;
  for (std::uint32_t y = 0; y < height; ++y) {
    const std::uint8_t* row = &scanlines[y * (rowBytes + 1)];
    EXPECT_EQ(row[0], 1) << "filter type of row " << y;
    const std::size_t start = out.size();
    for (std::size_t i = 0; i < rowBytes; ++i) {
      const int left = i >= bpp ? out[start + i - bpp] : 0;
      out.push_back(static_cast<std::uint8_t>((row[1 + i] + left) & 0xFF));
    }
  }
  return out;
}

/// The image's pixels as PNG would store them: RGB or RGBA bytes, row by row.
Bytes samples(const Image& image, bool alpha) {
  Bytes out;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    out.insert(out.end(), image.rgba.begin() + static_cast<std::ptrdiff_t>(i),
               image.rgba.begin() + static_cast<std::ptrdiff_t>(i + (alpha ? 4 : 3)));
  return out;
}

/// Checks an encoded PNG against the specification and `image`.
void expectEncodesImage(const Bytes& png, const Image& image, bool alpha) {
  const std::vector<Chunk> chunks = parseChunks(png);
  ASSERT_GE(chunks.size(), 3u);
  ASSERT_EQ(chunks.front().type, "IHDR");
  const Bytes& ihdr = chunks.front().data;
  ASSERT_EQ(ihdr.size(), 13u);
  EXPECT_EQ(be32(&ihdr[0]), image.width);
  EXPECT_EQ(be32(&ihdr[4]), image.height);
  EXPECT_EQ(ihdr[8], 8) << "bit depth";
  EXPECT_EQ(ihdr[9], alpha ? 6 : 2) << "colour type";
  EXPECT_EQ(ihdr[10], 0) << "compression method";
  EXPECT_EQ(ihdr[11], 0) << "filter method";
  EXPECT_EQ(ihdr[12], 0) << "interlace method";
  EXPECT_EQ(chunks.back().type, "IEND");
  EXPECT_TRUE(chunks.back().data.empty());
  Bytes idat;
  bool sawSrgb = false;
  for (const Chunk& c : chunks) {
    if (c.type == "IDAT") idat.insert(idat.end(), c.data.begin(), c.data.end());
    if (c.type == "sRGB") sawSrgb = c.data.size() == 1;
  }
  EXPECT_TRUE(sawSrgb) << "an sRGB chunk says the colours are sRGB";
  const std::optional<Bytes> raw = inflateStored(idat);
  ASSERT_TRUE(raw.has_value()) << "IDAT is not a zlib stream of stored blocks";
  const std::size_t bpp = alpha ? 4 : 3;
  EXPECT_EQ(unfilterSub(*raw, image.width * bpp, bpp, image.height), samples(image, alpha));
}

// ---- encodePng -----------------------------------------------------------------------------------

TEST(PngEncode, RgbFileFollowsTheSpecification) {
  const Image image = randomImage(13, 7, 1);
  expectEncodesImage(encodePng(image, {.alpha = false, .zlibLevel = 0}), image, false);
}

TEST(PngEncode, RgbaFileFollowsTheSpecification) {
  const Image image = randomImage(9, 11, 2);
  expectEncodesImage(encodePng(image, {.alpha = true, .zlibLevel = 0}), image, true);
}

TEST(PngEncode, ImageLargerThanOneStoredBlock) {
  // 200 x 120 RGB rows are 601 bytes each: 72120 bytes need two stored blocks.
  const Image image = randomImage(200, 120, 3);
  expectEncodesImage(encodePng(image, {.alpha = false, .zlibLevel = 0}), image, false);
}

TEST(PngEncode, CompressesAFlatImage) {
  const Image flat = filled(256, 256, {10, 20, 30, 255});
  const Bytes stored = encodePng(flat, {.alpha = false, .zlibLevel = 0});
  const Bytes fast = encodePng(flat);
  EXPECT_GT(stored.size(), 256u * 256 * 3);
  EXPECT_LT(fast.size(), 256u * 256 * 3 / 50) << "zlib level 1 should squeeze a flat picture";
  EXPECT_EQ(decodePng(fast), flat);
}

TEST(PngEncode, RejectsImagesItCannotEncode) {
  EXPECT_NE(messageOf<orbit::InputError>([] { encodePng(Image(0, 5)); }).find("0x5"), std::string::npos);
  EXPECT_NE(messageOf<orbit::InputError>([] { encodePng(Image(2, 2), {.alpha = false, .zlibLevel = 10}); }).find("10"),
            std::string::npos);
  EXPECT_NE(messageOf<orbit::InputError>([] { encodePng(Image(2, 2), {.alpha = false, .zlibLevel = -1}); }).find("-1"),
            std::string::npos);
  Image wrong(4, 4);
  wrong.rgba.resize(10);
  EXPECT_NE(messageOf<std::invalid_argument>([&] { encodePng(wrong); }).find("10 bytes"), std::string::npos);
}

// ---- round trips -----------------------------------------------------------------------------------

TEST(PngRoundTrip, RgbaKeepsEveryByte) {
  const Image image = randomImage(37, 23, 4);
  for (int level = 0; level <= 9; ++level)
    EXPECT_EQ(decodePng(encodePng(image, {.alpha = true, .zlibLevel = level})), image) << "zlib level " << level;
}

TEST(PngRoundTrip, RgbDropsAlphaAndReadsItBackAs255) {
  const Image image = randomImage(41, 17, 5);
  ASSERT_NE(image, opaque(image)) << "the random image should have some transparency to drop";
  const Image back = decodePng(encodePng(image, {.alpha = false, .zlibLevel = 1}));
  EXPECT_EQ(back, opaque(image));
}

TEST(PngRoundTrip, OnePixelAndOneRow) {
  for (const Image& image : {randomImage(1, 1, 6), randomImage(300, 1, 7), randomImage(1, 300, 8)})
    EXPECT_EQ(decodePng(encodePng(image, {.alpha = true, .zlibLevel = 1})), image)
        << image.width << "x" << image.height;
}

TEST(PngRoundTrip, ThroughAFile) {
  TempDir dir;
  const Image image = randomImage(64, 48, 9);
  writePngFile(dir.file("a.png"), image, {.alpha = true, .zlibLevel = 1});
  EXPECT_EQ(readPng(dir.file("a.png")), image);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"a.png"});
}

// ---- decodePng on files built by hand --------------------------------------------------------------

TEST(PngDecode, Grey8WithFiltersNoneAndUp) {
  // 3x2 grey: row 0 unfiltered 10 20 30; row 1 filter Up with deltas 5, 250, 0 -> 15, 14 (270 mod
  // 256), 30.
  const Bytes png = makePng(3, 2, 8, 0, {0, 10, 20, 30, 2, 5, 250, 0});
  const Image image = decodePng(png);
  ASSERT_EQ(image.width, 3u);
  ASSERT_EQ(image.height, 2u);
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{10, 10, 10, 255}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{20, 20, 20, 255}));
  EXPECT_EQ(pixelOf(image, 2, 0), (std::array<int, 4>{30, 30, 30, 255}));
  EXPECT_EQ(pixelOf(image, 0, 1), (std::array<int, 4>{15, 15, 15, 255}));
  EXPECT_EQ(pixelOf(image, 1, 1), (std::array<int, 4>{14, 14, 14, 255}));
  EXPECT_EQ(pixelOf(image, 2, 1), (std::array<int, 4>{30, 30, 30, 255}));
}

TEST(PngDecode, Grey2BitExpandsToFullRange) {
  // Grey at 2 bits: samples 0, 1, 2, 3 scale to 0, 85, 170, 255. One byte: 00 01 10 11.
  const Image image = decodePng(makePng(4, 1, 2, 0, {0, 0b00011011}));
  ASSERT_EQ(image.width, 4u);
  for (std::uint32_t x = 0; x < 4; ++x) {
    const int v = static_cast<int>(x) * 85;
    EXPECT_EQ(pixelOf(image, x, 0), (std::array<int, 4>{v, v, v, 255})) << "x = " << x;
  }
}

TEST(PngDecode, Grey16IsScaledWithRounding) {
  // 0x12FF = 4863: 4863 * 255 / 65535 = 18.92 -> 19 (the high byte alone would be 18).
  const Image image = decodePng(makePng(3, 1, 16, 0, {0, 0x12, 0xFF, 0xFF, 0xFF, 0x00, 0x00}));
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{19, 19, 19, 255}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{255, 255, 255, 255}));
  EXPECT_EQ(pixelOf(image, 2, 0), (std::array<int, 4>{0, 0, 0, 255}));
}

TEST(PngDecode, GreyWithAlpha) {
  const Image image = decodePng(makePng(2, 1, 8, 4, {0, 200, 7, 50, 255}));
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{200, 200, 200, 7}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{50, 50, 50, 255}));
}

TEST(PngDecode, GreyWithTransparentColourKey) {
  // tRNS for grey: one 16-bit sample value that is fully transparent.
  const Image image = decodePng(makePng(2, 1, 8, 0, {0, 40, 41}, {{"tRNS", {0, 40}}}));
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{40, 40, 40, 0}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{41, 41, 41, 255}));
}

TEST(PngDecode, PaletteWithTransparency) {
  // 2x1, 8-bit indices 1, 0. Entry 0 is red with alpha 128 (tRNS), entry 1 blue, opaque (tRNS
  // shorter than the palette).
  const Bytes png = makePng(2, 1, 8, 3, {0, 1, 0}, {{"PLTE", {255, 0, 0, 0, 0, 255}}, {"tRNS", {128}}});
  const Image image = decodePng(png);
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{255, 0, 0, 128}));
}

TEST(PngDecode, Palette1Bit) {
  // 3x1 at 1 bit per index: bits 1 0 1, padded.
  const Bytes png = makePng(3, 1, 1, 3, {0, 0b10100000}, {{"PLTE", {1, 2, 3, 200, 201, 202}}});
  const Image image = decodePng(png);
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{200, 201, 202, 255}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{1, 2, 3, 255}));
  EXPECT_EQ(pixelOf(image, 2, 0), (std::array<int, 4>{200, 201, 202, 255}));
}

TEST(PngDecode, Rgb8) {
  const Image image = decodePng(makePng(2, 1, 8, 2, {0, 1, 2, 3, 250, 251, 252}));
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{1, 2, 3, 255}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{250, 251, 252, 255}));
}

TEST(PngDecode, Rgba16) {
  // One pixel: R 0xFFFF, G 0x8080 (= 128 * 257, exactly 128), B 0x0000, A 0x12FF (-> 19).
  const Image image = decodePng(makePng(1, 1, 16, 6, {0, 0xFF, 0xFF, 0x80, 0x80, 0x00, 0x00, 0x12, 0xFF}));
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{255, 128, 0, 19}));
}

TEST(PngDecode, Adam7Interlaced) {
  // 2x2 interlaced RGB: pass 1 holds (0,0), pass 6 holds (1,0), pass 7 holds row 1; passes 2 to
  // 5 are empty for so small an image.
  const Bytes scanlines = {0, 1, 1, 1, 0, 2, 2, 2, 0, 3, 3, 3, 4, 4, 4};
  const Image image = decodePng(makePng(2, 2, 8, 2, scanlines, {}, 1));
  EXPECT_EQ(pixelOf(image, 0, 0), (std::array<int, 4>{1, 1, 1, 255}));
  EXPECT_EQ(pixelOf(image, 1, 0), (std::array<int, 4>{2, 2, 2, 255}));
  EXPECT_EQ(pixelOf(image, 0, 1), (std::array<int, 4>{3, 3, 3, 255}));
  EXPECT_EQ(pixelOf(image, 1, 1), (std::array<int, 4>{4, 4, 4, 255}));
}

TEST(PngDecode, HandMadeFileIsReadThroughReadPng) {
  TempDir dir;
  writeBytes(dir.file("grey.png"), makePng(1, 1, 8, 0, {0, 77}));
  EXPECT_EQ(pixelOf(readPng(dir.file("grey.png")), 0, 0), (std::array<int, 4>{77, 77, 77, 255}));
}

// ---- bad input ---------------------------------------------------------------------------------------

TEST(PngDecode, GarbageIsNotAPngFile) {
  TempDir dir;
  const std::string path = dir.file("garbage.png");
  writeBytes(path, bytesOf("this is a text file pretending to be a picture"));
  EXPECT_EQ(messageOf<orbit::InputError>([&] { readPng(path); }), path + ": not a PNG file");
  writeBytes(path, {});
  EXPECT_EQ(messageOf<orbit::InputError>([&] { readPng(path); }), path + ": empty, not a PNG file");
  EXPECT_EQ(messageOf<orbit::InputError>([] { decodePng(bytesOf("GIF89a......"), "in.gif"); }),
            "in.gif: not a PNG file");
}

TEST(PngDecode, TruncatedFilesAreRejectedNamingTheFile) {
  TempDir dir;
  const std::string path = dir.file("cut.png");
  const Bytes whole = encodePng(randomImage(20, 20, 10), {.alpha = true, .zlibLevel = 1});
  // Inside the signature, right after it, inside IHDR, inside IDAT, and missing the last byte.
  for (std::size_t keep : {std::size_t{4}, std::size_t{8}, std::size_t{20}, whole.size() / 2, whole.size() - 1}) {
    writeBytes(path, Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep)));
    const std::string message = messageOf<orbit::InputError>([&] { readPng(path); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "kept " << keep << " bytes: " << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << "kept " << keep << " bytes: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(PngDecode, DamagedDataIsRejectedNamingTheFile) {
  Bytes png = encodePng(randomImage(8, 8, 11), {.alpha = false, .zlibLevel = 0});
  png[png.size() - 40] ^= 0x55;  // inside IDAT: its CRC no longer matches
  const std::string message = messageOf<orbit::InputError>([&] { decodePng(png, "damaged.png"); });
  EXPECT_EQ(message.rfind("damaged.png: bad PNG data: ", 0), 0u) << message;

  // A header that is not a valid PNG header (bit depth 7).
  const std::string header = messageOf<orbit::InputError>([] { decodePng(makePng(1, 1, 7, 0, {0, 0}), "x.png"); });
  EXPECT_EQ(header.rfind("x.png: bad PNG data: ", 0), 0u) << header;
}

TEST(PngDecode, MissingFileAndDirectory) {
  TempDir dir;
  const std::string missing = dir.file("nothing.png");
  EXPECT_EQ(messageOf<orbit::InputError>([&] { readPng(missing); }), missing + ": PNG file does not exist");
  EXPECT_EQ(messageOf<orbit::InputError>([&] { readPng(dir.path().string()); }),
            dir.path().string() + ": is a directory, not a PNG file");
}

}  // namespace png_test
