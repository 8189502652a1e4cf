#pragma once
// Posing vertices: p' = s R p + t and n' = R n for a rotation R (unit quaternion), uniform scale
// s > 0 and translation t (a scene entry's RigidTransform), or p' = A p + t and n' = N n for an
// affine one (a glTF node's world matrix after its entry's placement; AffineTransform). The
// double-precision form is the oracle that GPU results are judged by; the float form is the
// fast CPU path (vectorized, split across threads). Convention: see types.hpp; R rotates by
// q p q*.

#include <cstdint>
#include <span>
#include <type_traits>

#include <glm/vec4.hpp>

#include "math/types.hpp"

namespace orbit::math {

/// A vertex as the GPU stores it: 32 bytes, std430-compatible. In the batched form,
/// position.w holds the vertex's object index as the bits of a uint32 (see objectIndexBits()).
struct PackedVertex {
  glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 normal{0.0f, 0.0f, 1.0f, 0.0f};
};
static_assert(sizeof(PackedVertex) == 32, "PackedVertex must match the shaders' std430 layout");
static_assert(std::is_trivially_copyable_v<PackedVertex>, "vertex arrays are copied with memcpy");

/// The float whose bits are the uint32 `index` (the shader reads it back with floatBitsToUint).
float objectIndexBits(std::uint32_t index);

struct RigidTransform {
  Quat rotation{1.0, 0.0, 0.0, 0.0};  ///< need not be unit: checked() normalizes it
  Vec3 translation{0.0, 0.0, 0.0};
  double scale = 1.0;
};

/// The transform with its rotation normalized. Throws InputError for a zero, NaN or infinite
/// quaternion, a non-finite translation, or a scale that is not finite and positive.
RigidTransform checked(const RigidTransform& t);

/// The transform as float rows, computed in double and rounded once: [sR | t] for positions
/// and [R | 0] for normals, R the matrix of the unit quaternion. The GPU and the CPU float path
/// both apply these (std430 layout of the shaders' Transform). Rounding the matrix once keeps
/// the posed vertices within ~2 float ULPs of the double reference; evaluating the quaternion
/// formula in float instead reaches 5 to 8.
struct PosingRows {
  float position[3][4];
  float normal[3][4];
};
static_assert(sizeof(PosingRows) == 96);
/// Throws as checked() does.
PosingRows posingRows(const RigidTransform& t);

struct PosedVertex {
  Vec3 position;
  Vec3 normal;
};

/// A general affine placement, p' = A p + t, with the matrix that poses normals, n' = N n: what
/// a glTF node's world matrix (non-uniform scale, mirrors) composed with a mesh entry's
/// RigidTransform gives. N is the inverse transpose of A times the cube root of its
/// determinant's magnitude, so that a rigid A (s R) gets N = R and normals keep their length
/// under rotation and uniform scale; the shaders normalize them after interpolation anyway.
struct AffineTransform {
  Mat3 linear{1.0};
  Vec3 translation{0.0};
  Mat3 normal{1.0};
  bool operator==(const AffineTransform&) const = default;
};

/// The rigid transform as an affine one: linear = s·R (each entry s times R's, as posingRows
/// computes it, so that both give the same float rows), normal = R. Throws as checked() does.
AffineTransform affine(const RigidTransform& t);

/// The affine transform of a matrix (its last row must be 0, 0, 0, 1). Throws InputError for a
/// non-finite one. A singular one (a zero scale) is allowed: its normal matrix is then the
/// cofactor matrix scaled to unit largest column (or the identity when that is zero too).
AffineTransform affine(const Mat4& m);

/// a after b: (a∘b)(p) = a(b(p)).
AffineTransform compose(const AffineTransform& a, const AffineTransform& b);

/// Mirrors: the linear part's determinant is negative (triangles turn round).
inline bool mirrors(const AffineTransform& t) { return glm::determinant(t.linear) < 0.0; }

/// The rows of [A | t] and [N | 0], rounded once.
PosingRows posingRows(const AffineTransform& t);

/// Position (A p + t) and normal (N n, not renormalized) in double from the float inputs.
PosedVertex poseReference(const AffineTransform& t, const PackedVertex& v);

/// Position and normal posed in double precision from the float inputs (w of each ignored):
/// the reference for the GPU and the float path. `t` must be checked().
PosedVertex poseReference(const RigidTransform& t, const PackedVertex& v);

/// One float ULP at magnitude m: the spacing of floats in [2^e, 2^(e+1)) that holds m.
double floatUlp(double magnitude);

/// How far a posed vertex is from the double-precision reference, in float ULPs of the largest
/// magnitude float arithmetic handles on the way (positions: the input p, s·|p|, the
/// translation and the output; normals: input and output), and how far the normal's length
/// moved, in ULPs of 1.
struct PoseError {
  double positionUlps = 0.0;
  double normalUlps = 0.0;
  double normalLengthUlps = 0.0;
  /// The larger of each field.
  void merge(const PoseError& other);
  double worst() const;
};
/// `t` must be checked(). A w other than 1 (position) or 0 (normal) counts as infinitely wrong.
PoseError poseError(const RigidTransform& t, const PackedVertex& in, const PackedVertex& out);

/// out[i] = t applied to in[i] in float (position w = 1, normal w = 0), split across `threads`
/// threads (0: all hardware threads). `t` is checked() first (throws as above); in and out must
/// have the same size and may not overlap.
void poseVertices(std::span<const PackedVertex> in, std::span<PackedVertex> out, const RigidTransform& t,
                  unsigned threads = 0);
/// The same with an affine transform (the normals are N n, as the GPU gives them).
void poseVertices(std::span<const PackedVertex> in, std::span<PackedVertex> out, const AffineTransform& t,
                  unsigned threads = 0);

}  // namespace orbit::math
