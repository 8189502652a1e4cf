#version 450
// The vertices arrive posed in world space by the compute pass (shaders/rotate.comp) or by the
// CPU reference: this shader applies only view and projection.
#extension GL_GOOGLE_include_directive : require
#include "mesh_interface.glsl"

layout(location = 0) in vec4 inPosition;  // world space; w holds the object index bits
layout(location = 1) in vec4 inNormal;    // world space, unit
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;  // written only when TEXTURED: otherwise nothing reads it

layout(constant_id = 1) const bool TEXTURED = false;

void main() {
  worldPosition = inPosition.xyz;
  worldNormal = inNormal.xyz;
  if (TEXTURED) uv = vec2(inUv.x, 1.0 - inUv.y);  // OBJ: v = 0 at the bottom; texture rows are stored top first
  gl_Position = frame.viewProjection * vec4(inPosition.xyz, 1.0);
}
