// Image comparison (compare.hpp) and golden-image checks (golden.hpp).

#include "image_testing.hpp"

using namespace orbit::testing::images;

// ---- compareImages --------------------------------------------------------------------------------

TEST(CompareImages, IdenticalImagesDifferNowhere) {
  const Image a = randomImage(31, 19, 12);
  const ImageDifference d = compareImages(a, a, 0);
  EXPECT_EQ(d.width, 31u);
  EXPECT_EQ(d.height, 19u);
  EXPECT_EQ(d.differingPixels, 0u);
  EXPECT_EQ(d.differingFraction, 0.0);
  EXPECT_EQ(d.maxChannelDifference, 0);
  EXPECT_EQ(d.diff.width, 31u);
  EXPECT_EQ(d.diff.height, 19u);
  EXPECT_EQ(d.diff.rgba.size(), 31u * 19 * 4);
}

TEST(CompareImages, ToleranceIsExclusiveInEveryChannel) {
  const Image expected = filled(10, 8, {100, 100, 100, 100});
  for (int tolerance : {0, 1, 5, 99}) {
    for (int channel = 0; channel < 4; ++channel) {
      for (int sign : {+1, -1}) {
        Image over = expected;
        over.pixel(3, 5)[channel] = static_cast<std::uint8_t>(100 + sign * (tolerance + 1));
        const ImageDifference d = compareImages(over, expected, tolerance);
        EXPECT_EQ(d.differingPixels, 1u) << "tolerance " << tolerance << ", channel " << channel << ", sign " << sign;
        EXPECT_DOUBLE_EQ(d.differingFraction, 1.0 / 80.0);
        EXPECT_EQ(d.maxChannelDifference, tolerance + 1);

        Image within = expected;
        within.pixel(3, 5)[channel] = static_cast<std::uint8_t>(100 + sign * tolerance);
        const ImageDifference w = compareImages(within, expected, tolerance);
        EXPECT_EQ(w.differingPixels, 0u) << "tolerance " << tolerance << ", channel " << channel << ", sign " << sign;
        EXPECT_EQ(w.maxChannelDifference, tolerance);
      }
    }
  }
}

TEST(CompareImages, CountsEveryDifferingPixelOnce) {
  const Image expected = filled(4, 4, {0, 0, 0, 255});
  Image actual = expected;
  actual.pixel(0, 0)[0] = 9;  // one channel
  actual.pixel(1, 2)[0] = 9;  // all three colour channels: still one pixel
  actual.pixel(1, 2)[1] = 9;
  actual.pixel(1, 2)[2] = 200;
  actual.pixel(3, 3)[3] = 250;  // alpha, by 5: within tolerance 8
  const ImageDifference d = compareImages(actual, expected, 8);
  EXPECT_EQ(d.differingPixels, 2u);
  EXPECT_DOUBLE_EQ(d.differingFraction, 2.0 / 16.0);
  EXPECT_EQ(d.maxChannelDifference, 200);
}

TEST(CompareImages, DiffShowsDifferingPixelsInRed) {
  const Image expected = filled(3, 1, {255, 255, 255, 255});
  Image actual = expected;
  actual.pixel(0, 0)[1] = 0;    // off by 255
  actual.pixel(1, 0)[2] = 245;  // off by 10
  const ImageDifference d = compareImages(actual, expected, 2);
  // Documented in compare.hpp: red 96 + 159 * d / 255 where a pixel differs; elsewhere the grey
  // of `expected` (white here: luma 255) at a third of its brightness.
  EXPECT_EQ(pixelOf(d.diff, 0, 0), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixelOf(d.diff, 1, 0), (std::array<int, 4>{96 + 159 * 10 / 255, 0, 0, 255}));
  EXPECT_EQ(pixelOf(d.diff, 2, 0), (std::array<int, 4>{85, 85, 85, 255}));
}

TEST(CompareImages, SizeMismatchAndBadToleranceThrow) {
  EXPECT_EQ(messageOf<orbit::InputError>([] { compareImages(Image(4, 3), Image(3, 4), 0); }),
            "images differ in size: actual 4x3, expected 3x4");
  EXPECT_NE(messageOf<orbit::InputError>([] { compareImages(Image(2, 2), Image(2, 2), 256); }).find("256"),
            std::string::npos);
  EXPECT_NE(messageOf<orbit::InputError>([] { compareImages(Image(2, 2), Image(2, 2), -1); }).find("-1"),
            std::string::npos);
}

// ---- checkAgainstGolden ----------------------------------------------------------------------------

namespace compare_test {

/// Golden tests run with ORBIT_UPDATE_GOLDENS unset, whatever the caller's environment says.
class Golden : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("ORBIT_UPDATE_GOLDENS")) saved_ = v;
    ::unsetenv("ORBIT_UPDATE_GOLDENS");
  }
  void TearDown() override {
    if (saved_)
      ::setenv("ORBIT_UPDATE_GOLDENS", saved_->c_str(), 1);
    else
      ::unsetenv("ORBIT_UPDATE_GOLDENS");
  }
  TempDir dir_;
  std::string failures_ = dir_.file("failures");

 private:
  std::optional<std::string> saved_;
};

TEST_F(Golden, MatchingImagePassesAndWritesNothing) {
  const Image image = opaque(randomImage(20, 10, 13));
  writePngFile(dir_.file("scene.png"), image);
  const GoldenResult r = checkAgainstGolden(image, dir_.file("scene.png"), 0, 0.0, failures_);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_NE(r.message.find(dir_.file("scene.png")), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(failures_));
}

