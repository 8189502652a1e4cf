#pragma once
// Reading a drawn frame back to the host: the resolved picture (through the post-process edge
// filter when it is on) and, with the surface pass on, its maps, in one submission.

#include <memory>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/edge_filter_pass.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/surface_target.hpp"
#include "image/image.hpp"

namespace orbit::gpu {

class FrameReadback {
 public:
  /// Reads `target` back; it must outlive this.
  FrameReadback(const Context& context, const OffscreenTarget& target);

  /// With `on`, the edge filter (edge_filter_pass.hpp) rewrites the picture it reads back.
  void setEdgeFilter(bool on);
  /// Records and runs the copies of the picture and of `surface`'s maps (when not null), and
  /// returns the picture: straight alpha when `premultiplied` (image/alpha.hpp). The maps are
  /// then in `surface`'s readback().
  image::Image read(CommandRunner& runner, const SurfaceTarget* surface, bool premultiplied) const;

 private:
  const Context* context_;
  const OffscreenTarget* target_;
  std::unique_ptr<EdgeFilterPass> edgeFilter_;  // when set
};

}  // namespace orbit::gpu
