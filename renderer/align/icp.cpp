#include "align/icp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "align/nearest.hpp"
#include "base/error.hpp"
#include "base/stopwatch.hpp"
#include "math/axis_angle.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/symmetric_eigen.hpp"

namespace orbit::align {
namespace {

using base::Clock;
const auto msSince = base::millisecondsSince;

struct Pair {
  std::size_t source, target;
  double distance2;  ///< in double, from the source point transformed on the CPU
};

/// The pairs of `transform` (nearest neighbours of the posed points, the far ones and the worst
/// `trim` dropped), with what it took.
struct Pairing {
  std::vector<Pair> pairs;
  double rmse = 0.0, fitness = 0.0;
  double posingMs = 0.0, queryMs = 0.0;
};

/// `moved[i]` = the transform of source[i] in double (a matrix product: a third of the
/// quaternion sandwich's work).
void moveAll(std::span<const math::Vec3> source, const math::Similarity& x, std::vector<math::Vec3>& moved) {
  const math::Mat3 m = x.scale * math::toMat3(x.rotation);
  moved.resize(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) moved[i] = m * source[i] + x.translation;
}

/// The pairs of `transform`; `posed` and `moved` are its source points, as the poser gives them
/// and in double.
Pairing pairUp(std::span<const math::Vec3> source, std::span<const math::Vec3> target, const NearestPoints& tree,
               std::span<const std::uint32_t> order, const math::Similarity& transform, const IcpOptions& options,
               const Poser& poser, std::vector<math::Vec3>& posed, std::vector<math::Vec3>& moved) {
  Pairing out;
  auto start = Clock::now();
  poser(transform, posed);
  out.posingMs = msSince(start);
  start = Clock::now();
  const double max2 = options.maxDistance * options.maxDistance;
  // The search a little past the limit (the tree and the posed points are floats); the limit
  // itself is applied to the distance in double, the same whoever posed.
  const std::vector<NearestPoints::Hit> hits = tree.nearest(posed, order, max2 * (1.0 + 1e-4));
  out.queryMs = msSince(start);
  moveAll(source, transform, moved);
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (!std::isfinite(hits[i].distance2)) continue;
    const math::Vec3 d = moved[i] - target[hits[i].index];
    const double d2 = glm::dot(d, d);
    if (d2 <= max2) out.pairs.push_back({i, hits[i].index, d2});
  }
  if (options.trim > 0.0 && !out.pairs.empty()) {
    const auto keep = out.pairs.size() - static_cast<std::size_t>(std::floor(options.trim * double(out.pairs.size())));
    // The worst dropped: a stable order (distance, then source index), the same on every run.
    std::stable_sort(out.pairs.begin(), out.pairs.end(),
                     [](const Pair& a, const Pair& b) { return a.distance2 < b.distance2; });
    out.pairs.resize(keep);
    std::sort(out.pairs.begin(), out.pairs.end(), [](const Pair& a, const Pair& b) { return a.source < b.source; });
  }
  double sum = 0.0;
  for (const Pair& p : out.pairs) sum += p.distance2;
  out.rmse = out.pairs.empty() ? 0.0 : std::sqrt(sum / double(out.pairs.size()));
  out.fitness = double(out.pairs.size()) / double(source.size());
  return out;
}

/// Point-to-point: Horn's solution from the pairs, the source points as they are (not posed).
math::Similarity solvePointToPoint(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
                                   const std::vector<Pair>& pairs, bool scale) {
  std::vector<math::Vec3> a, b;
  a.reserve(pairs.size());
  b.reserve(pairs.size());
  for (const Pair& p : pairs) {
    a.push_back(source[p.source]);
    b.push_back(target[p.target]);
  }
  return math::horn(a, b, {}, {scale});
}

/// Point-to-plane: min Σ ((ΔR p + τ - q)·n)² over a small rotation ω and a translation τ, with
/// ΔR p ≈ p + ω × p: the normal equations of rows [p × n, n] and residuals (p - q)·n, solved
/// through the eigen-decomposition (directions the pairs do not constrain, as for a plane seen
/// alone, are left still); then ΔR = exp(ω) exactly, a unit quaternion, composed after `current`.
math::Similarity solvePointToPlane(std::span<const math::Vec3> moved, std::span<const math::Vec3> target,
                                   std::span<const math::Vec3> normals, const std::vector<Pair>& pairs,
                                   const math::Similarity& current) {
  // About the pairs' centroid c (better conditioned than the world's origin for clouds far from
  // it): p' = c + ΔR (p - c) + τ. Targets whose normal is unknown (zero) take no part.
  math::Vec3 centre(0.0);
  std::size_t used = 0;
  for (const Pair& pair : pairs)
    if (glm::dot(normals[pair.target], normals[pair.target]) > 0.5) centre += moved[pair.source], ++used;
  if (used < 6) throw InputError("fewer than 6 pairs with target normals");
  centre /= double(used);
  math::SquareMatrix<6> ata{};
  std::array<double, 6> atb{};
  for (const Pair& pair : pairs) {
    const math::Vec3 n = normals[pair.target];
    if (glm::dot(n, n) <= 0.5) continue;
    const math::Vec3 p = moved[pair.source], q = target[pair.target];
    const math::Vec3 c = glm::cross(p - centre, n);
    const double row[6] = {c.x, c.y, c.z, n.x, n.y, n.z};
    const double r = glm::dot(p - q, n);
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) ata[i][j] += row[i] * row[j];
      atb[i] -= row[i] * r;
    }
  }
  const math::SymmetricEigen<6> e = math::symmetricEigen(ata);
  std::array<double, 6> x{};
  for (int k = 0; k < 6; ++k) {
    if (!(e.values[k] > 1e-12 * e.values[0])) continue;
    double along = 0.0;
    for (int i = 0; i < 6; ++i) along += e.vectors[k][i] * atb[i];
    for (int i = 0; i < 6; ++i) x[i] += along / e.values[k] * e.vectors[k][i];
  }
  math::Similarity step;
  step.rotation = math::normalize(math::toQuat(math::RotationVector{math::Vec3(x[0], x[1], x[2])}));
  step.translation = centre - math::rotate(step.rotation, centre) + math::Vec3(x[3], x[4], x[5]);
  return math::compose(step, current);
}

