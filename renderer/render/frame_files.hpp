#pragma once
// The one table of a frame's files: the colour PNG, and beside it, named after it, the surface
// outputs (surface_outputs.hpp). Writing, a resumed run's whole-file check and the clean-up of a
// killed run's temporary files all read their names and encodings from here.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace orbit::render {

enum class FrameFile { Color, DepthExr, DepthPng, NormalExr, NormalPng, MaskPng };

/// How a frame file is encoded: what a reader checks it against.
enum class FrameEncoding { Rgba8Png, Gray16Png, FloatExr };

struct FrameFileKind {
  FrameFile file;
  std::string_view suffix;  ///< after the colour frame's stem: "frame_0000" + ".depth.exr"
  FrameEncoding encoding;
};

/// Every kind, in the order a frame's files are written.
inline constexpr std::array<FrameFileKind, 6> kFrameFiles{{
    {FrameFile::Color, ".png", FrameEncoding::Rgba8Png},
    {FrameFile::DepthExr, ".depth.exr", FrameEncoding::FloatExr},
    {FrameFile::DepthPng, ".depth.png", FrameEncoding::Gray16Png},
    {FrameFile::NormalExr, ".normal.exr", FrameEncoding::FloatExr},
    {FrameFile::NormalPng, ".normal.png", FrameEncoding::Rgba8Png},
    {FrameFile::MaskPng, ".mask.png", FrameEncoding::Gray16Png},
}};

/// The row of `file`.
constexpr const FrameFileKind& frameFileKind(FrameFile file) { return kFrameFiles[static_cast<std::size_t>(file)]; }

/// The kind of a file named `name` (".mask.png" before ".png": the longest suffix that fits), or
/// nothing when no suffix fits.
std::optional<FrameFileKind> frameFileOf(std::string_view name);

/// "frame_0000.png" and ".objects.json" into "frame_0000.objects.json": a file beside the colour
/// frame, in its folder, named after it.
std::string siblingPath(const std::string& colorPath, std::string_view suffix);

/// siblingPath with the suffix of `file`: "frame_0000.png" and DepthExr give "frame_0000.depth.exr".
std::string framePath(const std::string& colorPath, FrameFile file);

}  // namespace orbit::render