TEST_F(Golden, MismatchWritesActualExpectedAndDiff) {
  const Image golden = opaque(randomImage(16, 16, 14));
  writePngFile(dir_.file("teapot.png"), golden);
  Image actual = golden;
  for (std::uint32_t y = 4; y < 8; ++y)
    for (std::uint32_t x = 4; x < 8; ++x)
      actual.pixel(x, y)[1] = static_cast<std::uint8_t>(actual.pixel(x, y)[1] ^ 0x80);

  const GoldenResult r = checkAgainstGolden(actual, dir_.file("teapot.png"), 3, 0.01, failures_);
  EXPECT_FALSE(r.passed);
  const std::string actualPng = (fs::path(failures_) / "teapot.actual.png").string();
  const std::string expectedPng = (fs::path(failures_) / "teapot.expected.png").string();
  const std::string diffPng = (fs::path(failures_) / "teapot.diff.png").string();
  EXPECT_EQ(listDir(failures_),
            (std::vector<std::string>{"teapot.actual.png", "teapot.diff.png", "teapot.expected.png"}));
  EXPECT_EQ(readPng(actualPng), actual);
  EXPECT_EQ(readPng(expectedPng), golden);
  const Image diff = readPng(diffPng);
  EXPECT_EQ(pixelOf(diff, 5, 5), (std::array<int, 4>{96 + 159 * 128 / 255, 0, 0, 255}));
  EXPECT_EQ(diff.pixel(0, 0)[0], diff.pixel(0, 0)[1]) << "an unchanged pixel is grey";
  for (const std::string& s : {actualPng, expectedPng, diffPng, std::string("16 of 256")})
    EXPECT_NE(r.message.find(s), std::string::npos) << "'" << s << "' in: " << r.message;
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
  EXPECT_EQ(readPng(dir_.file("teapot.png")), golden) << "the golden itself is untouched";
}

TEST_F(Golden, AllowedFractionIsInclusive) {
  const Image golden = filled(10, 10, {50, 60, 70, 255});
  writePngFile(dir_.file("g.png"), golden);
  Image actual = golden;
  actual.pixel(9, 9)[0] = 200;  // 1 pixel of 100
  EXPECT_TRUE(checkAgainstGolden(actual, dir_.file("g.png"), 0, 0.01, failures_).passed);
  EXPECT_FALSE(fs::exists(failures_));
  EXPECT_FALSE(checkAgainstGolden(actual, dir_.file("g.png"), 0, 0.009, failures_).passed);
  EXPECT_TRUE(fs::exists(fs::path(failures_) / "g.diff.png"));
}

TEST_F(Golden, MissingGoldenFailsAndKeepsTheActualImage) {
  const Image image = opaque(randomImage(8, 8, 15));
  const std::string golden = dir_.file("goldens/cube.png");
  const GoldenResult r = checkAgainstGolden(image, golden, 0, 0.0, failures_);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.message.find(golden), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("missing"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("ORBIT_UPDATE_GOLDENS=1"), std::string::npos) << r.message;
  EXPECT_EQ(listDir(failures_), std::vector<std::string>{"cube.actual.png"});
  EXPECT_EQ(readPng((fs::path(failures_) / "cube.actual.png").string()), image);
  EXPECT_FALSE(fs::exists(golden));
}

TEST_F(Golden, UnreadableGoldenFails) {
  writeBytes(dir_.file("bad.png"), bytesOf("not a png"));
  const GoldenResult r = checkAgainstGolden(Image(2, 2), dir_.file("bad.png"), 0, 0.0, failures_);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.message.find(dir_.file("bad.png") + ": not a PNG file"), std::string::npos) << r.message;
}

TEST_F(Golden, SizeMismatchFails) {
  writePngFile(dir_.file("s.png"), filled(4, 4, {1, 2, 3, 255}));
  const GoldenResult r = checkAgainstGolden(filled(5, 4, {1, 2, 3, 255}), dir_.file("s.png"), 0, 1.0, failures_);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.message.find("4x4"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("5x4"), std::string::npos) << r.message;
  EXPECT_EQ(listDir(failures_), (std::vector<std::string>{"s.actual.png", "s.expected.png"}));
}

TEST_F(Golden, UpdateModeWritesTheGoldenAndPasses) {
  const Image image = randomImage(12, 9, 16);  // with transparency: the golden must keep it
  const std::string golden = dir_.file("new/dir/frame.png");
  ::setenv("ORBIT_UPDATE_GOLDENS", "1", 1);
  const GoldenResult r = checkAgainstGolden(image, golden, 0, 0.0, failures_);
  EXPECT_TRUE(r.passed);
  EXPECT_NE(r.message.find("ORBIT_UPDATE_GOLDENS"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(golden), std::string::npos) << r.message;
  EXPECT_EQ(readPng(golden), image);
  EXPECT_FALSE(fs::exists(failures_));

  // Any other value is not update mode.
  ::setenv("ORBIT_UPDATE_GOLDENS", "0", 1);
  Image changed = image;
  changed.pixel(0, 0)[0] = static_cast<std::uint8_t>(changed.pixel(0, 0)[0] ^ 0xFF);
  EXPECT_FALSE(checkAgainstGolden(changed, golden, 0, 0.0, failures_).passed);
  EXPECT_EQ(readPng(golden), image);
}

TEST_F(Golden, RejectsBadLimits) {
  EXPECT_THROW(checkAgainstGolden(Image(1, 1), dir_.file("x.png"), 300, 0.0, failures_), orbit::InputError);
  EXPECT_THROW(checkAgainstGolden(Image(1, 1), dir_.file("x.png"), 0, 1.5, failures_), orbit::InputError);
  EXPECT_THROW(checkAgainstGolden(Image(1, 1), dir_.file("x.png"), 0, -0.1, failures_), orbit::InputError);
}

}  // namespace compare_test
