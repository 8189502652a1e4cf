#pragma once
// Iterative closest point, as Open3D's pipelines/registration has it, from the steps of
// registration: each iteration the source is posed by the current transform (by `Poser`: the
// GPU's compute pass in `orbit align`, or the CPU's float path); each posed point is paired with
// its nearest target point (align/correspondences.hpp); the pairs are filtered by the maximum
// distance and the trim (align/correspondence_filter.hpp); their RMSE and fitness are measured,
// and the estimation (align/estimation.hpp: point-to-point or point-to-plane) solves the next
// transform from them. The posed points only choose the pairs: distances and the solve use the
// source points themselves in double. It stops when the fit has settled or after maxIterations
// solves (align/convergence.hpp).
//
// Convention (docs/design.md): the transform maps SOURCE onto TARGET, target ≈ s·R·source + t.

#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "align/convergence.hpp"
#include "align/estimation.hpp"
#include "align/nearest.hpp"
#include "math/horn.hpp"
#include "math/types.hpp"

namespace orbit::align {

struct IcpOptions {
  Method method = Method::PointToPoint;
  math::Similarity initial;                                      ///< the first guess
  double maxDistance = std::numeric_limits<double>::infinity();  ///< pairs farther are dropped
  double trim = 0.0;   ///< in [0, 1): the fraction of the worst remaining pairs dropped
  bool scale = false;  ///< point-to-point only: solve for a uniform scale too
  Criteria criteria;
};

/// What one iteration measured: the pairs of the transform it started from, and its time.
struct Iteration {
  double rmse = 0.0;
  double fitness = 0.0;  ///< pairs kept / source points
  std::size_t pairs = 0;
  double posingMs = 0.0, queryMs = 0.0, solveMs = 0.0;
};

struct IcpResult {
  math::Similarity transform;
  double rmse = 0.0;     ///< of the pairs of the final transform
  double fitness = 0.0;  ///< their share of the source points
  int iterations = 0;    ///< transforms solved
  std::string stopped;   ///< "converged", "maximum iterations", "too few pairs" (fewer than the
                         ///< estimation's minimumPairs() pass the filter) or "degenerate pairs: why"
  std::vector<Iteration> history;
  double setUpMs = 0.0;         ///< the k-d tree (unless it came built) and the source's spatial order
  double firstPairingMs = 0.0;  ///< pairing the initial guess (posing and queries)
};

/// Writes the source points posed by `transform` into `out` (resized to the source's count); in
/// float precision or better.
using Poser = std::function<void(const math::Similarity& transform, std::vector<math::Vec3>& out)>;

/// Called after each iteration (a progress line).
using IterationObserver = std::function<void(int iteration, const Iteration&)>;

/// ICP one iteration at a time (the viewer steps it with a key): the same iterations icp() runs.
/// The spans must outlive it. Throws as icp() does.
class IcpRun {
 public:
  /// `tree`, if given, is NearestPoints(target) made beforehand (on a thread of its own while
  /// the GPU is set up); without it the run builds its own.
  IcpRun(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
         std::span<const math::Vec3> targetNormals, const IcpOptions& options, Poser poser,
         std::unique_ptr<const NearestPoints> tree = nullptr);
  ~IcpRun();
  IcpRun(const IcpRun&) = delete;
  IcpRun& operator=(const IcpRun&) = delete;

  /// Solves one more transform from the current pairs, pairs again, and checks the criteria.
  /// Returns false (and does nothing) once it has stopped.
  bool step(const IterationObserver& observer = {});
  bool stopped() const { return !result_.stopped.empty(); }
  /// The transform so far, with the RMSE and fitness of its pairs; `stopped` empty while running.
  const IcpResult& result() const { return result_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  IcpResult result_;
};

/// Registers `source` onto `target`. `targetNormals` (unit, one per target point) are needed for
/// point-to-plane. Throws OptionError (align/option_error.hpp) for bad options (trim outside
/// [0, 1), a max distance that is not positive, fewer than 1 iteration, scale with point-to-plane,
/// no normals for point-to-plane) and InputError for bad point sets (fewer than 3 points, a
/// coordinate past float's range).
IcpResult icp(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
              std::span<const math::Vec3> targetNormals, const IcpOptions& options, const Poser& poser,
              const IterationObserver& observer = {}, std::unique_ptr<const NearestPoints> tree = nullptr);

/// The CPU's double-precision poser of `source` (the reference the GPU is checked against uses
/// float; this one is for callers that have no GPU at hand).
Poser cpuPoser(std::span<const math::Vec3> source);

}  // namespace orbit::align
