#version 450
// Poses vertices: out.position = s R in.position + t (w = 1) and out.normal = R in.normal
// (w = 0), R the rotation of a unit quaternion (see rotate_common.glsl for how it arrives). One object per dispatch (transform in push constants), or
// batched: in.position.w holds the vertex's object index as uint bits and the transform comes
// from the objects buffer. Each invocation handles VERTICES_PER_INVOCATION consecutive vertices;
// the host dispatches whole invocations only (`count` is a multiple of that, the remainder goes
// through a second dispatch with VERTICES_PER_INVOCATION = 1), so the loop needs no bounds check.
#extension GL_GOOGLE_include_directive : require

layout(local_size_x_id = 0) in;
layout(constant_id = 1) const uint VERTICES_PER_INVOCATION = 4;
layout(constant_id = 2) const bool BATCHED = false;

#include "rotate_common.glsl"

struct Vertex {
  vec4 position;
  vec4 normal;
};

layout(std430, set = 0, binding = 0) restrict readonly buffer Input { Vertex vin[]; };
layout(std430, set = 0, binding = 1) restrict writeonly buffer Output { Vertex vout[]; };
layout(std430, set = 0, binding = 2) restrict readonly buffer Objects { Transform objects[]; };

layout(push_constant) uniform Push {
  Transform single;
  uint first;   // first vertex of this dispatch, relative to the bound range
  uint count;   // vertices in this dispatch
  uint objectCount;  // batched: indices past the end use the last object (memory safety)
} pc;

void main() {
  const uint base = pc.first + gl_GlobalInvocationID.x * VERTICES_PER_INVOCATION;
  if (gl_GlobalInvocationID.x * VERTICES_PER_INVOCATION >= pc.count) return;
  for (uint k = 0; k < VERTICES_PER_INVOCATION; ++k) {
    const uint i = base + k;
    const Vertex v = vin[i];
    Transform x = pc.single;
    if (BATCHED) x = objects[min(floatBitsToUint(v.position.w), pc.objectCount - 1u)];
    vout[i].position = posePosition(x, v.position);
    vout[i].normal = poseNormal(x, v.normal);
  }
}
