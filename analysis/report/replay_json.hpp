// One episode's replay as the JSON the report page animates: the store plan (walls, shelves,
// tables, true blocks), the waypoint route or the planned and smoothed paths, and per frame the
// true and believed pose, lidar ranges, arm and grasp state, the basket count, the map
// snapshots growing and the blocks the camera has mapped, with the event timeline.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/episode/episode.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// `blocks`: the episode's blocks (drawEpisodeSetup); `trace`: runEpisode(..., keep_trace=true).
nlohmann::json replayJson(const Scenario& scenario, const EpisodeRow& row,
                          const std::vector<Block>& blocks, const EpisodeTrace& trace);

// The cell codes of a map (0 free, 1 occupied, 2 unknown) run-length encoded as
// "<code><count>" tokens ("2120 0 5 ..." as "2:120,0:5"): maps are large uniform regions.
std::string runLengthCells(const CellMap& map);

// The route a waypoint mission drives, in the world frame: the scenario's waypoints (odometry
// frame) composed with the episode's true start pose; empty for other missions.
std::vector<Eigen::Vector2d> routeWorld(const Scenario& scenario, const Pose2& true_start);

}  // namespace ab
