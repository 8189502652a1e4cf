#pragma once
// Encoding and writing of one frame on a second thread while the next frame renders: its colour
// PNG and, with the surface outputs, its depth, normal and mask files (surface_outputs.hpp), each
// written atomically, the colour PNG last. A sequence costs about its draws, not draws plus
// encoding. At most one frame is in flight, so memory stays at two frames whatever the length of
// the sequence.

#include <atomic>
#include <cstddef>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/png.hpp"
#include "image/surface_maps.hpp"
#include "math/types.hpp"
#include "render/surface_outputs.hpp"

namespace orbit::render {

/// One frame to write: the picture for `path` (the colour PNG) and the maps its other files
/// are made of, seen by a camera of orientation `camera`.
struct FrameJob {
  image::Image picture;
  std::string path;
  std::optional<image::SurfaceMaps> surface;
  math::Quat camera{1.0, 0.0, 0.0, 0.0};
};

class FrameWriter {
 public:
  explicit FrameWriter(image::PngOptions options, SurfaceOptions surface = {})
      : options_(options), surface_(std::move(surface)) {}
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  /// Waits for a write still in flight (its error is dropped: finish() is where errors are seen).
  ~FrameWriter();

  /// Waits for the previous frame (rethrowing its error), then starts encoding the job's files
  /// and writing each atomically, and returns.
  void write(FrameJob job);
  /// Waits for the last frame; rethrows its error.
  void finish();
  /// Waits for the last frame and drops its error (another failure is being reported).
  void settle();
  const SurfaceOptions& surfaceOptions() const { return surface_; }
  /// Frames renamed into place whole so far; exact once finish() or settle() returned.
  std::size_t written() const { return written_; }
  /// Encoding plus writing time of each frame, in ms; call after finish() (the frame in flight
  /// appends to it).
  const std::vector<double>& frameMs() const { return frameMs_; }

 private:
  image::PngOptions options_;
  SurfaceOptions surface_;
  std::future<void> pending_;
  std::vector<double> frameMs_;  ///< appended by the one task in flight; read after finish()
  std::atomic<std::size_t> written_{0};
};

}  // namespace orbit::render
