// The nearest-neighbour structure every planner gets: OMPL's single-threaded GNAT with its pivot
// selection seeded, so the tree's shape is a function of the inserted data alone.
//
// Why: OMPL's GreedyKCenters picks each GNAT node's first pivot with an RNG seeded from OMPL's
// global seed generator, whose root seed is the wall clock (and whose later seeds depend on the
// order in which threads construct RNGs). Queries stay exact, but the tree's shape decides the
// order in which list() returns the data, and BIT*/ABIT* prune, re-queue and heap-order their
// vertices in that order: the same seed gave collision_checks 15508 in some processes and 15509
// in others. RRT*, RRT#, LazyPRM* and FMT* list and prune through the same structure.
#pragma once

// OMPL's GNAT header uses std::cout without including <iostream>: it goes first.
// clang-format off
#include <iostream>
// clang-format on

#include <ompl/datastructures/GreedyKCenters.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/informedtrees/bitstar/ImplicitGraph.h>

#include <cstdint>

namespace ab {

// GreedyKCenters whose protected RNG has a fixed seed. The pivots only balance the tree, so one
// constant for every structure is enough: what matters is that it is not the clock.
template <typename T>
class SeededKCenters : public ompl::GreedyKCenters<T> {
 public:
  static constexpr std::uint32_t kSeed = 0x9e3779b9u;
  SeededKCenters() { this->rng_.setLocalSeed(kSeed); }
};

// OMPL's default for a metric space and a single-threaded planner (SelfConfig's choice), with a
// seeded pivot selector. Default-constructible, as the planners' setNearestNeighbors<NN>()
// templates require; the assignment copies the seeded RNG (and the still empty distance
// function) into GNAT's GreedyKCenters member.
template <typename T>
class SeededGnat : public ompl::NearestNeighborsGNATNoThreadSafety<T> {
 public:
  SeededGnat() { this->pivotSelector_ = SeededKCenters<T>(); }
};

}  // namespace ab

// BIT* (and ABIT*, which inherits it) declare setNearestNeighbors<NN>() in their headers but
// define it only inside libompl, for no NN type: these specializations, defined in
// seeded_nearest.cpp, give them the seeded structure. Declared here, before any use.
template <>
void ompl::geometric::BITstar::setNearestNeighbors<ab::SeededGnat>();
template <>
void ompl::geometric::BITstar::ImplicitGraph::setNearestNeighbors<ab::SeededGnat>();
