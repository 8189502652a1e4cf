#version 450
// Poses vertices: out.position = s R in.position + t (w = 1) and out.normal = R in.normal
// (w = 0), R the rotation of a unit quaternion (see rotate_common.glsl for how it arrives). One
// object per dispatch (transform in push constants); batched: in.position.w holds the vertex's
// object index as uint bits and the transform comes from the objects buffer; or instanced: one
// mesh's vertices, stored once, posed for one of its objects into that object's range of the
// output (inFirst and outFirst), transform in push constants. The transform comes in push
// constants rather than from the objects buffer because on lavapipe a storage-buffer load at a
// computed index is a loop over the SIMD lanes: posing 2,000 teapots read their transforms that
// way took 2.2 s, 16 times the vertices' own time (bench/memory_notes.md).
//
// Why the input is a texel buffer: on lavapipe (Mesa 22.3) a storage-buffer load whose address
// is not a constant or push constant becomes a loop over the 8 SIMD lanes, with a branch and a
// bounds check per component and the value inserted lane by lane; that loop is most of the
// straightforward shader's time. texelFetch from a uniform texel buffer becomes one unmasked
// 16-byte load per lane and a transpose. The bytes and their layout are the same: the host
// binds an R32G32B32A32_UINT view of the vertex buffer, two texels (position, normal) per
// vertex. UINT rather than SFLOAT so that every bit arrives as stored (the object index in
// position.w is an integer, and a float view may flush denormals on some GPUs). The output
// stays a storage buffer of vec4 pairs, so that it can be bound as a vertex buffer.
// bench/rotate_shader_notes.md has the measurements.
//
// Each invocation handles VERTICES_PER_INVOCATION consecutive vertices (the loop is unrolled:
// its trip count is a specialization constant). The host dispatches whole workgroups only, so
// the main pipeline has no bounds check: a check puts the rest of the shader under an execution
// mask, and masked texel fetches cost lavapipe 1.6 times as much. The remainder goes through a
// second pipeline with one vertex per invocation and BOUNDS_CHECK.
//
// The texel buffer is declared as a texture without a sampler (GL_EXT_samplerless_texture_functions,
// a core part of Vulkan GLSL): texelFetch then reads the image directly (OpImageFetch on an
// OpTypeImage), where a usamplerBuffer wraps it in an OpTypeSampledImage of Dim Buffer, which
// SPIR-V 1.6 deprecates and newer validation layers warn about. Same descriptor type (uniform
// texel buffer), same loads on lavapipe.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require

layout(local_size_x_id = 0) in;
layout(constant_id = 1) const uint VERTICES_PER_INVOCATION = 2;
layout(constant_id = 2) const bool BATCHED = false;
layout(constant_id = 3) const bool BOUNDS_CHECK = false;  // the tail: one vertex per invocation
layout(constant_id = 4) const bool INSTANCED = false;

#include "rotate_common.glsl"

struct Vertex {
  vec4 position;
  vec4 normal;
};

layout(set = 0, binding = 0) uniform utextureBuffer vin;  // texel 2i: position, 2i + 1: normal
layout(std430, set = 0, binding = 1) restrict writeonly buffer Output { Vertex vout[]; };
layout(std430, set = 0, binding = 2) restrict readonly buffer Objects { Transform objects[]; };

layout(push_constant) uniform Push {
  Transform single;
  uint first;   // first vertex of this dispatch, relative to the bound range
  uint count;   // vertices in this dispatch (read by the BOUNDS_CHECK tail only)
  uint objectCount;  // batched: indices past the end use the last object (memory safety)
  // Instanced only: where the object's mesh starts in the bound input range, and where its
  // posed copy starts in the bound output range.
  uint inFirst;
  uint outFirst;
} pc;

void main() {
  if (BOUNDS_CHECK && gl_GlobalInvocationID.x >= pc.count) return;
  const uint base = pc.first + gl_GlobalInvocationID.x * VERTICES_PER_INVOCATION;
  for (uint k = 0; k < VERTICES_PER_INVOCATION; ++k) {
    const uint i = INSTANCED ? pc.inFirst + base + k : base + k;
    const uint o = INSTANCED ? pc.outFirst + base + k : i;
    const uvec4 p = texelFetch(vin, int(2 * i));
    const uvec4 n = texelFetch(vin, int(2 * i + 1));
    Transform x = pc.single;
    if (BATCHED) x = objects[min(p.w, pc.objectCount - 1u)];
    vout[o].position = posePosition(x, uintBitsToFloat(p));
    vout[o].normal = poseNormal(x, uintBitsToFloat(n));
  }
}
