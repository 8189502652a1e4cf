#include "cli/output_options.hpp"

#include <limits>
#include <sstream>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "image/exr.hpp"

namespace orbit::cli {

render::OutputSet parseOutputs(const std::string& text) {
  render::OutputSet set;
  bool color = false;
  std::stringstream in(text);
  std::string item;
  const std::string known = " (known: color, depth, normal, mask)";
  while (std::getline(in, item, ',')) {
    bool* flag = item == "color"    ? &color
                 : item == "depth"  ? &set.depth
                 : item == "normal" ? &set.normal
                 : item == "mask"   ? &set.mask
                                    : nullptr;
    if (flag == nullptr) throw InputError("--outputs '" + text + "': unknown output '" + item + "'" + known);
    if (*flag) throw InputError("--outputs '" + text + "': '" + item + "' is named twice");
    *flag = true;
  }
  if (text.empty() || text.back() == ',') throw InputError("--outputs '" + text + "': an empty name" + known);
  return set;
}

render::SurfaceOptions parseSurfaceOptions(const render::OutputSet& outputs, const Choice& depth, const Choice& normals,
                                           const Choice& depthPngScale, const Choice& exrCompression) {
  render::SurfaceOptions o;
  o.outputs = outputs;
  // An option for an output that is not written would be silently ignored: refused instead.
  const auto needs = [](const Choice& option, bool on, const char* name, const char* output) {
    if (option && !on)
      throw InputError(std::string(name) + " needs the " + output + " output (--outputs color," + output + ")");
  };
  needs(depth, outputs.depth, "--depth", "depth");
  needs(depthPngScale, outputs.depth, "--depth-png-scale", "depth");
  needs(normals, outputs.normal, "--normals", "normal");
  needs(exrCompression, outputs.depth || outputs.normal, "--exr-compression", "depth");
  if (exrCompression) o.exrCompression = image::parseExrCompression(*exrCompression, "--exr-compression");
  if (depth && *depth != "axis" && *depth != "ray") throw InputError("--depth '" + *depth + "': expected axis or ray");
  if (normals && *normals != "world" && *normals != "camera")
    throw InputError("--normals '" + *normals + "': expected world or camera");
  o.rayDepth = depth == "ray";
  o.cameraNormals = normals == "camera";
  if (depthPngScale) {
    const double s = base::parseNumber(*depthPngScale, "--depth-png-scale");
    if (!(s > 0.0)) throw InputError("--depth-png-scale '" + *depthPngScale + "': expected a positive number");
    o.depthPngScale = s;
  }
  return o;
}

render::PoseFormats parsePoseFormats(const std::string& text) {
  render::PoseFormats f;
  if (text == "none") return f;
  std::stringstream in(text);
  std::string item;
  bool any = false;
  while (std::getline(in, item, ',')) {
    any = true;
    if (item == "colmap") {
      f.colmap = true;
    } else if (item == "nerf") {
      f.nerf = true;
    } else {
      throw InputError("--poses '" + text + "': expected colmap, nerf, colmap,nerf or none");
    }
  }
  if (!any || text.back() == ',')
    throw InputError("--poses '" + text + "': expected colmap, nerf, colmap,nerf or none");
  return f;
}

render::SurfaceOptions surfaceOptions(const SurfaceArgs& args) {
  return parseSurfaceOptions(parseOutputs(args.outputs), args.depth, args.normals, args.depthPngScale,
                             args.exrCompression);
}

render::FrameRangeRequest parseFrameRange(const std::string& text) {
  const std::size_t colon = text.find(':');
  const auto bad = [&](const std::string& why) { return InputError("--frames-range '" + text + "': " + why); };
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw bad("expected A:B (frames A to B-1), A: or :B");
  const auto whole = [&](const std::string& part) -> std::optional<std::size_t> {
    if (part.empty()) return std::nullopt;
    if (part.find_first_not_of("0123456789") != std::string::npos) throw bad("'" + part + "' is not a whole number");
    // More digits than any sequence has frames (kMaxFrames): past the end, whatever it is.
    if (part.size() > 12) return std::numeric_limits<std::size_t>::max();
    return static_cast<std::size_t>(std::stoull(part));
  };
  render::FrameRangeRequest r;
  r.begin = whole(text.substr(0, colon)).value_or(0);
  r.end = whole(text.substr(colon + 1));
  if (r.end && r.begin >= *r.end) throw bad("is empty");
  if (r.begin >= render::kMaxFrames)  // past any sequence's end, whatever its length: before any work
    throw bad("starts past the end of any sequence (" + std::to_string(render::kMaxFrames) + " frames at most)");
  return r;
}

InputError flagged(const render::OptionError& e, const TypedOptions& typed) {
  const auto say = [&e](const char* flag, const Choice& text) {
    return InputError(std::string(flag) + (text ? " '" + *text + "'" : std::string()) + ": " + e.rule());
  };
  switch (e.option()) {
    case render::Option::FrameRange:
      return say("--frames-range", typed.framesRange);
    case render::Option::FrameRate:
      return say("--fps", typed.fps);
    case render::Option::DepthPngScale:
      return say("--depth-png-scale", typed.depthPngScale);
    case render::Option::MaskOutput:
      return say("--outputs", typed.outputs);
    case render::Option::GltfCamera:
      return say("--camera", typed.camera);
  }
  return e;
}

}  // namespace orbit::cli
