#pragma once
// PNG encoding and writing of one frame on a second thread while the next frame renders: a
// sequence costs about its draws, not draws plus encoding. At most one frame is in flight, so
// memory stays at two pictures whatever the length of the sequence.

#include <atomic>
#include <cstddef>
#include <future>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/png.hpp"

namespace orbit::render {

class FrameWriter {
 public:
  explicit FrameWriter(image::PngOptions options) : options_(options) {}
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  /// Waits for a write still in flight (its error is dropped: finish() is where errors are seen).
  ~FrameWriter();

  /// Waits for the previous frame (rethrowing its error), then starts encoding `picture` and
  /// writing it atomically to `path`, and returns.
  void write(image::Image picture, std::string path);
  /// Waits for the last frame; rethrows its error.
  void finish();
  /// Waits for the last frame and drops its error (another failure is being reported).
  void settle();
  /// Frames renamed into place whole so far; exact once finish() or settle() returned.
  std::size_t written() const { return written_; }
  /// Encoding plus writing time of each frame, in ms; call after finish() (the frame in flight
  /// appends to it).
  const std::vector<double>& frameMs() const { return frameMs_; }

 private:
  image::PngOptions options_;
  std::future<void> pending_;
  std::vector<double> frameMs_;  ///< appended by the one task in flight; read after finish()
  std::atomic<std::size_t> written_{0};
};

}  // namespace orbit::render
