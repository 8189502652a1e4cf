#pragma once
// PNG encoding and decoding through libpng, in memory. Follows image.hpp: 8-bit RGBA, row 0 is
// the top of the picture (PNG stores rows top first, so no flip), colour values sRGB-encoded.
// Written files carry an sRGB chunk. Reading accepts every PNG colour type and bit depth
// (grey, grey + alpha, palette, RGB, RGBA; 1 to 16 bits; interlaced or not) and converts it to
// 8-bit RGBA: 16-bit samples are scaled with rounding (v * 255 / 65535), a palette or tRNS chunk
// gives alpha, and alpha is 255 where the file has none. Gamma chunks are ignored: the samples
// are taken to be sRGB already.
//
// Errors: bad or truncated PNG data is an orbit::InputError whose one-line message starts with
// the name of the file ("<path>: not a PNG file"); an image that cannot be encoded (empty, or a
// pixel buffer of the wrong size) is an InputError or std::invalid_argument; running out of
// memory is std::bad_alloc; a file that cannot be written is a std::runtime_error.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace orbit::image {

struct PngOptions {
  /// true: 8-bit RGBA (colour type 6). false: 8-bit RGB (colour type 2), alpha dropped.
  bool alpha = false;
  /// zlib level, 0 (stored, no compression) to 9 (smallest, slowest). 1 is the fast default;
  /// level 6 makes rendered pictures about a third smaller at several times the time
  /// (bench/surface_notes.md).
  int zlibLevel = 1;
  /// zlib's run-length strategy (Z_RLE) instead of its default: for maps of flat regions and
  /// smooth gradients (the normal PNG) both faster and smaller; for rendered pictures no
  /// faster. 16-bit grey PNGs always use it.
  bool runLengths = false;
};

/// Encodes `image` as a PNG file held in memory: non-interlaced, 8 bits per sample, every row
/// with filter type 1 (Sub). Throws InputError for a 0-sized image or a zlibLevel outside 0..9,
/// std::invalid_argument when image.rgba does not hold width * height * 4 bytes.
std::vector<std::uint8_t> encodePng(const Image& image, const PngOptions& options = {});

/// Decodes PNG data. `name` is what error messages call the data (normally its file name).
/// Throws InputError ("<name>: not a PNG file", "<name>: truncated PNG data", "<name>: bad PNG
/// data: <libpng's reason>", "<name>: image of WxH pixels is too large").
Image decodePng(std::span<const std::uint8_t> bytes, const std::string& name = "PNG data");

/// Reads and decodes the PNG file at `path`. Throws InputError naming the path when it is
/// missing, a directory, unreadable or not a valid PNG file.
Image readPng(const std::string& path);

/// A 16-bit grey image (object ids, scaled depths): samples are plain numbers, no colour space.
struct Gray16Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint16_t> values;  ///< width * height, rows top first
};

/// Encodes 16-bit grey samples (colour type 0, bit depth 16, no sRGB chunk). Throws as
/// encodePng does; std::invalid_argument when `values` does not hold width * height samples.
std::vector<std::uint8_t> encodeGray16Png(std::uint32_t width, std::uint32_t height,
                                          std::span<const std::uint16_t> values, int zlibLevel = 1);
/// Decodes a 16-bit grey PNG with its samples as they are; any other PNG is an InputError
/// ("<name>: not a 16-bit grey PNG"), as is bad data.
Gray16Image decodeGray16Png(std::span<const std::uint8_t> bytes, const std::string& name = "PNG data");
Gray16Image readGray16Png(const std::string& path);

/// Encodes `image` and writes it to `path` with base::writeOutput (base/output_file.hpp): "-" is
/// standard output; otherwise an existing file is replaced only once the new one is complete.
void writePngFile(const std::string& path, const Image& image, const PngOptions& options = {});

}  // namespace orbit::image
