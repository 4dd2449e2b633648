// OMPL objects whose random numbers all come from explicit per-plan seeds (every planner, sampler and simplifier RNG seeded locally):
// the plane state space seeds every sampler it allocates, the path-length objective hands out
// informed samplers built on those samplers, and planners and simplifier seed their own RNGs.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>

#include <cstdint>
#include <memory>

#include "robot/planning/planner_params.hpp"
#include "robot/planning/planner_registry.hpp"
#include "robot/rng/rng.hpp"

namespace ab {

// The seeds of one plan, drawn in this order from ab::Rng(seed).
struct PlanSeeds {
  std::uint32_t planner = 0;     // the planner's own rng_ (goal bias, ...)
  std::uint64_t samplers = 0;    // the state space's sampler seed stream
  std::uint32_t simplifier = 0;  // PathSimplifier's rng_
};
PlanSeeds derivePlanSeeds(std::uint64_t seed);

// R² in metres. Every sampler it allocates (for planners, valid-state samplers and the base
// samplers inside OMPL's informed samplers, which call allocDefaultStateSampler directly) gets
// the next seed of its own stream, so the sequence depends only on allocation order.
class SeededPlaneSpace : public ompl::base::RealVectorStateSpace {
 public:
  explicit SeededPlaneSpace(std::uint64_t sampler_seed);
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;

 private:
  mutable Rng seeds_;  // per-plan state: one space belongs to one plan on one thread
};

// Path length; informed samplers are OMPL's RejectionInfSampler, whose only randomness is its
// base sampler from the seeded space (PathLengthDirectInfSampler keeps a private, unseedable
// RNG). The cost threshold is 0, so optimising planners use their whole budget.
class SeededPathLength : public ompl::base::PathLengthOptimizationObjective {
 public:
  explicit SeededPathLength(const ompl::base::SpaceInformationPtr& si);
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_calls) const override;
};

class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed);
};

// The planner named by `info`, seeded and configured from `params`. Throws ab::InputError for
// a planner that cannot be made deterministic.
ompl::base::PlannerPtr makeSeededPlanner(const PlannerInfo& info,
                                         const ompl::base::SpaceInformationPtr& si,
                                         const PlannerParams& params, std::uint32_t seed);

}  // namespace ab
