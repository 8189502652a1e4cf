#pragma once
// `orbit devices`: the Vulkan devices, with type, driver and API version, and which one Orbit
// picks by default.

#include <string>

namespace orbit::cli {

/// The table `orbit devices` prints. Creates a Vulkan instance (ORBIT_VALIDATION honoured);
/// throws GpuError when there is no driver or no device.
std::string devicesReport();

}  // namespace orbit::cli
