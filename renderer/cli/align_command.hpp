#pragma once
// `orbit align SOURCE TARGET`: registration (docs/design.md: target ≈ s·R·source + t). SOURCE and
// TARGET are OBJ files or text point files (scene/point_cloud.hpp). `--method horn` pairs the
// points by index and solves once (math/horn.hpp); `icp` and `icp-plane` iterate
// (align/icp.hpp), posing the source on the GPU each iteration (`--posing cpu`: the CPU's float
// path, the reference). Prints the rotation in every form `orbit rotation` prints, the
// translation, the scale, RMSE, fitness, iterations and why it stopped: as lines, or as JSON
// with --json. `-o aligned.obj` writes the source transformed (its faces kept), atomically.

#include <optional>
#include <string>

namespace orbit::cli {

struct AlignArgs {
  std::string source, target;
  std::string method = "icp";                  ///< horn, icp or icp-plane
  std::optional<std::string> init;             ///< a rotation SPEC (orbit rotation's forms)
  std::optional<std::string> initTranslation;  ///< x,y,z
  std::optional<std::string> maxDistance;
  std::optional<std::string> maxIterations;    ///< default 30
  std::optional<std::string> trim;             ///< default 0
  std::optional<std::string> relativeRmse;     ///< default 1e-6
  std::optional<std::string> estimateNormals;  ///< icp-plane: K, the target's normals from K neighbours
  bool scale = false;
  std::string output;  ///< empty: none
  bool json = false;
  bool quiet = false;                 ///< no progress line
  bool timings = false;               ///< per-iteration medians on stderr
  std::optional<std::string> posing;  ///< gpu (default) or cpu
  std::optional<std::string> device;
};

/// Runs it (writing -o's file) and returns what it prints. Throws InputError for bad input.
std::string runAlign(const AlignArgs& args);

}  // namespace orbit::cli
