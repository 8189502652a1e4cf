#include "app/frame_writer.hpp"

#include "image/atomic_file.hpp"

namespace orbit::app {

FrameWriter::~FrameWriter() {
  if (pending_.valid()) pending_.wait();
}

void FrameWriter::write(image::Image picture, std::string path) {
  finish();
  pending_ = std::async(std::launch::async, [picture = std::move(picture), path = std::move(path), this] {
    image::writeFileAtomically(path, image::encodePng(picture, options_));
  });
}

void FrameWriter::finish() {
  if (pending_.valid()) pending_.get();
}

}  // namespace orbit::app
