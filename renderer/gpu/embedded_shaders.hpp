#pragma once
// SPIR-V compiled from shaders/ at build time and carried in the binary.

#include <cstdint>
#include <span>

namespace orbit::gpu::shaders {

std::span<const std::uint32_t> rotate();
std::span<const std::uint32_t> rotateBaseline();
std::span<const std::uint32_t> edgeFilter();
std::span<const std::uint32_t> meshVertex();
std::span<const std::uint32_t> meshColoredVertex();  ///< mesh.vert reading vertex colours
std::span<const std::uint32_t> meshFragment();
std::span<const std::uint32_t> surfaceFragment();
std::span<const std::uint32_t> surfaceViewFragment();

}  // namespace orbit::gpu::shaders
