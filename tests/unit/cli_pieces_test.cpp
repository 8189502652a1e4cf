// The command line's own pieces, below the process (tests/cli runs the process): the progress
// line, and that a scene reads back every report `orbit rotation` prints.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/progress.hpp"
#include "cli/rotation_commands.hpp"
#include "math/euler.hpp"
#include "rotation_testing.hpp"
#include "scene/rotation_json.hpp"

namespace cli_pieces_test {

using nlohmann::json;
using orbit::math::Quat;
using orbit::scene::parseRotation;
using orbit::testing::rotationDiff;
namespace cli = orbit::cli;

TEST(ProgressLine, BarCountsRateAndTimeLeft) {
  EXPECT_EQ(cli::Progress::line(0, 10, 0.0, 10), "[..........] 0/10 frames");
  // 4 of 10 in 2 s: 2 frames/s, 6 left take 3 s.
  EXPECT_EQ(cli::Progress::line(4, 10, 2.0, 10), "[####......] 4/10 frames  2.0 frames/s  3 s left");
  EXPECT_EQ(cli::Progress::line(10, 10, 4.0, 10), "[##########] 10/10 frames  2.5 frames/s  0 s left");
}

TEST(RotationJson, LiveOrbitRotationReportsReadBack) {
  orbit::testing::RandomRotations rnd;
  for (int i = 0; i < 40; ++i) {
    const Quat q = rnd.quat();
    const auto seq = orbit::math::allEulerSequences()[static_cast<std::size_t>(i) % 24];
    const json report = json::parse(cli::rotationReport(q, seq));
    EXPECT_LT(rotationDiff(parseRotation(report, "r"), q), 1e-15) << report.dump();
  }
}

}  // namespace cli_pieces_test