void checkOptions(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
                  std::span<const math::Vec3> normals, const IcpOptions& o) {
  if (source.size() >= (std::size_t{1} << 32) || target.size() >= (std::size_t{1} << 32))
    throw InputError("ICP takes fewer than 2^32 points a set");
  for (const auto* set : {&source, &target})
    for (const math::Vec3& p : *set)
      if (!(std::abs(p.x) <= 3.4e38 && std::abs(p.y) <= 3.4e38 && std::abs(p.z) <= 3.4e38))
        throw InputError("ICP works in float: a coordinate is not finite or past 3.4e38");
  if (source.size() < 3 || target.size() < 3)
    throw InputError("ICP needs at least 3 source and 3 target points, got " + std::to_string(source.size()) + " and " +
                     std::to_string(target.size()));
  if (!(o.trim >= 0.0 && o.trim < 1.0)) throw InputError("--trim must be in [0, 1)");
  if (!(o.maxDistance > 0.0)) throw InputError("--max-distance must be positive");
  if (o.criteria.maxIterations < 1) throw InputError("--max-iterations must be at least 1");
  if (o.method == Method::PointToPlane) {
    if (o.scale) throw InputError("--scale: point-to-plane ICP solves for a rotation and a translation only");
    if (normals.size() != target.size())
      throw InputError(
          "point-to-plane ICP needs the target's normals (an OBJ with faces or vn, x y z nx ny nz lines, or "
          "--estimate-normals K)");
  }
}

}  // namespace

