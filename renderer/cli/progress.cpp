#include "cli/progress.hpp"

#include <unistd.h>
#include <cstdio>

namespace orbit::cli {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Progress::Style Progress::styleFor(bool quiet) {
  if (quiet) return Style::Quiet;
  return isatty(STDERR_FILENO) ? Style::Terminal : Style::Summary;
}

Progress::Progress(Style style, std::size_t total, std::size_t skipped, std::string directory)
    : style_(style), total_(total), skipped_(skipped), directory_(std::move(directory)) {
  if (style_ == Style::Terminal) std::fprintf(stderr, "\r%s", line(0, total_, 0.0).c_str());
}

Progress::~Progress() {
  if (style_ == Style::Terminal && !finished_) std::fprintf(stderr, "\n");
}

std::string Progress::line(std::size_t done, std::size_t total, double seconds, std::size_t width) {
  const double rate = seconds > 0.0 ? double(done) / seconds : 0.0;
  const std::size_t filled = total ? done * width / total : width;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  char text[160];
  if (rate > 0.0) {
    std::snprintf(text, sizeof text, "[%s] %zu/%zu frames  %.1f frames/s  %.0f s left", bar.c_str(), done, total, rate,
                  double(total - done) / rate);
  } else {
    std::snprintf(text, sizeof text, "[%s] %zu/%zu frames", bar.c_str(), done, total);
  }
  return text;
}

void Progress::frameDone() {
  ++done_;
  if (style_ != Style::Terminal) return;
  // Redraw at most ten times a second, and always for the last frame.
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  // \033[K clears what a longer earlier line left behind.
  std::fprintf(stderr, "\r%s\033[K", line(done_, total_, secondsSince(start_)).c_str());
}

void Progress::finish() {
  finished_ = true;
  const double seconds = secondsSince(start_);
  if (style_ == Style::Terminal) std::fprintf(stderr, "\n");
  if (style_ != Style::Summary) return;
  std::string skipped = skipped_ ? ", " + std::to_string(skipped_) + " already there" : std::string();
  std::fprintf(stderr, "orbit: %zu frames rendered to %s%s in %.2f s (%.1f frames/s)\n", done_, directory_.c_str(),
               skipped.c_str(), seconds, seconds > 0.0 ? double(done_) / seconds : 0.0);
}

}  // namespace orbit::cli
