#pragma once
// Images for materials (Material::diffuseTexture), decoded by stb_image (Debian's libstb):
// PNG, JPEG, BMP, TGA, GIF (first frame), PSD, PIC, PNM; always 8 bits and 4 channels.
//
// Conventions (binding for the renderer):
//   - Texture::rgba holds rows top to bottom as the image file stores them: row 0 is the top
//     of the picture, 4 bytes a pixel (r, g, b, a), width * 4 bytes a row, no padding. Upload
//     it unchanged; do not flip it at load time.
//   - Colours are sRGB-encoded (as a picture viewer shows them): sample through an sRGB format
//     (VK_FORMAT_R8G8B8A8_SRGB) so that lighting happens in linear space. Alpha is linear.
//   - Mesh::uvs keep the OBJ convention, v = 0 at the BOTTOM of the image and v = 1 at the top
//     (the built-in meshes follow it too). The one flip happens where the renderer samples:
//     the texture coordinate is (s, t) = (u, 1 - v), with t = 0 at row 0 (Vulkan's and the
//     image file's top). sampleNearest() below is that rule, as the CPU reference. Addressing
//     repeats (OBJ's default), as VK_SAMPLER_ADDRESS_MODE_REPEAT.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace orbit::scene {

struct Texture {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes; row 0 = top of the image file, sRGB
};

/// Decodes the image at `path` to 8-bit RGBA (grey and RGB images get alpha 255; 16-bit ones
/// are reduced to 8 bits). Throws InputError "<path>: cannot read texture: <reason>" when the
/// file is missing, a directory, unreadable, of an unknown format or corrupt.
Texture loadTexture(const std::string& path);

/// Decodes an image held in memory (a glTF file's embedded image); `name` names it in messages.
/// Refuses, before decoding, an image past 16384 pixels a side. Throws InputError
/// "<name>: cannot read texture: <reason>".
Texture decodeTexture(const std::uint8_t* bytes, std::size_t size, const std::string& name);

/// As loadTexture(), for a material whose texture is optional: on failure appends that
/// one-line message to `warnings` and returns nothing, and the material is drawn with its
/// diffuse colour alone (the same policy as the OBJ loader's for a texture file that is missing).
std::optional<Texture> tryLoadTexture(const std::string& path, std::vector<std::string>& warnings);

/// The texel that nearest-neighbour sampling at `uv` (OBJ convention, see above) returns, with
/// repeat addressing: column floor(u * width), row floor((1 - v) * height), both wrapped. Throws
/// std::invalid_argument on an empty texture.
std::array<std::uint8_t, 4> sampleNearest(const Texture& texture, glm::vec2 uv);

}  // namespace orbit::scene
