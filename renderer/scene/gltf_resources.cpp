#include <cctype>
#include <filesystem>
#include <system_error>

#include "scene/gltf_accessors.hpp"
#include "scene/gltf_reading.hpp"

namespace orbit::scene {
namespace {

/// A relative URI's path: %XX escapes decoded (RFC 3986), as glTF's URIs are written.
std::string decodeUri(const std::string& uri, const std::string& file, const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out += uri[i];
      continue;
    }
    const auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
    if (i + 2 >= uri.size() || !hex(uri[i + 1]) || !hex(uri[i + 2]))
      failAt(file, path + ".uri", "a % not followed by two hexadecimal digits");
    out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  if (out.find('\0') != std::string::npos) failAt(file, path + ".uri", "a NUL byte in the path");
  return out;
}

}  // namespace

// A minifying filter with a mipmap mode is its base filter (textures have no mipmaps here).
TextureSampling textureSampling(const tinygltf::Model& model, int sampler, const std::string& file) {
  TextureSampling out;
  if (sampler < 0) return out;
  const std::string path = "samplers[" + std::to_string(sampler) + "]";
  if (std::size_t(sampler) >= model.samplers.size()) failAt(file, path, "does not exist");
  const tinygltf::Sampler& s = model.samplers[std::size_t(sampler)];
  using Filter = TextureSampling::Filter;
  using Wrap = TextureSampling::Wrap;
  const auto filter = [&](int f, const char* key, bool minifying) {
    switch (f) {
      case -1:
      case TINYGLTF_TEXTURE_FILTER_LINEAR:
        return Filter::Linear;
      case TINYGLTF_TEXTURE_FILTER_NEAREST:
        return Filter::Nearest;
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        if (minifying) return Filter::Nearest;
        break;
      case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
        if (minifying) return Filter::Linear;
        break;
    }
    failAt(file, path + "." + key, std::to_string(f) + " is not a filter the specification allows here");
  };
  const auto wrap = [&](int w, const char* key) {
    switch (w) {
      case TINYGLTF_TEXTURE_WRAP_REPEAT:
        return Wrap::Repeat;
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return Wrap::ClampToEdge;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return Wrap::MirroredRepeat;
    }
    failAt(file, path + "." + key, std::to_string(w) + " is not a wrap mode (33071, 33648 or 10497)");
  };
  out.magnify = filter(s.magFilter, "magFilter", false);
  out.minify = filter(s.minFilter, "minFilter", true);
  out.wrapU = wrap(s.wrapS, "wrapS");
  out.wrapV = wrap(s.wrapT, "wrapT");
  return out;
}

std::string imageTexture(const tinygltf::Model& model, int image, const std::string& file, const std::string& folder,
                         std::map<std::string, Texture>& textures) {
  const tinygltf::Image& source = model.images[std::size_t(image)];
  const std::string imagePath = "images[" + std::to_string(image) + "]";
  if (!source.uri.empty() && source.uri.rfind("data:", 0) != 0) {
    const std::string path = (std::filesystem::path(folder) / decodeUri(source.uri, file, imagePath)).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      failAt(file, imagePath + ".uri", "cannot read " + path + ": no such file");
    return path;
  }
  // Embedded (a data URI or a buffer view): decoded now, from the bytes tinygltf kept.
  const std::span<const unsigned char> bytes =
      source.bufferView >= 0 ? bufferViewBytes(model, source.bufferView, file, imagePath + ".bufferView")
                             : std::span<const unsigned char>(source.image);
  std::string name = file + "#" + imagePath;
  if (!textures.count(name)) textures.emplace(name, decodeTexture(bytes.data(), bytes.size(), file + ": " + imagePath));
  return name;
}

}  // namespace orbit::scene
