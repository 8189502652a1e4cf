#version 450
// The surface pass (renderer/gpu/surface_target.hpp): at one sample, what the pixel's centre
// sees, unblended. Output 0: the world-space unit normal and the depth; output 1: the object's id.
#extension GL_GOOGLE_include_directive : require
#include "mesh_interface.glsl"
#include "surface_common.glsl"

layout(location = 0) out vec4 outSurface;
layout(location = 1) out uint outId;

void main() {
  outSurface = vec4(facingNormal(), surfaceDepth());
  outId = surface.object.x;
}
