// Seeded OMPL state space, objective, simplifier and planners (see seeded_ompl.hpp).
#include "robot/planning/seeded_ompl.hpp"

#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <string>

#include "robot/api/input_error.hpp"
#include "robot/planning/seeded_nearest.hpp"

namespace ab {
namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace {

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// A tree planner whose protected rng_ is reseeded and whose nearest-neighbour structure is the
// seeded GNAT (seeded_nearest.hpp), both right after construction. setup() keeps a structure
// already in nn_; the planners' setNearestNeighbors<NN>() would call setup() before the problem
// is set, which RRT# does not survive.
template <class P>
class WithSeed : public P {
 public:
  WithSeed(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
    this->nn_ = std::make_shared<SeededGnat<typename P::Motion*>>();
  }
};

class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
    tStart_ = std::make_shared<SeededGnat<Motion*>>();
    tGoal_ = std::make_shared<SeededGnat<Motion*>>();
  }
};

// LazyPRM* samples from the seeded space and has no RNG of its own. Its constructor binds the
// connection strategy to its nearest-neighbour structure; setNearestNeighbors<NN>() rebinds it
// (calling setup() only on a planner already set up) but, unlike the constructor, leaves the new
// structure without a distance function.
class SeededLazyPrmStar : public og::LazyPRMstar {
 public:
  explicit SeededLazyPrmStar(const ob::SpaceInformationPtr& si) : LazyPRMstar(si) {
    setNearestNeighbors<SeededGnat>();
    nn_->setDistanceFunction(
        [this](const Vertex a, const Vertex b) { return distanceFunction(a, b); });
  }
};

// FMT* draws its samples from the seeded space and has no RNG of its own.
class SeededFmt : public og::FMT {
 public:
  explicit SeededFmt(const ob::SpaceInformationPtr& si) : FMT(si) {
    nn_ = std::make_shared<SeededGnat<Motion*>>();
  }
};

// The settings shared by the RRT* family and RRT#.
template <class P>
ob::PlannerPtr rrtStarLike(const ob::SpaceInformationPtr& si, const PlannerParams& p,
                           std::uint32_t seed) {
  auto planner = std::make_shared<WithSeed<P>>(si, seed);
  planner->setGoalBias(p.goal_bias);
  planner->setRewireFactor(p.rewire_factor);
  if (p.range_m > 0.0) planner->setRange(p.range_m);
  return planner;
}

template <class P>
ob::PlannerPtr bitStarLike(const ob::SpaceInformationPtr& si, const PlannerParams& p) {
  auto planner = std::make_shared<P>(si);
  // BIT*'s vertices live in its ImplicitGraph (seeded_nearest.hpp for this specialization).
  planner->template setNearestNeighbors<SeededGnat>();
  planner->setRewireFactor(p.rewire_factor);
  planner->setSamplesPerBatch(static_cast<unsigned int>(p.batch_samples));
  return planner;
}

}  // namespace

PlanSeeds derivePlanSeeds(std::uint64_t seed) {
  Rng rng(seed);
  PlanSeeds s;
  s.planner = rng.seed32();
  s.samplers = rng.next();
  s.simplifier = rng.seed32();
  return s;
}

SeededPlaneSpace::SeededPlaneSpace(std::uint64_t sampler_seed)
    : RealVectorStateSpace(2), seeds_(sampler_seed) {}

ob::StateSamplerPtr SeededPlaneSpace::allocDefaultStateSampler() const {
  return std::make_shared<SeededSampler>(this, seeds_.seed32());
}

SeededPathLength::SeededPathLength(const ob::SpaceInformationPtr& si)
    : PathLengthOptimizationObjective(si) {
  setCostThreshold(ob::Cost(0.0));
}

ob::InformedSamplerPtr SeededPathLength::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& problem, unsigned int max_calls) const {
  return std::make_shared<ob::RejectionInfSampler>(problem, max_calls);
}

SeededSimplifier::SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed)
    : PathSimplifier(si) {
  rng_.setLocalSeed(seed);
}

ob::PlannerPtr makeSeededPlanner(const PlannerInfo& info, const ob::SpaceInformationPtr& si,
                                 const PlannerParams& p, std::uint32_t seed) {
  if (!info.deterministic) {
    std::string message(info.name);
    message += ": ";
    message += info.note;
    throw InputError("", 0, "planner.name", message);
  }
  const std::string_view n = info.name;
  if (n == "rrt") {
    auto planner = std::make_shared<WithSeed<og::RRT>>(si, seed);
    planner->setGoalBias(p.goal_bias);
    if (p.range_m > 0.0) planner->setRange(p.range_m);
    return planner;
  }
  if (n == "rrtconnect") {
    auto planner = std::make_shared<SeededRrtConnect>(si, seed);
    if (p.range_m > 0.0) planner->setRange(p.range_m);
    return planner;
  }
  if (n == "rrtstar") return rrtStarLike<og::RRTstar>(si, p, seed);
  if (n == "informedrrtstar") return rrtStarLike<og::InformedRRTstar>(si, p, seed);
  if (n == "rrtsharp") return rrtStarLike<og::RRTsharp>(si, p, seed);
  if (n == "bitstar") return bitStarLike<og::BITstar>(si, p);
  if (n == "abitstar") return bitStarLike<og::ABITstar>(si, p);
  if (n == "lazyprmstar") return std::make_shared<SeededLazyPrmStar>(si);
  if (n == "fmt") {
    auto planner = std::make_shared<SeededFmt>(si);
    planner->setNumSamples(static_cast<unsigned int>(p.fmt_samples));
    return planner;
  }
  std::string message(n);
  message += ": no factory for this planner";
  throw InputError("", 0, "planner.name", message);
}

}  // namespace ab
