#pragma once
// Progress of a sequence command on stderr. On a terminal: one line redrawn in place (frames
// done, frames per second, time left, a bar), ended with a newline when done. Otherwise (a log
// file, a pipe, a job scheduler): nothing while running and one summary line at the end, so
// logs stay readable. Quiet: nothing at all.

#include <chrono>
#include <cstddef>
#include <string>

namespace orbit::cli {

class Progress {
 public:
  enum class Style { Terminal, Summary, Quiet };

  /// Terminal when stderr is a terminal, else Summary; Quiet when `quiet`.
  static Style styleFor(bool quiet);

  /// `total` frames to render in this run; `skipped` more were already there (--resume).
  Progress(Style style, std::size_t total, std::size_t skipped, std::string directory);
  /// A run that fails before finish() ends the terminal line, so its error starts a line.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One more frame is done.
  void frameDone();
  /// All frames are done: the terminal line ends, or the summary line is printed.
  void finish();

  /// The terminal line for `done` of `total` frames after `seconds` (for tests).
  static std::string line(std::size_t done, std::size_t total, double seconds, std::size_t width = 24);

 private:
  Style style_;
  std::size_t total_;
  std::size_t skipped_;
  std::size_t done_ = 0;
  bool finished_ = false;
  std::string directory_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastDraw_{};
};

}  // namespace orbit::cli
