#include "image/exr.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "base/error.hpp"
#include "image/file_bytes.hpp"

namespace orbit::image {
namespace {

// Decoded files above this many pixels are refused before their pixels are allocated (as PNG's).
constexpr std::uint64_t kMaxDecodedPixels = std::uint64_t{1} << 28;

class MemoryOutput : public Imf::OStream {
 public:
  /// `expected`: about the size it will hold (one allocation, no copies as it grows).
  explicit MemoryOutput(std::size_t expected) : Imf::OStream("memory") { bytes_.reserve(expected); }
  void write(const char c[], int n) override {
    const std::size_t end = position_ + static_cast<std::size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, static_cast<std::size_t>(n));
    position_ = end;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t pos) override { position_ = static_cast<std::size_t>(pos); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t position_ = 0;
};

class MemoryInput : public Imf::IStream {
 public:
  MemoryInput(std::span<const std::uint8_t> bytes, const std::string& name)
      : Imf::IStream(name.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || static_cast<std::size_t>(n) > bytes_.size() - position_)
      throw std::runtime_error("truncated EXR data");
    std::memcpy(c, bytes_.data() + position_, static_cast<std::size_t>(n));
    position_ += static_cast<std::size_t>(n);
    return position_ < bytes_.size();
  }
  std::uint64_t tellg() override { return position_; }
  void seekg(std::uint64_t pos) override {
    position_ = static_cast<std::size_t>(std::min<std::uint64_t>(pos, bytes_.size()));
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t position_ = 0;
};

/// A frame buffer slice for `values`, laid out as `stride` floats a pixel, rows of `width`.
Imf::Slice floatSlice(const float* values, std::size_t stride, std::size_t width) {
  return Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(values)), sizeof(float) * stride,
                    sizeof(float) * stride * width);
}

}  // namespace

const ExrChannel* ExrImage::channel(const std::string& name) const {
  for (const ExrChannel& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

ExrCompression parseExrCompression(const std::string& text, const std::string& option) {
  if (text == "none") return ExrCompression::None;
  if (text == "rle") return ExrCompression::Rle;
  if (text == "zip") return ExrCompression::Zip;
  throw InputError(option + " '" + text + "': expected none, rle or zip");
}

std::vector<std::uint8_t> encodeExr(std::uint32_t width, std::uint32_t height, std::span<const ExrChannelView> channels,
                                    ExrCompression compression) {
  if (width == 0 || height == 0)
    throw InputError("cannot encode an EXR of " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
  if (channels.empty()) throw std::invalid_argument("encodeExr: no channels");
  Imf::Header header(static_cast<int>(width), static_cast<int>(height));
  header.compression() = compression == ExrCompression::None  ? Imf::NO_COMPRESSION
                         : compression == ExrCompression::Rle ? Imf::RLE_COMPRESSION
                                                              : Imf::ZIP_COMPRESSION;
  header.zipCompressionLevel() = 1;
  Imf::FrameBuffer frame;
  for (const ExrChannelView& c : channels) {
    if (c.values == nullptr || c.stride == 0) throw std::invalid_argument("encodeExr: channel " + c.name + " is empty");
    header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
    frame.insert(c.name, floatSlice(c.values, c.stride, width));
  }
  // Raw floats, the line offsets and a header: what an uncompressed file holds, at most.
  MemoryOutput out(std::size_t(width) * height * sizeof(float) * channels.size() + std::size_t(height) * 8 + 4096);
  try {
    Imf::OutputFile file(out, header);
    file.setFrameBuffer(frame);
    file.writePixels(static_cast<int>(height));
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot encode EXR: ") + e.what());
  }
  return out.take();
}

ExrImage decodeExr(std::span<const std::uint8_t> bytes, const std::string& name) {
  MemoryInput in(bytes, name);
  try {
    Imf::InputFile file(in);
    const Imath::Box2i window = file.header().dataWindow();
    const std::int64_t w = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t h = std::int64_t{window.max.y} - window.min.y + 1;
    if (w <= 0 || h <= 0 || std::uint64_t(w) * std::uint64_t(h) > kMaxDecodedPixels)
      throw InputError(name + ": EXR data window of " + std::to_string(w) + "x" + std::to_string(h) +
                       " pixels is empty or too large");
    ExrImage image;
    image.width = static_cast<std::uint32_t>(w);
    image.height = static_cast<std::uint32_t>(h);
    Imf::FrameBuffer frame;
    const std::size_t stride = sizeof(float) * image.width;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      image.channels.push_back({it.name(), std::vector<float>(std::size_t(w) * std::size_t(h))});
    for (ExrChannel& c : image.channels) {
      // The slice's base is where pixel (0, 0) of the file's coordinates would be.
      char* base = reinterpret_cast<char*>(c.values.data()) -
                   std::ptrdiff_t(window.min.x) * std::ptrdiff_t(sizeof(float)) -
                   std::ptrdiff_t(window.min.y) * std::ptrdiff_t(stride);
      frame.insert(c.name, Imf::Slice(Imf::FLOAT, base, sizeof(float), stride));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    std::string reason = e.what();
    reason = reason.substr(0, reason.find('\n'));
    throw InputError(name + ": bad EXR data: " + reason);
  }
}

ExrImage readExr(const std::string& path) { return decodeExr(readFileBytes(path, "EXR file"), path); }

}  // namespace orbit::image
