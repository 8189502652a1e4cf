#include "render/frame_writer.hpp"

#include <chrono>
#include <exception>

#include "base/output_file.hpp"
#include "base/stopwatch.hpp"

namespace orbit::render {

FrameWriter::~FrameWriter() {
  if (pending_.valid()) pending_.wait();
}

void FrameWriter::write(FrameJob job) {
  finish();
  pending_ = std::async(std::launch::async, [job = std::move(job), this] {
    const auto start = base::Clock::now();
    if (job.surface)
      for (const EncodedFile& file : encodeSurfaceFiles(job.path, *job.surface, job.camera, surface_))
        base::writeOutput(file.path, file.bytes);
    base::writeOutput(job.path, image::encodePng(job.picture, options_));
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
