#pragma once
// `orbit bench rotate`: poses N vertices on the GPU (the fast kernel and the baseline shader)
// and on the CPU (float path, one thread and all threads), and reports for each the median
// time, vertices/s, GB/s of positions and normals moved (read + written), that as a fraction
// of this machine's copy bandwidth measured in the same run, and the largest error against the
// double-precision oracle.

#include <cstdint>
#include <string>
#include <vector>

#include "gpu/context.hpp"

namespace orbit::cli {

struct RotateBenchmarkOptions {
  std::uint64_t vertices = 4'000'000;
  unsigned repeat = 10;
};

struct BenchmarkPath {
  std::string name;
  double medianSeconds = 0.0;  ///< GPU: from timestamp queries; CPU: wall time
  double submitSeconds = 0.0;  ///< GPU only: submit to fence, median
  double verticesPerSecond = 0.0;
  double gigabytesPerSecond = 0.0;
  double fractionOfCopy = 0.0;
  double maxErrorUlps = 0.0;
};

struct RotateBenchmarkResult {
  std::string device;
  std::uint64_t vertices = 0;
  unsigned repeat = 0;
  unsigned threads = 0;
  double copyGigabytesPerSecond = 0.0;  ///< memcpy on all threads, bytes read + written
  std::vector<BenchmarkPath> paths;     ///< gpu, gpu-baseline, cpu-1-thread, cpu-all-threads
  double gpuToBaseline = 0.0;
};

RotateBenchmarkResult runRotateBenchmark(const gpu::Context& context, const RotateBenchmarkOptions& options);

/// A table for people.
std::string formatTable(const RotateBenchmarkResult& r);
/// One JSON object for scripts.
std::string formatJson(const RotateBenchmarkResult& r);

}  // namespace orbit::cli
