#pragma once
// Posing vertices: p' = s R p + t and n' = R n for a rotation R (unit quaternion), uniform scale
// s > 0 and translation t. The double-precision form is the oracle that GPU results are judged
// by; the float form is the fast CPU path (vectorized, split across threads). Convention: see
// types.hpp; R rotates by q p q*.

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

/// Position and normal posed in double precision from the float inputs (w of each ignored):
/// the reference for the GPU and the float path. `t` must be checked().
struct PosedVertex {
  Vec3 position;
  Vec3 normal;
};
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

}  // namespace orbit::math
