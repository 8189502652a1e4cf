#include "app/frame_writer.hpp"

#include <chrono>
#include <exception>

#include "base/output_file.hpp"

namespace orbit::app {

FrameWriter::~FrameWriter() {
  if (pending_.valid()) pending_.wait();
}

void FrameWriter::write(image::Image picture, std::string path) {
  finish();
  pending_ = std::async(std::launch::async, [picture = std::move(picture), path = std::move(path), this] {
    const auto start = std::chrono::steady_clock::now();
    base::writeOutput(path, image::encodePng(picture, options_));
    ++written_;
    frameMs_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  });
}

void FrameWriter::finish() {
  if (pending_.valid()) pending_.get();
}

void FrameWriter::settle() {
  try {
    finish();
  } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): the caller reports its own failure
  }
}

}  // namespace orbit::app
