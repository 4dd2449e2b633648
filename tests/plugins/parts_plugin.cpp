// A test plugin of the built-in stack's smaller parts: a path smoother "plugin_unchanged" that
// returns the planner's path as it is (its runs must give the bytes of planner.smoother: none)
// and an exploration strategy "plugin_frontier", written from the robot API's headers alone: the
// known free cell beside unknown space nearest to the robot in a straight line, skipping goals
// within min_distance_m of the robot or of an earlier goal (fail = 1: it throws instead).
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "robot/api/plugin_api.hpp"

namespace {

class Unchanged final : public ab::PathSmoother {
 public:
  ab::SmoothedPath smooth(const std::vector<Eigen::Vector2d>& path_m, std::uint64_t) override {
    return {path_m, 0};
  }
};

class NearestFrontierCell final : public ab::ExplorationStrategy {
 public:
  explicit NearestFrontierCell(const ab::ExplorationContext& k)
      : min_distance_m_(k.params.get("min_distance_m")), fail_(k.params.get("fail") != 0.0) {}

  ab::ExplorationGoal next(const ab::CellMap& map, const ab::Pose2& pose) override {
    if (fail_) throw std::runtime_error("the test strategy gave up");
    const ab::GridGeometry& g = map.geometry;
    const Eigen::Vector2d robot(pose.x_m, pose.y_m);
    ab::ExplorationGoal out;
    double best = std::numeric_limits<double>::infinity();
    for (int iy = 0; iy < g.height; ++iy)
      for (int ix = 0; ix < g.width; ++ix) {
        if (map.at(ix, iy) != ab::Cell::Free || !bordersUnknown(map, ix, iy)) continue;
        ++out.frontiers;
        const Eigen::Vector2d p(g.origin_x_m + (ix + 0.5) * g.resolution_m,
                                g.origin_y_m + (iy + 0.5) * g.resolution_m);
        if (tooNear(p, robot)) continue;
        const double d = (p - robot).norm();
        if (d < best) {
          best = d;
          out.goal_m = p;
        }
      }
    out.done = !std::isfinite(best);
    if (!out.done) earlier_.push_back(out.goal_m);
    return out;
  }

 private:
  static bool bordersUnknown(const ab::CellMap& map, int ix, int iy) {
    const ab::GridGeometry& g = map.geometry;
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& s : d)
      if (g.contains(ix + s[0], iy + s[1]) && map.at(ix + s[0], iy + s[1]) == ab::Cell::Unknown)
        return true;
    return false;
  }
  bool tooNear(const Eigen::Vector2d& p, const Eigen::Vector2d& robot) const {
    if ((p - robot).norm() < min_distance_m_) return true;
    for (const Eigen::Vector2d& e : earlier_)
      if ((p - e).norm() < min_distance_m_) return true;
    return false;
  }

  double min_distance_m_;
  bool fail_;
  std::vector<Eigen::Vector2d> earlier_;
};

}  // namespace

AISLEBENCH_PLUGIN("plugin-parts 1.0", [](ab::PluginRegistrar& r) {
  r.addSmoother({"plugin_unchanged",
                 "the planner's path as it is, rebuilt as a plugin (test)",
                 {},
                 [](const ab::SmootherContext&) { return std::make_unique<Unchanged>(); }});
  r.addExplorationStrategy(
      {"plugin_frontier",
       "the nearest free cell beside unknown space in a straight line (test)",
       {{"min_distance_m", "m", 1.0, 0.0, 10.0,
         "goals nearer than this to the robot or an earlier goal are skipped"},
        {"fail", "", 0.0, 0.0, 1.0, "1: throw instead of choosing"}},
       [](const ab::ExplorationContext& k) { return std::make_unique<NearestFrontierCell>(k); }});
})
