#include "image/png.hpp"

#include <png.h>
#include <zlib.h>  // Z_RLE (libpng-dev brings zlib1g-dev)

#include <bit>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

#include "base/error.hpp"
#include "base/output_file.hpp"
#include "image/file_bytes.hpp"

// libpng reports errors by calling an error function that must not return. It is a C library,
// so the error function must not throw through its frames either: it longjmps back to a setjmp
// done in this file. Every function here that calls setjmp holds only trivially destructible
// locals (plain pointers and integers, nothing whose destructor a longjmp would skip) and returns
// a bool; the C++ objects (the image, the output vector, the RAII guard that destroys libpng's
// structs) live in the callers, which do not call setjmp.

namespace orbit::image {
namespace {

// Filter type applied to every row: Sub (1). On a rendered 1024x1024 RGB picture (shaded
// spheres on a flat background and a checkered floor) at zlib level 1 it was both faster and
// smaller than Up (10.4 ms, 177 kB against 10.7 ms, 185 kB), Average and Paeth, and as small
// as libpng's adaptive choice per row at less than half its time (25 ms). None is 15 % faster
// but 30 % larger.
constexpr int kRowFilter = PNG_FILTER_SUB;

// Decoded images above this many pixels (1 GiB of RGBA) are refused as input errors rather than
// attempted: a corrupt or hostile header must not make us allocate terabytes.
constexpr std::uint64_t kMaxDecodedPixels = std::uint64_t{1} << 28;

/// What the error and I/O callbacks share with the code that called libpng.
struct Context {
  // Writing.
  std::vector<std::uint8_t>* out = nullptr;
  // Reading.
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  bool truncated = false;
  // Either.
  bool outOfMemory = false;
  char message[256] = {};
};

Context& contextOf(png_structp png) { return *static_cast<Context*>(png_get_error_ptr(png)); }

[[noreturn]] void onError(png_structp png, png_const_charp message) {
  Context& ctx = contextOf(png);
  std::snprintf(ctx.message, sizeof ctx.message, "%s", message != nullptr ? message : "unknown error");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {
  // Warnings (a bad ancillary chunk, which libpng skips) are not worth a line on stderr.
}

void writeToVector(png_structp png, png_bytep bytes, png_size_t length) {
  Context& ctx = *static_cast<Context*>(png_get_io_ptr(png));
  try {
    ctx.out->insert(ctx.out->end(), bytes, bytes + length);
  } catch (const std::bad_alloc&) {
    ctx.outOfMemory = true;
  }
  if (ctx.outOfMemory) png_error(png, "out of memory");
}

void flushNothing(png_structp) {}

void readFromMemory(png_structp png, png_bytep bytes, png_size_t length) {
  Context& ctx = *static_cast<Context*>(png_get_io_ptr(png));
  if (length > ctx.size - ctx.pos) {
    ctx.truncated = true;
    png_error(png, "truncated");
  }
  std::memcpy(bytes, ctx.data + ctx.pos, length);
  ctx.pos += length;
}

/// Destroys libpng's structs when the calling C++ frame is left, by return or by exception.
struct WriteStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteStructs() { png_destroy_write_struct(&png, info != nullptr ? &info : nullptr); }
};
struct ReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStructs() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

// ---- setjmp frames: trivially destructible locals only -------------------------------------

/// What is written: 8-bit RGBA rows (written as RGBA or, with the 4th byte stripped, RGB), or
/// 16-bit grey rows of native-endian samples (no colour space: ids and scaled depths).
struct RowFormat {
  enum Kind { Rgba8, Gray16 } kind = Rgba8;
  bool alpha = false;       ///< Rgba8: keep the 4th byte
  bool runLengths = false;  ///< zlib's Z_RLE strategy
};

bool writeAll(png_structp png, png_infop info, const std::uint8_t* pixels, png_uint_32 width, png_uint_32 height,
              RowFormat format, int zlibLevel) {
  if (setjmp(png_jmpbuf(png))) return false;
  const bool gray = format.kind == RowFormat::Gray16;
  const int colorType = gray ? PNG_COLOR_TYPE_GRAY : format.alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB;
  png_set_IHDR(png, info, width, height, gray ? 16 : 8, colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!gray) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kRowFilter);
  png_set_compression_level(png, zlibLevel);
  if (format.runLengths) png_set_compression_strategy(png, Z_RLE);
  png_set_compression_buffer_size(png, 1 << 16);
  png_write_info(png, info);
  if (gray && std::endian::native == std::endian::little) png_set_swap(png);  // PNG is big-endian
  if (!gray && !format.alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);       // on writing: strips the 4th byte
  const std::size_t stride = std::size_t{width} * (gray ? 2 : 4);
  for (png_uint_32 y = 0; y < height; ++y) png_write_row(png, pixels + y * stride);
  png_write_end(png, nullptr);
  return true;
}

/// Reads the header and sets up the conversion to 8-bit RGBA.
bool readHeader(png_structp png, png_infop info, png_uint_32* width, png_uint_32* height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  const png_byte colorType = png_get_color_type(png, info);
  png_set_expand(png);  // palette to RGB, grey below 8 bits to 8 bits, tRNS to alpha
  png_set_scale_16(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);  // only where there is no alpha yet
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

/// Reads the header of what must be a 16-bit grey PNG (*ok false otherwise), samples native-endian.
bool readGray16Header(png_structp png, png_infop info, png_uint_32* width, png_uint_32* height, bool* ok) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  *ok = png_get_color_type(png, info) == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) == 16;
  if (std::endian::native == std::endian::little) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

bool readRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

[[noreturn]] void throwDecodeError(const std::string& name, const Context& ctx) {
  if (ctx.outOfMemory) throw std::bad_alloc();
  if (ctx.truncated)
    throw InputError(name + ": truncated PNG data (ends after " + std::to_string(ctx.size) + " bytes)");
  throw InputError(name + ": bad PNG data: " + ctx.message);
}

void checkEncodable(std::uint32_t width, std::uint32_t height, int zlibLevel) {
  if (width == 0 || height == 0)
    throw InputError("cannot encode a PNG of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels: PNG needs at least 1x1");
  if (width > PNG_UINT_31_MAX || height > PNG_UINT_31_MAX)
    throw InputError("cannot encode a PNG of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels: too large for PNG");
  if (zlibLevel < 0 || zlibLevel > 9)
    throw InputError("PNG zlib level " + std::to_string(zlibLevel) + " is outside 0..9");
}

std::vector<std::uint8_t> encodeRows(const std::uint8_t* pixels, std::uint32_t width, std::uint32_t height,
                                     RowFormat format, int zlibLevel, std::size_t rawBytes) {
  std::vector<std::uint8_t> out;
  // Uncompressed size plus a little: one reservation for typical outputs, none at level 0.
  out.reserve(rawBytes / 2 + 1024);
  Context ctx;
  ctx.out = &out;
  WriteStructs s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, onError, onWarning);
  if (s.png == nullptr) throw std::bad_alloc();
  s.info = png_create_info_struct(s.png);
  if (s.info == nullptr) throw std::bad_alloc();
  png_set_write_fn(s.png, &ctx, writeToVector, flushNothing);
  if (!writeAll(s.png, s.info, pixels, width, height, format, zlibLevel)) {
    if (ctx.outOfMemory) throw std::bad_alloc();
    throw std::runtime_error(std::string("cannot encode PNG: ") + ctx.message);
  }
  return out;
}

