#pragma once
// 32-bit float OpenEXR files (Debian's libopenexr-dev), in memory: one part, scanlines, the
// channels named by the caller (depth maps: "Z"; normal maps: "X", "Y", "Z"), rows top first
// (EXR's increasing-y line order), with one of OpenEXR's lossless compressions: RLE (the
// default: fast, about half the raw size of smooth maps), ZIP (zlib level 1, 16 rows a block:
// smallest, slowest) or none. Sizes and times of each: bench/surface_notes.md.
//
// Errors: bad or truncated EXR data is an orbit::InputError whose one-line message starts with
// the name of the file; a file past the pixel limit is refused before its pixels are allocated.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace orbit::image {

struct ExrChannel {
  std::string name;
  std::vector<float> values;  ///< width * height, rows top first
};

struct ExrImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<ExrChannel> channels;  ///< in the file's (alphabetical) order

  /// The channel called `name`, or nullptr.
  const ExrChannel* channel(const std::string& name) const;
};

/// A channel to write: `values` holds width * height floats, `stride` apart (1 for a map of its
/// own, 3 for one of the components of interleaved normals).
struct ExrChannelView {
  std::string name;
  const float* values = nullptr;
  std::size_t stride = 1;
};

enum class ExrCompression { None, Rle, Zip };

/// "none", "rle" or "zip"; throws InputError naming `option` otherwise.
ExrCompression parseExrCompression(const std::string& text, const std::string& option);

/// Encodes the channels as an EXR file held in memory. Throws InputError for a 0-sized image,
/// std::invalid_argument for no channels or a null one.
std::vector<std::uint8_t> encodeExr(std::uint32_t width, std::uint32_t height, std::span<const ExrChannelView> channels,
                                    ExrCompression compression = ExrCompression::Rle);

/// Decodes EXR data (float, half or uint channels, all returned as float). `name` is what error
/// messages call the data. Throws InputError.
ExrImage decodeExr(std::span<const std::uint8_t> bytes, const std::string& name = "EXR data");

/// Reads and decodes the EXR file at `path`. Throws InputError naming the path.
ExrImage readExr(const std::string& path);

}  // namespace orbit::image
