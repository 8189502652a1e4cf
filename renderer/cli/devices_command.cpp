#include "cli/devices_command.hpp"

#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/instance.hpp"
#include "gpu/physical_device.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::cli {

namespace {

std::string table(const std::vector<gpu::DeviceInfo>& devices, const gpu::DeviceInfo* chosen) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-5s %-40s %-15s %-9s %s\n", "index", "name", "type", "Vulkan", "driver");
  out += line;
  for (const gpu::DeviceInfo& d : devices) {
    std::snprintf(line, sizeof line, "%-5u %-40s %-15s %-9s %s%s%s\n", d.index, d.name.c_str(),
                  gpu::deviceTypeName(d.type).c_str(), gpu::versionString(d.apiVersion).c_str(), d.driver.c_str(),
                  &d == chosen ? "  (default)" : "",
                  d.unusable.empty() ? "" : ("  (unusable: " + d.unusable + ")").c_str());
    out += line;
  }
  out +=
      "Pick one with --device INDEX|NAME or ORBIT_DEVICE; the default prefers a discrete GPU, then an "
      "integrated one, then a virtual one, then a CPU implementation.\n";
  return out;
}

std::string json(const std::vector<gpu::DeviceInfo>& devices, const gpu::DeviceInfo* chosen) {
  nlohmann::json list = nlohmann::json::array();
  for (const gpu::DeviceInfo& d : devices)
    list.push_back({{"index", d.index},
                    {"name", d.name},
                    {"type", gpu::deviceTypeName(d.type)},
                    {"vulkan", gpu::versionString(d.apiVersion)},
                    {"driver", d.driver},
                    {"default", &d == chosen},
                    {"unusable", d.unusable.empty() ? nlohmann::json() : nlohmann::json(d.unusable)}});
  return nlohmann::json{{"devices", list}}.dump(2) + "\n";
}

}  // namespace

std::string devicesReport(bool asJson) {
  const gpu::Instance instance(gpu::validationRequestedByEnvironment());
  const std::vector<gpu::DeviceInfo> devices = gpu::enumerateDevices(instance.get());
  const gpu::DeviceInfo* chosen = nullptr;
  try {
    chosen = &gpu::selectDevice(devices, "");
  } catch (const gpu::GpuError&) {
    // Listed all the same; none is marked as the default.
  }
  return asJson ? json(devices, chosen) : table(devices, chosen);
}

}  // namespace orbit::cli
