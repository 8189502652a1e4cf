#include "align/icp.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "align/correspondence_filter.hpp"
#include "align/correspondences.hpp"
#include "align/option_error.hpp"
#include "base/error.hpp"
#include "base/stopwatch.hpp"

namespace orbit::align {
namespace {

using base::Clock;
const auto msSince = base::millisecondsSince;

/// The pairs of one transform (searched and filtered), their fit, and what finding them took.
struct Pairing {
  Correspondences pairs;
  Fit fit;
  double posingMs = 0.0, queryMs = 0.0;
};

void checkPointSets(std::span<const math::Vec3> source, std::span<const math::Vec3> target) {
  if (source.size() >= (std::size_t{1} << 32) || target.size() >= (std::size_t{1} << 32))
    throw InputError("ICP takes fewer than 2^32 points a set");
  for (const auto* set : {&source, &target})
    for (const math::Vec3& p : *set)
      if (!(std::abs(p.x) <= 3.4e38 && std::abs(p.y) <= 3.4e38 && std::abs(p.z) <= 3.4e38))
        throw InputError("ICP works in float: a coordinate is not finite or past 3.4e38");
  if (source.size() < 3 || target.size() < 3)
    throw InputError("ICP needs at least 3 source and 3 target points, got " + std::to_string(source.size()) + " and " +
                     std::to_string(target.size()));
}

/// The estimation the options name, once the point sets and the options are checked.
std::unique_ptr<const TransformationEstimation> checkedEstimation(std::span<const math::Vec3> source,
                                                                  std::span<const math::Vec3> target,
                                                                  std::span<const math::Vec3> normals,
                                                                  const IcpOptions& o) {
  checkPointSets(source, target);
  checkFilter({o.maxDistance, o.trim});
  if (o.criteria.maxIterations < 1) throw OptionError(Option::MaxIterations, "must be at least 1");
  return makeEstimation(o.method, o.scale, normals, target.size());
}

}  // namespace

struct IcpRun::State {
  std::span<const math::Vec3> source, target;
  CorrespondenceFilter filter;
  Criteria criteria;
  std::unique_ptr<const TransformationEstimation> estimation;
  Poser poser;
  std::unique_ptr<const NearestPoints> tree;
  std::vector<std::uint32_t> order;      // the source's spatial order (a rigid motion keeps it)
  std::vector<math::Vec3> posed, moved;  // the source under the current transform: posed, in double
  Pairing now, next;                     // the current transform's pairs; room for the next one's
  double rounding;                       // below this an RMSE is rounding
  State(std::span<const math::Vec3> s, std::span<const math::Vec3> t, const IcpOptions& o,
        std::unique_ptr<const TransformationEstimation> e, Poser p, std::unique_ptr<const NearestPoints> built)
      : source(s),
        target(t),
        filter{o.maxDistance, o.trim},
        criteria(o.criteria),
        estimation(std::move(e)),
        poser(std::move(p)),
        tree(built ? std::move(built) : std::make_unique<const NearestPoints>(t)),
        order(spatialOrder(s)),
        posed(s.size()),
        rounding(roundingRmse(t)) {}

  /// Into `out`: the pairs of `x` and their fit; leaves `moved` the source under `x`.
  void pair(const math::Similarity& x, Pairing& out) {
    auto start = Clock::now();
    poser(x, posed);
    out.posingMs = msSince(start);
    transformPoints(source, x, moved);
    start = Clock::now();
    searchCorrespondences(*tree, target, {posed, moved, order}, searchLimit2(filter), out.pairs);
    out.queryMs = msSince(start);
    filterCorrespondences(out.pairs, filter);
    out.fit = {estimation->rmse(out.pairs), double(out.pairs.size()) / double(source.size())};
  }
};

IcpRun::IcpRun(std::span<const math::Vec3> source, std::span<const math::Vec3> target,
               std::span<const math::Vec3> targetNormals, const IcpOptions& options, Poser poser,
               std::unique_ptr<const NearestPoints> tree) {
  std::unique_ptr<const TransformationEstimation> estimation =
      checkedEstimation(source, target, targetNormals, options);
  if (tree && tree->size() != target.size())
    throw std::invalid_argument("IcpRun: the k-d tree given is not one of the target's points");
  auto start = Clock::now();
  state_ = std::make_unique<State>(source, target, options, std::move(estimation), std::move(poser), std::move(tree));
  result_.setUpMs = msSince(start);
  start = Clock::now();
  result_.transform = options.initial;
  state_->pair(result_.transform, state_->now);
  result_.firstPairingMs = msSince(start);
  result_.rmse = state_->now.fit.rmse;
  result_.fitness = state_->now.fit.fitness;
}

IcpRun::~IcpRun() = default;

bool IcpRun::step(const IterationObserver& observer) {
  if (stopped()) return false;
  State& s = *state_;
  if (s.now.pairs.size() < s.estimation->minimumPairs()) {
    result_.stopped = "too few pairs";
    return false;
  }
  const auto start = Clock::now();
  math::Similarity next;
  try {
    next = s.estimation->estimate({s.source, s.moved, s.target}, s.now.pairs, result_.transform);
  } catch (const InputError& e) {  // the pairs have collapsed onto a line or a point, or worse
    result_.stopped = std::string("degenerate pairs: ") + e.what();
    return false;
  }
  const Iteration it{s.now.fit.rmse, s.now.fit.fitness, s.now.pairs.size(),
                     s.now.posingMs, s.now.queryMs,     msSince(start)};
  result_.history.push_back(it);
  result_.transform = next;
  ++result_.iterations;
  s.pair(result_.transform, s.next);
  if (observer) observer(result_.iterations, it);
  const bool still = settled(s.now.fit, s.next.fit, s.criteria, s.rounding);
  std::swap(s.now, s.next);
  result_.rmse = s.now.fit.rmse;
  result_.fitness = s.now.fit.fitness;
  if (still)
    result_.stopped = "converged";
  else if (result_.iterations >= s.criteria.maxIterations)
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
