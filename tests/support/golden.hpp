#pragma once
// Golden-image checks for tests: a rendered image against a stored PNG, compared with
// compareImages (compare.hpp). When the check fails, the evidence is written as PNGs into a
// failure directory (created if missing), named after the golden file's stem:
//   <failureDir>/<stem>.actual.png    what was rendered
//   <failureDir>/<stem>.expected.png  the golden, when it could be read
//   <failureDir>/<stem>.diff.png      the visualization, when both have the same size
// and the message lists them. With the environment variable ORBIT_UPDATE_GOLDENS=1 the actual
// image is written to the golden path instead (its directory created if missing) and the check
// passes, saying so. Images are written as RGB when every pixel is opaque, RGBA otherwise, so a
// golden read back compares equal to the image it was written from.

#include <string>

#include "image/image.hpp"

namespace orbit::testing {

using image::Image;

struct GoldenResult {
  bool passed = false;
  std::string message;  ///< one line: what matched, or what differed and where the PNGs went
};

/// Passes when the golden at `goldenPath` has the size of `actual` and at most `allowedFraction`
/// (0..1) of its pixels differ by more than `tolerance` (0..255) in some channel. A missing or
/// unreadable golden fails (only <stem>.actual.png is written). Throws InputError for a tolerance
/// or fraction out of range, std::runtime_error when the failure PNGs or an updated golden cannot
/// be written.
GoldenResult checkAgainstGolden(const Image& actual, const std::string& goldenPath, int tolerance,
                                double allowedFraction, const std::string& failureDir);

}  // namespace orbit::testing
