#pragma once
// `orbit devices`: the Vulkan devices, with type, driver and API version, and which one Orbit
// picks by default.

#include <string>

namespace orbit::cli {

/// What `orbit devices` prints: a table, or with `asJson` {"devices": [{index, name, type,
/// vulkan, driver, default, unusable (null or why)}]}. Creates a Vulkan instance
/// (ORBIT_VALIDATION honoured); throws GpuError when there is no driver or no device.
std::string devicesReport(bool asJson = false);

}  // namespace orbit::cli
