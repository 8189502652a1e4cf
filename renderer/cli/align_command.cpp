#include "cli/align_command.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "align/icp.hpp"
#include "align/normals.hpp"
#include "align/option_error.hpp"
#include "base/error.hpp"
#include "base/input_files.hpp"
#include "base/number_text.hpp"
#include "base/output_file.hpp"
#include "base/stopwatch.hpp"
#include "cli/rotation_commands.hpp"
#include "gpu/context.hpp"
#include "math/horn.hpp"
#include "math/quaternion.hpp"
#include "render/align_posing.hpp"
#include "render/median.hpp"
#include "render/rotation_spec.hpp"
#include "render/scene_setup.hpp"
#include "scene/point_cloud.hpp"

namespace orbit::cli {

namespace {

struct Solved {
  std::string method;
  math::Similarity transform;
  double rmse = 0.0, fitness = 1.0;
  int iterations = 0;
  std::string stopped = "closed form";
  std::vector<align::Iteration> history;
  render::StageTimings stages;  ///< for --timings
  std::string targetNormals;    ///< icp-plane: where the target's normals came from
};

math::Vec3 parseVector(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) v.push_back(base::parseNumber(part, option));
  if (v.size() != 3) throw InputError(option + " '" + text + "': expected x,y,z");
  return {v[0], v[1], v[2]};
}

align::IcpOptions icpOptions(const AlignArgs& a) {
  align::IcpOptions o;
  o.method = a.method == "icp-plane" ? align::Method::PointToPlane : align::Method::PointToPoint;
  if (a.init) o.initial.rotation = math::normalize(render::parseRotationSpec(*a.init));
  if (a.initTranslation) o.initial.translation = parseVector(*a.initTranslation, "--init-translation");
  if (a.maxDistance) o.maxDistance = base::parseNumber(*a.maxDistance, "--max-distance");
  o.criteria.maxIterations =
      static_cast<int>(base::parseWholeNumber(a.maxIterations.value_or("30"), "--max-iterations", 1, 100'000));
  o.trim = base::parseNumber(a.trim.value_or("0"), "--trim");
  o.criteria.relativeRmse = base::parseNumber(a.relativeRmse.value_or("1e-6"), "--relative-rmse");
  if (!(o.criteria.relativeRmse >= 0.0)) throw InputError("--relative-rmse must be zero or positive");
  o.scale = a.scale;
  return o;
}

/// One line a few times a second on a terminal: the iteration, RMSE and fitness.
align::IterationObserver progressLine(bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return {};
  return [](int k, const align::Iteration& it) {
    std::fprintf(stderr, "\r  iteration %d: rmse %.6g, fitness %.4f   ", k, it.rmse, it.fitness);
    std::fflush(stderr);
  };
}

using PendingContext = std::future<std::unique_ptr<gpu::Context>>;

/// ICP on the GPU makes its Vulkan device while the files are read (both take long enough to be
/// worth overlapping: bench/align_notes.md); not when a file is missing or not a regular one,
/// whose error then comes at once, alone.
PendingContext startContext(const AlignArgs& a) {
  if (a.method == "horn" || a.posing.value_or("gpu") != "gpu") return {};
  std::error_code ec;
  for (const std::string* path : {&a.source, &a.target})
    if (!std::filesystem::is_regular_file(*path, ec)) return {};
  return std::async(std::launch::async, [device = a.device.value_or("")] {
    return std::make_unique<gpu::Context>(gpu::contextOptionsFromEnvironment(device));
  });
}

void refuseIcpOptions(const AlignArgs& a) {
  if (a.init || a.initTranslation || a.maxDistance || a.trim || a.maxIterations || a.relativeRmse || a.posing ||
      a.device || a.estimateNormals)
    throw InputError(
        "--method horn pairs points by index and solves once: --init, --init-translation, "
        "--max-distance, --trim, --max-iterations, --relative-rmse, --estimate-normals, --posing and "
        "--device are for icp and icp-plane");
}

/// What ICP is told, and how many neighbours the target's normals are fitted to (0: read).
struct IcpSettings {
  align::IcpOptions options;
  std::size_t normalNeighbours = 0;
};

IcpSettings icpSettings(const AlignArgs& a) {
  IcpSettings s{icpOptions(a)};
  if (!a.estimateNormals) return s;
  if (s.options.method != align::Method::PointToPlane) throw InputError("--estimate-normals is for --method icp-plane");
  s.normalNeighbours = static_cast<std::size_t>(
      base::parseWholeNumber(*a.estimateNormals, "--estimate-normals", 3, align::NearestPoints::kMaxNeighbours));
  return s;
}

Solved solveHorn(const AlignArgs& a, const scene::PointCloud& source, const scene::PointCloud& target) {
  Solved out;
  out.method = a.method;
  out.transform = math::horn(source.points, target.points, {}, {a.scale});
  double sum = 0.0;
  for (std::size_t i = 0; i < source.points.size(); ++i) {
    const math::Vec3 d = math::apply(out.transform, source.points[i]) - target.points[i];
    sum += glm::dot(d, d);
  }
  out.rmse = std::sqrt(sum / double(source.points.size()));
  return out;
}

/// What poses the source each iteration, with what it needs kept alive.
struct Posing {
  std::unique_ptr<gpu::Context> context;
  std::unique_ptr<render::GpuPointPoser> gpuPoser;
  align::Poser poser;
};

Posing setUpPosing(const AlignArgs& a, const scene::PointCloud& source, PendingContext& pendingContext) {
  Posing p;
  if (a.posing.value_or("gpu") != "gpu") {
    p.poser = render::cpuFloatPoser(source.points);
    return p;
  }
  p.context = pendingContext.valid()
                  ? pendingContext.get()
                  : std::make_unique<gpu::Context>(gpu::contextOptionsFromEnvironment(a.device.value_or("")));
  p.gpuPoser = std::make_unique<render::GpuPointPoser>(*p.context, source.points);
  p.poser = p.gpuPoser->poser();
  return p;
}

/// The target's normals for point-to-plane: fitted when asked (kept in `estimated`), else the
/// file's; `out` notes which.
std::span<const math::Vec3> targetNormals(const IcpSettings& settings, const scene::PointCloud& target,
                                          const align::NearestPoints& tree, std::vector<math::Vec3>& estimated,
                                          Solved& out) {
  if (settings.normalNeighbours == 0) {
    if (settings.options.method == align::Method::PointToPlane) out.targetNormals = "from the file";
    return target.normals;
  }
  const auto start = base::Clock::now();
  estimated = align::estimateNormals(target.points, tree, settings.normalNeighbours);
  out.targetNormals = "estimated from " + std::to_string(settings.normalNeighbours) + " neighbours";
  out.stages.emplace_back("target normals estimated", base::millisecondsSince(start));
  return estimated;
}

/// An option ICP refused, as the command line spells it.
InputError flagged(const align::OptionError& e) {
  switch (e.option()) {
    case align::Option::Trim:
      return InputError("--trim " + e.rule());
    case align::Option::MaxDistance:
      return InputError("--max-distance " + e.rule());
    case align::Option::MaxIterations:
      return InputError("--max-iterations " + e.rule());
    case align::Option::Scale:
      return InputError("--scale: " + e.rule());
    case align::Option::TargetNormals:
      return InputError(e.rule() + " (an OBJ with faces or vn, x y z nx ny nz lines, or --estimate-normals K)");
  }
  return e;
}

/// ICP itself, with its progress line on a terminal; its result and stages into `out`.
void runIcp(const AlignArgs& a, const align::IcpOptions& options, const scene::PointCloud& source,
            const scene::PointCloud& target, std::span<const math::Vec3> normals, const align::Poser& poser,
            std::unique_ptr<const align::NearestPoints> tree, Solved& out) {
  const align::IterationObserver observer = progressLine(a.quiet);
  align::IcpResult r;
  const auto start = base::Clock::now();
  {
    // A progress line is ended however ICP ends, so that an error starts a line of its own.
    const std::unique_ptr<void, void (*)(void*)> endLine(observer ? &r : nullptr,
                                                         [](void*) { std::fprintf(stderr, "\n"); });
    try {
      r = align::icp(source.points, target.points, normals, options, poser, observer, std::move(tree));
    } catch (const align::OptionError& e) {
      throw flagged(e);
    }
  }
  const double icpMs = base::millisecondsSince(start);
  out.stages.emplace_back("the source's spatial order", r.setUpMs);
  out.stages.emplace_back("pairing the initial guess", r.firstPairingMs);
  out.stages.emplace_back("iterations (" + std::to_string(r.iterations) + ")", icpMs - r.setUpMs - r.firstPairingMs);
  if (r.iterations == 0)
    throw InputError("ICP found no transform: " + r.stopped +
                     (a.maxDistance ? " (is --max-distance " + *a.maxDistance + " too small?)" : std::string()));
  out.transform = r.transform;
  out.rmse = r.rmse;
  out.fitness = r.fitness;
  out.iterations = r.iterations;
  out.stopped = r.stopped;
  out.history = r.history;
}

Solved solveIcp(const AlignArgs& a, const IcpSettings& settings, const scene::PointCloud& source,
                const scene::PointCloud& target, PendingContext& pendingContext) {
  Solved out;
  out.method = a.method;
  // The target's k-d tree is built on a second thread while this one sets up the posing.
  std::future<std::unique_ptr<const align::NearestPoints>> tree =
      std::async(std::launch::async, [&target] { return std::make_unique<const align::NearestPoints>(target.points); });
  auto start = base::Clock::now();
  const bool early = pendingContext.valid();
  const Posing posing = setUpPosing(a, source, pendingContext);
  out.stages.emplace_back(early            ? "device (begun while reading), posing set-up"
                          : posing.context ? "device and posing set-up"
                                           : "posing set-up",
                          base::millisecondsSince(start));
  start = base::Clock::now();
  std::unique_ptr<const align::NearestPoints> built = tree.get();
  out.stages.emplace_back("k-d tree (begun beside the posing set-up)", base::millisecondsSince(start));
  std::vector<math::Vec3> estimated;
  const std::span<const math::Vec3> normals = targetNormals(settings, target, *built, estimated, out);
  runIcp(a, settings.options, source, target, normals, posing.poser, std::move(built), out);
  return out;
}

std::string report(const Solved& s, std::size_t sourcePoints, bool json) {
  const math::Quat q = math::canonical(s.transform.rotation);
  nlohmann::json j;
  j["method"] = s.method;
  j["rotation"] = nlohmann::json::parse(rotationReport(q, std::nullopt));
  j["translation"] = {s.transform.translation.x, s.transform.translation.y, s.transform.translation.z};
  j["scale"] = s.transform.scale;
  j["rmse"] = s.rmse;
  j["fitness"] = s.fitness;
  j["source_points"] = sourcePoints;
  j["iterations"] = s.iterations;
  j["stopped"] = s.stopped;
  if (!s.targetNormals.empty()) j["target_normals"] = s.targetNormals;
  if (json) return j.dump(2) + "\n";
  char text[1024];
  const auto& aa = j["rotation"]["axis_angle"];
  std::snprintf(text, sizeof text,
                "rotation     quat_wxyz [%.12g, %.12g, %.12g, %.12g]\n"
                "             axis [%.12g, %.12g, %.12g], angle %.12g deg\n"
                "translation  [%.12g, %.12g, %.12g]\nscale        %.12g\n"
                "rmse         %.6g\nfitness      %.6g\niterations   %d (%s)\n"
                "(12 digits; --json prints every digit and every form of the rotation)\n",
                q.w, q.x, q.y, q.z, aa["axis"][0].get<double>(), aa["axis"][1].get<double>(),
                aa["axis"][2].get<double>(), aa["angle_deg"].get<double>(), s.transform.translation.x,
                s.transform.translation.y, s.transform.translation.z, s.transform.scale, s.rmse, s.fitness,
                s.iterations, s.stopped.c_str());
  return text;
}

/// The source transformed, as OBJ text: its points (and normals, turned), and its faces.
std::string alignedObj(const scene::PointCloud& source, const math::Similarity& x) {
  std::string out = "# orbit align: the source, transformed onto the target\n";
  char line[128];
  for (const math::Vec3& p : source.points) {
    const math::Vec3 q = math::apply(x, p);
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", q.x, q.y, q.z);
    out += line;
  }
  for (const math::Vec3& n : source.normals) {
    const math::Vec3 m = math::rotate(x.rotation, n);
    std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", m.x, m.y, m.z);
    out += line;
  }
  const bool normals = !source.normals.empty();
  for (std::size_t t = 0; t + 2 < source.triangles.size(); t += 3) {
    out += "f";
    for (int k = 0; k < 3; ++k) {
      const std::string i = std::to_string(source.triangles[t + std::size_t(k)] + 1);
      out += " " + (normals ? i + "//" + i : i);
    }
    out += "\n";
  }
  return out;
}

void printTimings(const Solved& s) {
  render::printTimings(s.stages);
  if (s.history.empty()) return;
  std::vector<double> posing, queries, solving;
  for (const align::Iteration& it : s.history) {
    posing.push_back(it.posingMs);
    queries.push_back(it.queryMs);
    solving.push_back(it.solveMs);
  }
  std::fprintf(stderr, "per iteration, medians (ms): posing %.2f, k-d tree queries %.2f, solve %.2f; %d iterations\n",
               render::median(posing), render::median(queries), render::median(solving), s.iterations);
}

}  // namespace

std::string runAlign(const AlignArgs& args) {
  if (args.method != "horn" && args.method != "icp" && args.method != "icp-plane")
    throw InputError("--method '" + args.method + "': expected horn, icp or icp-plane");
  if (args.posing && *args.posing != "gpu" && *args.posing != "cpu")
    throw InputError("--posing '" + *args.posing + "': expected gpu or cpu");
  base::noteInputFile(args.source);
  base::noteInputFile(args.target);
  if (!args.output.empty()) base::resolveOutput(args.output);  // before any work
  std::optional<IcpSettings> settings;                         // parsed before any work too
  if (args.method == "horn")
    refuseIcpOptions(args);
  else
    settings = icpSettings(args);
  // The target parsed on a second thread while this one parses the source.
  const auto start = base::Clock::now();
  PendingContext context = startContext(args);
  std::future<scene::PointCloud> pending =
      std::async(std::launch::async, [&args] { return scene::loadPointCloud(args.target); });
  std::optional<scene::PointCloud> loadedSource;
  try {
    loadedSource = scene::loadPointCloud(args.source);
  } catch (...) {
    pending.wait();  // the source's error wins; the thread is done before it is reported
    throw;
  }
  const scene::PointCloud source = std::move(*loadedSource);
  const scene::PointCloud target = pending.get();
  const double readMs = base::millisecondsSince(start);
  if (!args.output.empty()) base::resolveOutput(args.output);  // again: the inputs are known now
  Solved solved = settings ? solveIcp(args, *settings, source, target, context) : solveHorn(args, source, target);
  solved.stages.insert(solved.stages.begin(), {"reading the two files", readMs});
  if (args.timings) printTimings(solved);
  if (!args.output.empty()) base::writeTextOutput(args.output, alignedObj(source, solved.transform));
  return report(solved, source.points.size(), args.json);
}

}  // namespace orbit::cli
