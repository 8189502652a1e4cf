#include "gpu/embedded_shaders.hpp"

#include "shaders/edge_filter_comp.h"
#include "shaders/mesh_frag.h"
#include "shaders/mesh_colored_vert.h"
#include "shaders/mesh_vert.h"
#include "shaders/rotate_baseline_comp.h"
#include "shaders/rotate_comp.h"
#include "shaders/surface_frag.h"
#include "shaders/surface_view_frag.h"

namespace orbit::gpu::shaders {

std::span<const std::uint32_t> rotate() { return orbit_rotate_comp; }
std::span<const std::uint32_t> rotateBaseline() { return orbit_rotate_baseline_comp; }
std::span<const std::uint32_t> edgeFilter() { return orbit_edge_filter_comp; }
std::span<const std::uint32_t> meshVertex() { return orbit_mesh_vert; }
std::span<const std::uint32_t> meshColoredVertex() { return orbit_mesh_colored_vert; }
std::span<const std::uint32_t> meshFragment() { return orbit_mesh_frag; }
std::span<const std::uint32_t> surfaceFragment() { return orbit_surface_frag; }
std::span<const std::uint32_t> surfaceViewFragment() { return orbit_surface_view_frag; }

}  // namespace orbit::gpu::shaders
