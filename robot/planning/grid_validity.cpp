// OMPL checkers on the configuration-space grid (see grid_validity.hpp).
#include "robot/planning/grid_validity.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "robot/planning/cspace.hpp"

namespace ab {
namespace {

Eigen::Vector2d position(const ompl::base::State* s) {
  const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

}  // namespace

GridStateChecker::GridStateChecker(const ompl::base::SpaceInformationPtr& si,
                                   const BinaryGrid& cspace, CheckCounters& counters)
    : ompl::base::StateValidityChecker(si), cspace_(cspace), counters_(counters) {}

bool GridStateChecker::isValid(const ompl::base::State* state) const {
  ++counters_.states;
  return pointFreeWorld(cspace_, position(state));
}

GridMotionValidator::GridMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                         const BinaryGrid& cspace, CheckCounters& counters)
    : ompl::base::MotionValidator(si), cspace_(cspace), counters_(counters) {}

bool GridMotionValidator::check(const ompl::base::State* s1, const ompl::base::State* s2,
                                double* last_t) const {
  ++counters_.motions;
  const GridGeometry& g = cspace_.geometry;
  const bool ok = segmentFree(cspace_, toGrid(g, position(s1)), toGrid(g, position(s2)), last_t);
  if (ok)
    ++valid_;
  else
    ++invalid_;
  return ok;
}

bool GridMotionValidator::checkMotion(const ompl::base::State* s1,
                                      const ompl::base::State* s2) const {
  return check(s1, s2, nullptr);
}

bool GridMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                      std::pair<ompl::base::State*, double>& last_valid) const {
  double t = 1.0;
  const bool ok = check(s1, s2, &t);
  if (!ok) {
    last_valid.second = t;
    if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
  }
  return ok;
}

}  // namespace ab
