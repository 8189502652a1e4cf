#pragma once
// How a frame's drawing is split over submissions: the geometry's draws in order, cut into
// parts of at most a number of triangles, each part one submission (one render pass, the first
// clearing, the next ones loading what the earlier drew). The picture is the same bit for bit
// however it is cut.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gpu/render_pass.hpp"
#include "gpu/scene_geometry.hpp"

namespace orbit::gpu {

/// Triangles drawn per submission. Lavapipe keeps memory for every triangle of a multisampled
/// submission until it completes (the figures are in bench/memory_notes.md): a frame with more
/// is drawn in parts, which bounds it.
inline constexpr std::uint64_t kTrianglesPerSubmission = std::uint64_t{1} << 20;

/// Part of a frame's drawing: a range of the indices of one of the geometry's draws.
struct DrawPiece {
  std::uint32_t draw, firstIndex, indexCount;
};

class SubmissionPlan {
 public:
  /// Parts of at most `triangles` triangles (at least one each): a draw larger than that is cut
  /// at triangle boundaries.
  SubmissionPlan(std::span<const Draw> draws, std::uint64_t triangles);

  std::size_t size() const { return parts_.size(); }
  /// The pieces part `part` draws, in the order of the geometry's draws.
  const std::vector<DrawPiece>& pieces(std::size_t part) const { return parts_[part]; }
  /// Which render pass part `part` uses: Whole alone, otherwise First and then Next.
  PassPart passPart(std::size_t part) const {
    return parts_.size() == 1 ? PassPart::Whole : part == 0 ? PassPart::First : PassPart::Next;
  }

 private:
  std::vector<std::vector<DrawPiece>> parts_;
};

}  // namespace orbit::gpu
