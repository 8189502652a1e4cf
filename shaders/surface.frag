#version 450
// The surface pass (renderer/gpu/surface_target.hpp): at one sample, what the pixel's centre
// sees, unblended. Output 0: the world-space unit normal, turned toward the viewer on a back
// face as mesh.frag lights it, and the depth: along the camera's optical axis, or with
// RAY_DISTANCE along the pixel's ray (the eye's distance). Output 1: the object's id.
#extension GL_GOOGLE_include_directive : require
#include "mesh_interface.glsl"

layout(constant_id = 2) const bool RAY_DISTANCE = false;

// The push constants' first word: 1 + the object's index (gpu/mesh_pipeline.hpp, SurfacePush).
layout(push_constant, std430) uniform Surface {
  uvec4 object;
} surface;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;  // unread: declared so that mesh.vert's every output is consumed

layout(location = 0) out vec4 outSurface;
layout(location = 1) out uint outId;

void main() {
  vec3 n = normalize(worldNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 fromEye = worldPosition - frame.eye.xyz;
  float depth = RAY_DISTANCE ? length(fromEye) : dot(fromEye, frame.viewAxis.xyz);
  outSurface = vec4(n, depth);
  outId = surface.object.x;
}
