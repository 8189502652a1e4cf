#pragma once
// An option of render/'s typed options that the work itself finds unusable, once it knows what
// the option is checked against: a frame slice against the planned sequence, a frame rate
// against the span it samples, a depth PNG scale against the depths the frames can hold, masks
// against the scene's mesh count, a glTF camera against the scene's file (base/option_error.hpp).

#include <string>

#include "base/option_error.hpp"

namespace orbit::render {

/// Which option an OptionError is about.
enum class Option { FrameRange, FrameRate, DepthPngScale, MaskOutput, GltfCamera };

/// The option's name as a message starts with it (with what parts it from the rule).
inline std::string optionSubject(Option option) {
  switch (option) {
    case Option::FrameRange:
      return "the frame slice ";
    case Option::FrameRate:
      return "the frame rate ";
    case Option::DepthPngScale:
      return "the depth PNG scale: ";
    case Option::MaskOutput:
      return "the object-id mask: ";
    case Option::GltfCamera:
      return "the glTF camera: ";
  }
  return "";
}

using OptionError = base::OptionError<Option>;

}  // namespace orbit::render
