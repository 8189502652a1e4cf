// The SPEC parser of the command line, in process: each form, the number syntax, and the
// messages that say what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "math/quaternion.hpp"
#include "render/rotation_spec.hpp"
#include "rotation_testing.hpp"

namespace rotation_spec_test {

using orbit::InputError;
using orbit::base::parseNumber;
using orbit::math::Quat;
using orbit::render::parseRotationSpec;
using orbit::testing::rotationDiff;

std::string messageOf(const std::string& spec) {
  try {
    parseRotationSpec(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(RotationSpec, EachFormGivesAUnitQuaternion) {
  const double h = std::sqrt(0.5);
  EXPECT_LT(rotationDiff(parseRotationSpec("quat:0,0,0,2"), Quat(0, 0, 0, 1)), 1e-16);
  EXPECT_LT(rotationDiff(parseRotationSpec("matrix:1,0,0,0,0,-1,0,1,0"), Quat(h, h, 0, 0)), 4e-16);
  EXPECT_LT(rotationDiff(parseRotationSpec("axis-angle:0,3,0,180"), Quat(0, 0, 1, 0)), 1e-16);
  EXPECT_LT(rotationDiff(parseRotationSpec("rotvec:0,0,3.141592653589793"), Quat(0, 0, 0, 1)), 1e-16);
  EXPECT_LT(rotationDiff(parseRotationSpec("euler:YXZ:90,0,0"), Quat(h, 0, h, 0)), 4e-16);
  EXPECT_LT(rotationDiff(parseRotationSpec("euler:zyz:0,0,0"), Quat(1, 0, 0, 0)), 0.0 + 1e-300);
  for (const char* spec : {"quat:1,2,3,4", "axis-angle:1,1,1,33", "rotvec:0.1,0.2,0.3", "euler:xzx:10,20,30"})
    EXPECT_NEAR(orbit::math::norm(parseRotationSpec(spec)), 1.0, 4e-16) << spec;
}

TEST(RotationSpec, NumbersAllowSignsExponentsAndSpaces) {
  EXPECT_EQ(parseNumber("+1.5", "n"), 1.5);
  EXPECT_EQ(parseNumber(" -2e-3 ", "n"), -2e-3);
  EXPECT_EQ(parseNumber("7", "n"), 7.0);
  EXPECT_EQ(parseNumber(".5", "n"), 0.5);
  EXPECT_EQ(parseNumber("0.1000000000000000055511151231257827", "n"), 0.1);
  for (const char* bad :
       {"", " ", "1..2", "1,2", "abc", "nan", "-inf", "infinity", "1e999", "0x10", "++1", "1 2", "1e"})
    EXPECT_THROW(parseNumber(bad, "n"), InputError) << "'" << bad << "'";
}

TEST(RotationSpec, MessagesQuoteTheSpecAndSayWhatIsWrong) {
  const auto says = [](const std::string& spec, const std::string& what) {
    const std::string m = messageOf(spec);
    EXPECT_NE(m.find("'" + spec + "'"), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  };
  says("quat:1,2", "quat needs 4 numbers (w,x,y,z), got 2");
  says("quat:0,0,0,0", "zero");
  says("matrix:-1,0,0,0,-1,0,0,0,-1", "reflection");
  says("axis-angle:0,0,0,10", "axis is zero");
  says("euler:xyz:1,2,x", "number 3 'x' is not a number");
  says("euler:XyZ:1,2,3", "unknown Euler sequence 'XyZ'");
  says("rotvec:1,2,3,4", "rotvec needs 3 numbers");
  says("Quat:1,0,0,0", "unknown form 'Quat'");
  // A zero axis with a zero angle is the identity, not an error.
  EXPECT_EQ(messageOf("axis-angle:0,0,0,0"), "(accepted)");
}

}  // namespace rotation_spec_test
