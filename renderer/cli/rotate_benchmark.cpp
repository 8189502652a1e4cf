#include "cli/rotate_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <thread>

#include "cli/json_output.hpp"
#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/rotate_pass.hpp"
#include "math/vertex_transform.hpp"
#include "render/median.hpp"

namespace orbit::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kBytesPerVertex = 2.0 * sizeof(math::PackedVertex);  // read and written

template <class F>
double seconds(F&& f) {
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<math::PackedVertex> makeVertices(std::uint64_t count) {
  std::vector<math::PackedVertex> v(count);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (auto& x : v) {
    x.position = glm::vec4(u(rng), u(rng), u(rng), 1.0f);
    const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.0f, 0.0f, 1e-3f));
    x.normal = glm::vec4(n, 0.0f);
  }
  return v;
}

/// Largest error over a strided sample of at most ~1M vertices.
double sampledError(const math::RigidTransform& t, const std::vector<math::PackedVertex>& in,
                    const math::PackedVertex* out) {
  const std::size_t stride = std::max<std::size_t>(1, in.size() / 1'000'000);
  math::PoseError worst;
  for (std::size_t i = 0; i < in.size(); i += stride) worst.merge(math::poseError(t, in[i], out[i]));
  return worst.worst();
}

/// A plain vector copy loop, the access pattern of the posing loop without its arithmetic.
/// GCC would turn it into a memcpy call; glibc's memcpy streams large copies with
/// non-temporal stores, which on some machines is slower than ordinary stores, so it is timed
/// as written too and the copy bandwidth is the better of the two.
__attribute__((optimize("no-tree-loop-distribute-patterns"))) void copyLoop(const math::PackedVertex* __restrict in,
                                                                            math::PackedVertex* __restrict out,
                                                                            std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = in[i];
}

/// The machine's copy bandwidth on all threads, in bytes read + written per second: the best
/// of memcpy and the plain loop, medians of `repeat` runs each.
double copyBandwidth(const std::vector<math::PackedVertex>& src, std::vector<math::PackedVertex>& dst, unsigned threads,
                     unsigned repeat) {
  const std::size_t n = src.size();
  const auto parallel = [&](bool useMemcpy) {
    std::vector<std::jthread> workers;
    const std::size_t chunk = (n + threads - 1) / threads;
    for (unsigned k = 0; k < threads; ++k) {
      const std::size_t begin = std::min(n, k * chunk), end = std::min(n, begin + chunk);
      workers.emplace_back([&, begin, end, useMemcpy] {
        if (useMemcpy) {
          std::memcpy(static_cast<void*>(dst.data() + begin), src.data() + begin,
                      (end - begin) * sizeof(math::PackedVertex));
        } else {
          copyLoop(src.data() + begin, dst.data() + begin, end - begin);
        }
      });
    }
  };
  double best = 0.0;
  for (bool useMemcpy : {true, false}) {
    std::vector<double> times;
    for (unsigned r = 0; r < repeat; ++r) times.push_back(seconds([&] { parallel(useMemcpy); }));
    best = std::max(best, 2.0 * static_cast<double>(n * sizeof(math::PackedVertex)) / render::median(times));
  }
  return best;
}

BenchmarkPath finish(std::string name, double t, std::uint64_t n, double copy, double error) {
  BenchmarkPath p;
  p.name = std::move(name);
  p.medianSeconds = t;
  p.verticesPerSecond = static_cast<double>(n) / t;
  p.gigabytesPerSecond = p.verticesPerSecond * kBytesPerVertex / 1e9;
  p.fractionOfCopy = p.verticesPerSecond * kBytesPerVertex / copy;
  p.maxErrorUlps = error;
  return p;
}

}  // namespace

