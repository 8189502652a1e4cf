// Fuzz target: the rotation SPEC of the command line (render/rotation_spec.hpp). Any text either is
// refused with an InputError or names a unit quaternion.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "fuzz_checks.hpp"
#include "render/rotation_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    orbit::fuzz::requireUnit(orbit::render::parseRotationSpec(text),
                             "parseRotationSpec returned a non-unit quaternion");
  } catch (const orbit::InputError&) {
  }
  try {
    const double value = orbit::base::parseNumber(text, "the number");
    orbit::fuzz::require(std::isfinite(value), "parseNumber returned a non-finite number");
  } catch (const orbit::InputError&) {
  }
  return 0;
}
