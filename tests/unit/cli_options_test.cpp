// The command line's parsers of the output options (cli/output_options.hpp) and render/'s check of
// a slice against the sequence it slices: names, forms, refusals, and the flag named in the
// message where the check is render/'s.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "base/error.hpp"
#include "cli/output_options.hpp"
#include "cli/render_overrides.hpp"
#include "scene/scene.hpp"

namespace cli_options_test {

using orbit::InputError;
namespace cli = orbit::cli;
namespace image = orbit::image;
namespace render = orbit::render;

TEST(SurfaceOutputs, ParsesOutputListsAndRefusesUnknownOrRepeatedNames) {
  const render::OutputSet all = cli::parseOutputs("mask,color,normal,depth");
  EXPECT_TRUE(all.depth && all.normal && all.mask);
  EXPECT_FALSE(cli::parseOutputs("color").surface());
  const render::OutputSet depth = cli::parseOutputs("depth");  // colour is always written
  EXPECT_TRUE(depth.depth && !depth.normal && !depth.mask);
  for (const char* bad : {"", "color,", ",depth", "albedo", "color,depth,depth", "Depth"})
    EXPECT_THROW(cli::parseOutputs(bad), InputError) << bad;
  for (const char* scale : {"0", "-2", "inf", "nan", "12mm", "0x10", ""})
    EXPECT_THROW(cli::parseSurfaceOptions(all, std::nullopt, std::nullopt, scale), InputError) << scale;
  EXPECT_THROW(cli::parseSurfaceOptions(all, "z"), InputError);
  EXPECT_THROW(cli::parseSurfaceOptions(all, "axis", "object"), InputError);
  EXPECT_THROW(cli::parseSurfaceOptions(all, "axis", "world", std::nullopt, "piz"), InputError);
  // An option for an output that is not written is refused: it would do nothing.
  const render::OutputSet mask = cli::parseOutputs("mask");
  EXPECT_THROW(cli::parseSurfaceOptions(mask, std::nullopt, std::nullopt, "1000"), InputError);
  EXPECT_THROW(cli::parseSurfaceOptions(mask, "ray"), InputError);
  EXPECT_THROW(cli::parseSurfaceOptions(mask, std::nullopt, "camera"), InputError);
  EXPECT_THROW(cli::parseSurfaceOptions(mask, std::nullopt, std::nullopt, std::nullopt, "zip"), InputError);
  EXPECT_NO_THROW(cli::parseSurfaceOptions(cli::parseOutputs("normal"), std::nullopt, "world", std::nullopt, "zip"));
  const render::SurfaceOptions defaults = cli::parseSurfaceOptions(all);
  EXPECT_FALSE(defaults.rayDepth || defaults.cameraNormals || defaults.depthPngScale);
  EXPECT_EQ(defaults.exrCompression, image::ExrCompression::Rle);
  const render::SurfaceOptions o = cli::parseSurfaceOptions(all, "ray", "camera", "250", "none");
  EXPECT_TRUE(o.rayDepth && o.cameraNormals);
  EXPECT_EQ(o.depthPngScale, 250.0);
  EXPECT_EQ(o.exrCompression, image::ExrCompression::None);
}

TEST(FrameRange, HalfOpenSlicesCutToTheSequence) {
  using Range = std::pair<std::size_t, std::size_t>;
  const auto range = [](const std::string& text) {
    const render::FrameRange r = render::resolveFrameRange(cli::parseFrameRange(text), 10);
    return Range(r.begin, r.end);
  };
  EXPECT_EQ(range("2:5"), Range(2, 5));
  EXPECT_EQ(range(":3"), Range(0, 3));
  EXPECT_EQ(range("7:"), Range(7, 10));
  EXPECT_EQ(range(":"), Range(0, 10));
  EXPECT_EQ(range("8:12"), Range(8, 10));                    // a job array's last slice
  EXPECT_EQ(range("3:12345678901234567890"), Range(3, 10));  // more digits than any sequence: its end
  try {
    range("12:");  // past this sequence's end: render/ knows, once it is planned
    ADD_FAILURE() << "a start past the end was accepted";
  } catch (const render::OptionError& e) {
    EXPECT_EQ(e.option(), render::Option::FrameRange);
    EXPECT_EQ(e.rule(), "starts at or past the end of the sequence's 10 frames");
    EXPECT_EQ(std::string(e.what()), "the frame slice starts at or past the end of the sequence's 10 frames");
  }
  try {
    cli::parseFrameRange("1234567890123:");  // past any sequence's end: the command line knows
    ADD_FAILURE() << "a start past any end was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--frames-range '1234567890123:': starts past the end of any sequence (1000000 frames at most)");
  }
  for (const char* bad : {"3:2", "4:4", "10:", "12:20", "a:b", "1:2:3", "", "5", "-1:2", "1.5:3", " 1:2"})
    EXPECT_THROW(range(bad), InputError) << bad;
}

