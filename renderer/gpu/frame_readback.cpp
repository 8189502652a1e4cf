#include "gpu/frame_readback.hpp"

#include "image/alpha.hpp"

namespace orbit::gpu {

FrameReadback::FrameReadback(const Context& context, const OffscreenTarget& target)
    : context_(&context), target_(&target) {}

void FrameReadback::setEdgeFilter(bool on) {
  edgeFilter_ = on ? std::make_unique<EdgeFilterPass>(*context_, target_->colorImage(), target_->colorView(),
                                                      target_->readbackBuffer(), target_->extent())
                   : nullptr;
}

image::Image FrameReadback::read(CommandRunner& runner, const SurfaceTarget* surface, bool premultiplied) const {
  runner.run([&](VkCommandBuffer cmd) {
    target_->recordReadback(cmd);
    if (edgeFilter_) edgeFilter_->record(cmd);
    if (surface) surface->recordReadback(cmd);
  });
  image::Image picture = target_->readback();
  if (premultiplied) image::unpremultiplyAlpha(picture);
  return picture;
}

}  // namespace orbit::gpu
