// BIT*'s setNearestNeighbors<SeededGnat>() (see seeded_nearest.hpp): the same bodies as OMPL
// 1.5.2's own definitions in BITstar.cpp and bitstar/ImplicitGraph.cpp, for the seeded GNAT.
#include "robot/planning/seeded_nearest.hpp"

#include <ompl/util/Exception.h>

#include <memory>

template <>
void ompl::geometric::BITstar::setNearestNeighbors<ab::SeededGnat>() {
  // Once set up, the structures hold data; OMPL only warns there, a silent fallback would hide
  // a nondeterministic plan.
  if (Planner::setup_)
    throw ompl::Exception(getName(), "nearest-neighbour structure set after setup()");
  graphPtr_->setNearestNeighbors<ab::SeededGnat>();
}

template <>
void ompl::geometric::BITstar::ImplicitGraph::setNearestNeighbors<ab::SeededGnat>() {
  if (isSetup_)
    throw ompl::Exception("BITstar::ImplicitGraph", "nearest neighbours set after setup()");
  samples_ = std::make_shared<ab::SeededGnat<VertexPtr>>();
}
