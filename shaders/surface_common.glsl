// What surface.frag (the written maps) and surface_view.frag (the viewer's look at them) share:
// the fragment's unit normal, turned toward the viewer on a back face as mesh.frag lights it,
// and its depth, along the camera's optical axis or with RAY_DISTANCE along the pixel's ray,
// both from the interpolated world position (exact to float precision, not the depth buffer).

layout(constant_id = 2) const bool RAY_DISTANCE = false;

// The push constants' first word: 1 + the object's index (gpu/mesh_pipeline.hpp, SurfacePush).
layout(push_constant, std430) uniform Surface {
  uvec4 object;
} surface;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;  // unread: declared so that mesh.vert's every output is consumed
layout(location = 3) in vec3 vertexColor;  // unread, likewise

vec3 facingNormal() {
  vec3 n = normalize(worldNormal);
  return gl_FrontFacing ? n : -n;
}

float surfaceDepth() {
  vec3 fromEye = worldPosition - frame.eye.xyz;
  return RAY_DISTANCE ? length(fromEye) : dot(fromEye, frame.viewAxis.xyz);
}
