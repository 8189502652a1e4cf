#pragma once
// The output options of the rendering commands, as typed, into render/'s typed options:
// --outputs with --depth, --normals, --depth-png-scale and --exr-compression
// (render/surface_outputs.hpp), --poses (render/pose_files.hpp) and --frames-range
// (render/sequence_plan.hpp). Every message names the flag and quotes what was typed.

#include <optional>
#include <string>

#include "base/error.hpp"
#include "render/option_error.hpp"
#include "render/pose_files.hpp"
#include "render/sequence_plan.hpp"
#include "render/surface_outputs.hpp"

namespace orbit::cli {

/// An option as typed, or nothing when it was not given.
using Choice = std::optional<std::string>;

/// The outputs beside the colour picture, as typed.
struct SurfaceArgs {
  std::string outputs = "color";
  Choice depth, normals, depthPngScale, exrCompression;  ///< empty when not given
};

/// "color", "depth", "normal", "mask", comma-separated, each at most once, in any order; colour is
/// always written, so "depth" alone means colour and depth. Throws InputError naming the
/// unknown or repeated output.
render::OutputSet parseOutputs(const std::string& text);

/// --depth (axis|ray, default axis), --normals (world|camera, default world), --depth-png-scale
/// (a positive number; none by default) and --exr-compression (none|rle|zip, default rle) with
/// `outputs`. Throws InputError for other values, and for an option given without its output
/// (--depth or --depth-png-scale without depth, --normals without normal, --exr-compression
/// without either): it would do nothing.
render::SurfaceOptions parseSurfaceOptions(const render::OutputSet& outputs, const Choice& depth = std::nullopt,
                                           const Choice& normals = std::nullopt,
                                           const Choice& depthPngScale = std::nullopt,
                                           const Choice& exrCompression = std::nullopt);

/// parseSurfaceOptions of all of `args`.
render::SurfaceOptions surfaceOptions(const SurfaceArgs& args);

/// "colmap", "nerf", "colmap,nerf" (either order) or "none". Throws InputError otherwise.
render::PoseFormats parsePoseFormats(const std::string& text);

/// "A:B" (frames A to B - 1), "A:" (A to the end) or ":B". Throws InputError for other text or
/// A >= B; whether the slice fits the sequence is known once it is planned
/// (render::resolveFrameRange).
render::FrameRangeRequest parseFrameRange(const std::string& text);

/// What the command line typed for each option render/ may refuse once it knows more
/// (render/option_error.hpp): empty when the option was not given.
struct TypedOptions {
  Choice framesRange, fps, depthPngScale, outputs, camera;
};

/// A render::OptionError as the command line spells it: "--flag 'typed': rule".
InputError flagged(const render::OptionError& e, const TypedOptions& typed);

/// Runs `work`, telling a render::OptionError it throws as the flag's fault.
template <class Work>
void withFlags(const TypedOptions& typed, Work&& work) {
  try {
    work();
  } catch (const render::OptionError& e) {
    throw flagged(e, typed);
  }
}

}  // namespace orbit::cli