TEST(FrameRange, ASliceThatDoesNotFitIsToldAsTheFlagsFault) {
  cli::TypedOptions typed;
  typed.framesRange = "12:20";
  try {
    cli::withFlags(typed, [&] { render::resolveFrameRange(cli::parseFrameRange(*typed.framesRange), 10); });
    ADD_FAILURE() << "a start past the end was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--frames-range '12:20': starts at or past the end of the sequence's 10 frames");
  }
  try {
    cli::parseFrameRange("5:2");
    ADD_FAILURE() << "an empty slice was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--frames-range '5:2': is empty");
  }
  // A start no sequence reaches is refused before anything is loaded or planned.
  EXPECT_THROW(cli::parseFrameRange("1000000:"), InputError);
  EXPECT_NO_THROW(cli::parseFrameRange("999999:"));
}

TEST(PoseFormats, NamesAndErrors) {
  const auto f = [](const std::string& t) {
    const render::PoseFormats p = cli::parsePoseFormats(t);
    return std::pair(p.colmap, p.nerf);
  };
  EXPECT_EQ(f("colmap,nerf"), std::pair(true, true));
  EXPECT_EQ(f("nerf,colmap"), std::pair(true, true));
  EXPECT_EQ(f("colmap"), std::pair(true, false));
  EXPECT_EQ(f("nerf"), std::pair(false, true));
  EXPECT_EQ(f("none"), std::pair(false, false));
  for (const char* bad : {"", "ply", "colmap,", ",nerf", "COLMAP"})
    EXPECT_THROW(cli::parsePoseFormats(bad), InputError) << bad;
}

TEST(Flags, EveryOptionRenderRefusesIsToldByItsFlagAndWhatWasTyped) {
  cli::TypedOptions typed;
  typed.framesRange = "4:";
  typed.fps = "1e6";
  typed.depthPngScale = "1e6";
  typed.outputs = "color,mask";
  typed.camera = "side";
  const auto told = [&typed](render::Option option) {
    return std::string(cli::flagged(render::OptionError(option, "RULE"), typed).what());
  };
  EXPECT_EQ(told(render::Option::FrameRange), "--frames-range '4:': RULE");
  EXPECT_EQ(told(render::Option::FrameRate), "--fps '1e6': RULE");
  EXPECT_EQ(told(render::Option::DepthPngScale), "--depth-png-scale '1e6': RULE");
  EXPECT_EQ(told(render::Option::MaskOutput), "--outputs 'color,mask': RULE");
  EXPECT_EQ(told(render::Option::GltfCamera), "--camera 'side': RULE");
  typed.camera.reset();  // not given: the flag alone
  EXPECT_EQ(told(render::Option::GltfCamera), "--camera: RULE");
  // Below the command line the message names the option in the library's words.
  EXPECT_EQ(std::string(render::OptionError(render::Option::FrameRate, "must be a positive number").what()),
            "the frame rate must be a positive number");
}

TEST(RenderOverrides, OrientationIsTheCameraToWorldRotationScalarFirstAndNormalized) {
  orbit::scene::Scene s;
  cli::RenderOverrides o;
  o.orientation = "2,0,2,0";  // w, x, y, z: 90 degrees about +y, not yet unit
  cli::applyOverrides(s, o);
  ASSERT_TRUE(s.camera.orientation.has_value());
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(s.camera.orientation->w, h, 1e-15);
  EXPECT_NEAR(s.camera.orientation->x, 0.0, 1e-15);
  EXPECT_NEAR(s.camera.orientation->y, h, 1e-15);
  EXPECT_NEAR(s.camera.orientation->z, 0.0, 1e-15);
  cli::RenderOverrides turn;
  turn.azimuth = "30";  // azimuth and elevation place the camera again
  cli::applyOverrides(s, turn);
  EXPECT_FALSE(s.camera.orientation.has_value());
  EXPECT_EQ(s.camera.azimuthDeg, 30.0);
  for (const char* bad : {"0,0,0,0", "1,2,3", "1,0,0,0,", "1,0,nan,0"}) {
    cli::RenderOverrides b;
    b.orientation = bad;
    EXPECT_THROW(cli::applyOverrides(s, b), InputError) << bad;
  }
}

}  // namespace cli_options_test
