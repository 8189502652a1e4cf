// Shared by the rotation compute shaders.
//
// The host turns each unit quaternion q (with scale s and translation t) into two 3x4 row
// blocks, computed in double precision and rounded to float once: [sR | t] for positions and
// [R | 0] for normals, R the matrix of q p q*; a glTF node's affine transform likewise into
// [A | t] and [N | 0], N the scaled inverse transpose (math/vertex_transform.hpp). The shader
// applies them with fused multiply-adds.
// Why not the quaternion formula p + w t' + v x t' in float: its worst case measured 5.4 float
// ULPs against the double-precision reference (the rounded quaternion alone costs up to 2.2),
// past the 4-ULP budget; the once-rounded matrix stays below 2 ULPs, in 9 FMAs per vector.

struct Transform {
  vec4 position[3];  // rows of [sR | t] (or [A | t])
  vec4 normal[3];    // rows of [R | 0] (or [N | 0])
};

vec3 applyRows(vec4 r0, vec4 r1, vec4 r2, vec3 v) {
  return vec3(fma(r0.x, v.x, fma(r0.y, v.y, fma(r0.z, v.z, r0.w))),
              fma(r1.x, v.x, fma(r1.y, v.y, fma(r1.z, v.z, r1.w))),
              fma(r2.x, v.x, fma(r2.y, v.y, fma(r2.z, v.z, r2.w))));
}

vec4 posePosition(Transform x, vec4 p) {
  return vec4(applyRows(x.position[0], x.position[1], x.position[2], p.xyz), 1.0);
}

vec4 poseNormal(Transform x, vec4 n) {
  return vec4(applyRows(x.normal[0], x.normal[1], x.normal[2], n.xyz), 0.0);
}
