#version 450
// The baseline of `orbit bench rotate`: the straightforward shader, one vertex per invocation,
// positions and normals as vec4 in std430, local_size_x = 64, a bounds check per invocation.
// Same arithmetic as rotate.comp, so that the benchmark compares structure only.
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 64) in;

#include "rotate_common.glsl"

struct Vertex {
  vec4 position;
  vec4 normal;
};

layout(std430, set = 0, binding = 0) readonly buffer Input { Vertex vin[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Output { Vertex vout[]; };
layout(std430, set = 0, binding = 2) readonly buffer Objects { Transform objects[]; };

layout(push_constant) uniform Push {
  Transform single;
  uint first;
  uint count;
  uint objectCount;
} pc;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  const Vertex v = vin[pc.first + i];
  vout[pc.first + i].position = posePosition(pc.single, v.position);
  vout[pc.first + i].normal = poseNormal(pc.single, v.normal);
}
