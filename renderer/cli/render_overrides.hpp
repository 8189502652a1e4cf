#pragma once
// The render and camera options every rendering command (render, turntable, flythrough, views,
// view) takes on the command line, as typed, and how they override the scene (docs/design.md,
// "The orbit command"). Every message names the flag and quotes what was typed.

#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace orbit::cli {

/// The render and camera options every rendering command shares, as typed; empty when not given.
struct RenderOverrides {
  std::optional<std::string> size;         ///< WxH
  std::optional<std::string> samples;      ///< 1 or 4
  std::optional<std::string> aa;           ///< none, msaa4 or edge
  std::optional<std::string> background;   ///< #rrggbb or "transparent"
  std::optional<std::string> azimuth;      ///< degrees
  std::optional<std::string> elevation;    ///< degrees, -90..90
  std::optional<std::string> distance;     ///< > 0
  std::optional<std::string> orientation;  ///< w,x,y,z: the camera-to-world rotation C
  std::optional<std::string> gltfScene;    ///< N: the scene every glTF mesh entry shows
  std::optional<std::string> animation;    ///< NAME, INDEX or none: what every glTF mesh entry plays
};

/// Applies the overrides to the scene. Throws InputError naming the option and the value.
void applyOverrides(scene::Scene& scene, const RenderOverrides& overrides);

/// --camera (a glTF camera) with an option that places the camera otherwise: InputError.
void refuseCameraOverrides(const RenderOverrides& overrides, const std::string& camera);

}  // namespace orbit::cli
