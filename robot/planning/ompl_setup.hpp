// The OMPL space information for planning on a configuration-space grid: seeded plane space
// bounded by the grid, counting grid checkers, and conversions between OMPL paths and points.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/geom/grid_map.hpp"
#include "robot/planning/grid_validity.hpp"

namespace ab {

// `cspace` and `counters` must outlive the returned object (the checkers keep references).
ompl::base::SpaceInformationPtr makeGridSpaceInformation(const BinaryGrid& cspace,
                                                         std::uint64_t sampler_seed,
                                                         CheckCounters& counters);

std::vector<Eigen::Vector2d> toPoints(const ompl::geometric::PathGeometric& path);
ompl::geometric::PathGeometric toOmplPath(const ompl::base::SpaceInformationPtr& si,
                                          const std::vector<Eigen::Vector2d>& points);
void setPosition(ompl::base::State* state, const Eigen::Vector2d& p_m);

}  // namespace ab