struct IcpRun::State {
  std::span<const math::Vec3> source, target, normals;
  IcpOptions options;
  Poser poser;
  std::unique_ptr<const NearestPoints> tree;
  std::vector<std::uint32_t> order;      // the source's spatial order (a rigid motion keeps it)
  std::vector<math::Vec3> posed, moved;  // the source under the current transform: posed, in double
  Pairing now;
  double rounding = 0.0;  // below this an RMSE is rounding: a trillionth of the target's size
  State(std::span<const math::Vec3> s, std::span<const math::Vec3> t, std::span<const math::Vec3> n,
        const IcpOptions& o, Poser p, std::unique_ptr<const NearestPoints> built)
      : source(s),
        target(t),
        normals(n),
        options(o),
        poser(std::move(p)),
        tree(built ? std::move(built) : std::make_unique<const NearestPoints>(t)),
        order(spatialOrder(s)),
        posed(s.size()) {
    math::Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const math::Vec3& q : t) lo = glm::min(lo, q), hi = glm::max(hi, q);
    rounding = 1e-12 * glm::length(hi - lo);
  }
  Pairing pair(const math::Similarity& x) {
    return pairUp(source, target, *tree, order, x, options, poser, posed, moved);
  }
};

IcpRun::IcpRun(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
               std::span<const math::Vec3> targetNormals, const IcpOptions& options, Poser poser,
               std::unique_ptr<const NearestPoints> tree) {
  checkOptions(source, target, targetNormals, options);
  if (tree && tree->size() != target.size())
    throw std::invalid_argument("IcpRun: the k-d tree given is not one of the target's points");
  auto start = Clock::now();
  state_ = std::make_unique<State>(source, target, targetNormals, options, std::move(poser), std::move(tree));
  result_.setUpMs = msSince(start);
  start = Clock::now();
  result_.transform = options.initial;
  state_->now = state_->pair(result_.transform);
  result_.firstPairingMs = msSince(start);
  result_.rmse = state_->now.rmse;
  result_.fitness = state_->now.fitness;
}

IcpRun::~IcpRun() = default;

bool IcpRun::step(const IterationObserver& observer) {
  if (stopped()) return false;
  State& s = *state_;
  const std::size_t needed = s.options.method == Method::PointToPlane ? 6 : 3;
  if (s.now.pairs.size() < needed) {
    result_.stopped = "too few pairs";
    return false;
  }
  const auto start = Clock::now();
  math::Similarity next;
  try {
    next = s.options.method == Method::PointToPoint
               ? solvePointToPoint(s.source, s.target, s.now.pairs, s.options.scale)
               : solvePointToPlane(s.moved, s.target, s.normals, s.now.pairs, result_.transform);
  } catch (const InputError& e) {  // the pairs have collapsed onto a line or a point, or worse
    result_.stopped = std::string("degenerate pairs: ") + e.what();
    return false;
  }
  const Iteration it{s.now.rmse, s.now.fitness, s.now.pairs.size(), s.now.posingMs, s.now.queryMs, msSince(start)};
  result_.history.push_back(it);
  result_.transform = next;
  ++result_.iterations;
  Pairing after = s.pair(result_.transform);
  if (observer) observer(result_.iterations, it);
  const bool still =
      std::abs(after.rmse - s.now.rmse) <= std::max(s.options.criteria.relativeRmse * after.rmse, s.rounding) &&
      std::abs(after.fitness - s.now.fitness) <= s.options.criteria.relativeFitness;
  s.now = std::move(after);
  result_.rmse = s.now.rmse;
  result_.fitness = s.now.fitness;
  if (still)
    result_.stopped = "converged";
  else if (result_.iterations >= s.options.criteria.maxIterations)
    result_.stopped = "maximum iterations";
  return true;
}

IcpResult icp(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
              std::span<const math::Vec3> targetNormals, const IcpOptions& options, const Poser& poser,
              const IterationObserver& observer, std::unique_ptr<const NearestPoints> tree) {
  IcpRun run(source, target, targetNormals, options, poser, std::move(tree));
  while (run.step(observer)) {
  }
  return run.result();
}

Poser cpuPoser(std::span<const math::Vec3> source) {
  return [source](const math::Similarity& x, std::vector<math::Vec3>& out) {
    out.resize(source.size());
    for (std::size_t i = 0; i < source.size(); ++i) out[i] = math::apply(x, source[i]);
  };
}

}  // namespace orbit::align
