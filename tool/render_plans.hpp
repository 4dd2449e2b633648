// The plan pictures of `aislebench render`: each plan on the configuration space it was made in,
// with the planner's tree or roadmap, the raw, smoothed and exact shortest paths; and all plans
// of the episode overlaid on one floor.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <ostream>
#include <span>
#include <string>

#include "robot/geom/grid_map.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::cli {

// The space a plan was made in: the obstacle map and its inflation by the footprint radius
// plus the planner's margin (the configuration space the planner's checks used).
struct PlanSpace {
  BinaryGrid obstacles;
  BinaryGrid cspace;
};

// The true map of the store rasterised on `geometry`, inflated by robot.base.footprint_radius_m
// + planner.margin_m. Until the trace records the map each plan was made on, every plan is
// drawn on this one.
PlanSpace trueMapSpace(const Scenario& scenario, const GridGeometry& geometry);

// Smoothed path length / exact shortest length (the CSV's path_ratio for one plan); NaN when
// the plan was not solved or has no exact reference.
double planPathRatio(const PlanResult& plan);

// "plan 3 | explore | t 12.4 s | rrtconnect | path_ratio 1.083 (5.420 m / 5.005 m)", or with
// "not solved: <status>" in place of the ratio.
std::string planTitle(const PlanTrace& plan, int number, const std::string& planner);

// One plan on its space: obstacles dark grey, inflation light grey, free white; the tree or
// roadmap edges thin; the exact shortest (green, wide), raw (orange) and smoothed (blue) paths.
cv::Mat drawPlan(const World& world, const PlanSpace& space, const PlanTrace& plan, int number,
                 const std::string& planner);

// Every plan's smoothed and exact shortest paths on one floor, each numbered at its goal.
cv::Mat drawPlansOverlay(const World& world, const PlanSpace& space,
                         std::span<const PlanTrace> plans, const std::string& planner);

// Writes DIR/plan_001.png ... (numbered from 1 in the order made) and DIR/plans_all.png when
// the trace has plans; otherwise a one-line note to `notes` saying why they were skipped.
void writePlanPictures(const Scenario& scenario, const EpisodeTrace& trace,
                       const std::filesystem::path& dir, std::ostream& notes);

}  // namespace ab::cli
