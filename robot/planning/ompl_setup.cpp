// OMPL space information on a grid and path conversions (see ompl_setup.hpp).
#include "robot/planning/ompl_setup.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

#include "robot/planning/seeded_ompl.hpp"

namespace ab {
namespace ob = ompl::base;

ob::SpaceInformationPtr makeGridSpaceInformation(const BinaryGrid& cspace,
                                                 std::uint64_t sampler_seed,
                                                 CheckCounters& counters) {
  const GridGeometry& g = cspace.geometry;
  auto space = std::make_shared<SeededPlaneSpace>(sampler_seed);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_x_m);
  bounds.setLow(1, g.origin_y_m);
  bounds.setHigh(0, g.origin_x_m + g.width * g.resolution_m);
  bounds.setHigh(1, g.origin_y_m + g.height * g.resolution_m);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GridStateChecker>(si, cspace, counters));
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si, cspace, counters));
  si->setup();
  return si;
}

void setPosition(ob::State* state, const Eigen::Vector2d& p_m) {
  auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  v->values[0] = p_m.x();
  v->values[1] = p_m.y();
}

std::vector<Eigen::Vector2d> toPoints(const ompl::geometric::PathGeometric& path) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
    out.emplace_back(v->values[0], v->values[1]);
  }
  return out;
}

ompl::geometric::PathGeometric toOmplPath(const ob::SpaceInformationPtr& si,
                                          const std::vector<Eigen::Vector2d>& points) {
  ompl::geometric::PathGeometric path(si);
  ob::ScopedState<> state(si);
  for (const Eigen::Vector2d& p : points) {
    setPosition(state.get(), p);
    path.append(state.get());
  }
  return path;
}

}  // namespace ab
