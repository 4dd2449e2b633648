// Path smoothers (see smoothing.hpp).
#include "robot/planning/smoothing.hpp"

#include <cmath>

#include "robot/planning/cspace.hpp"
#include "robot/planning/ompl_setup.hpp"
#include "robot/planning/seeded_ompl.hpp"

namespace ab {

std::vector<Eigen::Vector2d> goalProgressSmooth(
    const std::vector<Eigen::Vector2d>& path,
    const std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)>& segment_free) {
  if (path.size() < 3) return path;
  const Eigen::Vector2d& goal = path.back();
  std::vector<Eigen::Vector2d> out{path.front()};
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const bool progress = (path[i] - goal).norm() < (out.back() - goal).norm();
    // Every kept segment is either an original one or checked here, so the result is valid.
    if (!progress && segment_free(out.back(), path[i + 1])) continue;
    out.push_back(path[i]);
  }
  out.push_back(goal);
  return out;
}

std::vector<Eigen::Vector2d> goalProgressSmooth(const BinaryGrid& cspace,
                                                const std::vector<Eigen::Vector2d>& path,
                                                const PlannerParams&, std::uint32_t,
                                                CheckCounters& counters) {
  return goalProgressSmooth(path, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    ++counters.motions;
    return segmentFreeWorld(cspace, a, b);
  });
}

std::vector<Eigen::Vector2d> shortcutSmooth(const BinaryGrid& cspace,
                                            const std::vector<Eigen::Vector2d>& path,
                                            const PlannerParams& params,
                                            std::uint32_t simplifier_seed,
                                            CheckCounters& counters) {
  if (path.size() < 3) return path;
  // The simplifier samples no states, so the sampler seed does not matter here.
  const auto si = makeGridSpaceInformation(cspace, simplifier_seed, counters);
  ompl::geometric::PathGeometric p = toOmplPath(si, path);
  SeededSimplifier simplifier(si, simplifier_seed);
  const auto steps = static_cast<unsigned int>(params.smoother_steps);
  // OMPL's automatic step count is the path's state count, so a raw RRT path of three
  // far-apart states would get three tries. Interpolated first (a state every 4 cells), the
  // shortcutter has states along every segment to cut between, and as many tries.
  const double spacing_m = 4.0 * cspace.geometry.resolution_m;
  p.interpolate(static_cast<unsigned int>(std::ceil(p.length() / spacing_m)) + 1);
  simplifier.reduceVertices(p, steps);
  simplifier.shortcutPath(p, steps);
  return toPoints(p);
}

std::vector<Eigen::Vector2d> bsplineSmooth(const BinaryGrid& cspace,
                                           const std::vector<Eigen::Vector2d>& path,
                                           const PlannerParams& params,
                                           std::uint32_t simplifier_seed, CheckCounters& counters) {
  if (path.size() < 3) return path;
  const auto si = makeGridSpaceInformation(cspace, simplifier_seed, counters);
  ompl::geometric::PathGeometric p = toOmplPath(si, path);
  SeededSimplifier simplifier(si, simplifier_seed);
  simplifier.smoothBSpline(p, static_cast<unsigned int>(params.bspline_steps));
  return toPoints(p);
}

}  // namespace ab