/// libpng's read structs for `bytes`, reporting to `ctx` (both the caller's: no setjmp here).
void openReader(ReadStructs& s, Context& ctx, std::span<const std::uint8_t> bytes) {
  ctx.data = bytes.data();
  ctx.size = bytes.size();
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, onError, onWarning);
  if (s.png == nullptr) throw std::bad_alloc();
  s.info = png_create_info_struct(s.png);
  if (s.info == nullptr) throw std::bad_alloc();
  png_set_read_fn(s.png, &ctx, readFromMemory);
}

void checkDecodable(const std::string& name, png_uint_32 width, png_uint_32 height) {
  if (std::uint64_t{width} * height > kMaxDecodedPixels)
    throw InputError(name + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels is too large (at most " + std::to_string(kMaxDecodedPixels) + " pixels)");
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, const PngOptions& options) {
  checkEncodable(image.width, image.height, options.zlibLevel);
  const std::size_t expected = std::size_t{image.width} * image.height * 4;
  if (image.rgba.size() != expected)
    throw std::invalid_argument("encodePng: image of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " pixels holds " + std::to_string(image.rgba.size()) +
                                " bytes, not " + std::to_string(expected));

  return encodeRows(image.rgba.data(), image.width, image.height, {RowFormat::Rgba8, options.alpha, options.runLengths},
                    options.zlibLevel, expected);
}

Image decodePng(std::span<const std::uint8_t> bytes, const std::string& name) {
  constexpr std::size_t kSignatureSize = 8;
  if (bytes.empty()) throw InputError(name + ": empty, not a PNG file");
  const std::size_t head = bytes.size() < kSignatureSize ? bytes.size() : kSignatureSize;
  if (png_sig_cmp(bytes.data(), 0, head) != 0) throw InputError(name + ": not a PNG file");
  if (bytes.size() < kSignatureSize)
    throw InputError(name + ": truncated PNG data (ends after " + std::to_string(bytes.size()) + " bytes)");

  Context ctx;
  ReadStructs s;
  openReader(s, ctx, bytes);

  png_uint_32 width = 0;
  png_uint_32 height = 0;
  if (!readHeader(s.png, s.info, &width, &height)) throwDecodeError(name, ctx);
  checkDecodable(name, width, height);
  if (png_get_rowbytes(s.png, s.info) != std::size_t{width} * 4)
    throw InputError(name + ": bad PNG data: unsupported pixel format");

  Image image(width, height);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.pixel(0, y);
  if (!readRows(s.png, s.info, rows.data())) throwDecodeError(name, ctx);
  return image;
}

Image readPng(const std::string& path) { return decodePng(readFileBytes(path, "PNG file"), path); }

std::vector<std::uint8_t> encodeGray16Png(std::uint32_t width, std::uint32_t height,
                                          std::span<const std::uint16_t> values, int zlibLevel) {
  checkEncodable(width, height, zlibLevel);
  if (values.size() != std::size_t{width} * height)
    throw std::invalid_argument("encodeGray16Png: " + std::to_string(values.size()) + " values for " +
                                std::to_string(width) + "x" + std::to_string(height) + " pixels");
  return encodeRows(reinterpret_cast<const std::uint8_t*>(values.data()), width, height,
                    {RowFormat::Gray16, false, true}, zlibLevel, values.size_bytes());
}

Gray16Image decodeGray16Png(std::span<const std::uint8_t> bytes, const std::string& name) {
  Context ctx;
  ReadStructs s;
  openReader(s, ctx, bytes);
  png_uint_32 width = 0, height = 0;
  bool gray16 = false;
  if (!readGray16Header(s.png, s.info, &width, &height, &gray16)) throwDecodeError(name, ctx);
  if (!gray16) throw InputError(name + ": not a 16-bit grey PNG");
  checkDecodable(name, width, height);
  Gray16Image image{width, height, std::vector<std::uint16_t>(std::size_t{width} * height)};
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y)
    rows[y] = reinterpret_cast<png_bytep>(image.values.data() + std::size_t{y} * width);
  if (!readRows(s.png, s.info, rows.data())) throwDecodeError(name, ctx);
  return image;
}

Gray16Image readGray16Png(const std::string& path) { return decodeGray16Png(readFileBytes(path, "PNG file"), path); }

void writePngFile(const std::string& path, const Image& image, const PngOptions& options) {
  base::writeOutput(path, encodePng(image, options));
}

}  // namespace orbit::image