RotateBenchmarkResult runRotateBenchmark(const gpu::Context& context, const RotateBenchmarkOptions& options) {
  RotateBenchmarkResult r;
  r.device = context.info().name;
  r.vertices = options.vertices;
  r.repeat = std::max(1u, options.repeat);
  r.threads = std::max(1u, std::thread::hardware_concurrency());
  const math::RigidTransform transform = math::checked({math::Quat(0.8, 0.2, -0.4, 0.4), math::Vec3(1, 2, 3), 1.5});

  const std::vector<math::PackedVertex> in = makeVertices(r.vertices);
  std::vector<math::PackedVertex> out(in.size());
  r.copyGigabytesPerSecond = copyBandwidth(in, out, r.threads, r.repeat) / 1e9;
  const double copy = r.copyGigabytesPerSecond * 1e9;

  // GPU: the same input for both kernels; timestamps around the dispatches, and submit-to-fence.
  const VkDeviceSize bytes = in.size() * sizeof(math::PackedVertex);
  gpu::Buffer src(context, bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::Buffer dst(context, bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::upload(context, src, in.data(), bytes);
  gpu::TimestampPair stamps(context);
  gpu::CommandRunner runner(context);
  for (gpu::RotateKernel kernel : {gpu::RotateKernel::Fast, gpu::RotateKernel::Baseline}) {
    gpu::RotatePass pass(context, kernel);
    runner.record([&](VkCommandBuffer cmd) {
      stamps.reset(cmd);
      stamps.begin(cmd);
      pass.record(cmd, src, dst, in.size(), transform);
      stamps.end(cmd);
    });
    runner.submitAndWait();  // warm-up: the driver compiles and caches the shader here
    std::vector<double> gpuTimes, submitTimes;
    for (unsigned k = 0; k < r.repeat; ++k) {
      submitTimes.push_back(seconds([&] { runner.submitAndWait(); }));
      gpuTimes.push_back(stamps.elapsedNs() * 1e-9);
    }
    gpu::download(context, dst, out.data(), bytes);
    BenchmarkPath p = finish(kernel == gpu::RotateKernel::Fast ? "gpu" : "gpu-baseline", render::median(gpuTimes),
                             r.vertices, copy, sampledError(transform, in, out.data()));
    p.submitSeconds = render::median(submitTimes);
    r.paths.push_back(p);
  }
  r.gpuToBaseline = r.paths[1].medianSeconds / r.paths[0].medianSeconds;

  for (unsigned threads : {1u, r.threads}) {
    std::vector<double> times;
    math::poseVertices(in, out, transform, threads);  // warm-up: pages touched, caches primed
    for (unsigned k = 0; k < r.repeat; ++k)
      times.push_back(seconds([&] { math::poseVertices(in, out, transform, threads); }));
    r.paths.push_back(finish(threads == 1 ? "cpu-1-thread" : "cpu-all-threads", render::median(times), r.vertices, copy,
                             sampledError(transform, in, out.data())));
  }
  return r;
}

std::string formatTable(const RotateBenchmarkResult& r) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line,
                "orbit bench rotate: %llu vertices (32-byte position + normal, read and written), "
                "%u runs each, medians; device %s\n",
                static_cast<unsigned long long>(r.vertices), r.repeat, r.device.c_str());
  s += line;
  std::snprintf(line, sizeof line, "copy bandwidth (best of memcpy and a copy loop, %u threads): %.1f GB/s\n\n",
                r.threads, r.copyGigabytesPerSecond);
  s += line;
  std::snprintf(line, sizeof line, "%-16s %10s %12s %10s %9s %11s %10s\n", "path", "time ms", "Mvertices/s", "GB/s",
                "of copy", "submit ms", "max ULPs");
  s += line;
  for (const BenchmarkPath& p : r.paths) {
    char submit[32] = "-";
    if (p.submitSeconds > 0) std::snprintf(submit, sizeof submit, "%.2f", p.submitSeconds * 1e3);
    std::snprintf(line, sizeof line, "%-16s %10.2f %12.1f %10.2f %8.0f%% %11s %10.2f\n", p.name.c_str(),
                  p.medianSeconds * 1e3, p.verticesPerSecond / 1e6, p.gigabytesPerSecond, p.fractionOfCopy * 100,
                  submit, p.maxErrorUlps);
    s += line;
  }
  std::snprintf(line, sizeof line, "\ngpu / gpu-baseline: %.2fx\n", r.gpuToBaseline);
  s += line;
  return s;
}

std::string formatJson(const RotateBenchmarkResult& r) {
  Json paths = Json::array();
  for (const BenchmarkPath& p : r.paths) {
    Json j{{"name", p.name},
           {"median_s", p.medianSeconds},
           {"vertices_per_s", p.verticesPerSecond},
           {"gb_per_s", p.gigabytesPerSecond},
           {"fraction_of_copy", p.fractionOfCopy},
           {"max_error_ulps", p.maxErrorUlps}};
    if (p.submitSeconds > 0) j["submit_to_fence_s"] = p.submitSeconds;
    paths.push_back(j);
  }
  Json out{{"device", r.device},
           {"vertices", r.vertices},
           {"repeat", r.repeat},
           {"threads", r.threads},
           {"copy_gb_per_s", r.copyGigabytesPerSecond},
           {"gpu_to_baseline", r.gpuToBaseline},
           {"paths", paths}};
  return formatJson(out);
}

}  // namespace orbit::cli
