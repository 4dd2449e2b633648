// OMPL's state and motion checkers on the configuration-space grid (cspace.hpp rules), counting
// every check so planners can be budgeted and scored by collision checks.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include <cstdint>

#include "robot/geom/grid_map.hpp"

namespace ab {

struct CheckCounters {
  std::uint64_t states = 0;   // point checks
  std::uint64_t motions = 0;  // segment checks (each an exact cell traversal)
  std::uint64_t total() const { return states + motions; }
};

// States are 2-D RealVectorStateSpace states in world metres.
class GridStateChecker : public ompl::base::StateValidityChecker {
 public:
  GridStateChecker(const ompl::base::SpaceInformationPtr& si, const BinaryGrid& cspace,
                   CheckCounters& counters);
  bool isValid(const ompl::base::State* state) const override;

 private:
  const BinaryGrid& cspace_;
  CheckCounters& counters_;
};

// Motions are straight segments, valid iff every point is valid: no resolution parameter.
class GridMotionValidator : public ompl::base::MotionValidator {
 public:
  GridMotionValidator(const ompl::base::SpaceInformationPtr& si, const BinaryGrid& cspace,
                      CheckCounters& counters);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  bool check(const ompl::base::State* s1, const ompl::base::State* s2, double* last_t) const;
  const BinaryGrid& cspace_;
  CheckCounters& counters_;
};

}  // namespace ab
