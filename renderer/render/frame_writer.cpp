#include "render/frame_writer.hpp"

#include <chrono>
#include <exception>

#include "base/output_file.hpp"
#include "base/stopwatch.hpp"

namespace orbit::render {

FrameWriter::~FrameWriter() {
  if (pending_.valid()) pending_.wait();
}

void FrameWriter::write(image::Image picture, std::string path) {
  finish();
  pending_ = std::async(std::launch::async, [picture = std::move(picture), path = std::move(path), this] {
    const auto start = base::Clock::now();
    base::writeOutput(path, image::encodePng(picture, options_));
    ++written_;
    frameMs_.push_back(base::millisecondsSince(start));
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

}  // namespace orbit::render
