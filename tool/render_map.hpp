// The map pictures of `aislebench render`: the robot's built map beside the true map and their
// disagreement, and the frontiers of the built map with the exploration goals in order.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <ostream>
#include <span>

#include "robot/geom/grid_map.hpp"
#include "robot/mapping/cell_map.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::cli {

// Three panels of the floor, each under its title and legend: the built map (free white,
// occupied black, unknown grey), the true map on the same grid, and their disagreement
// (agreeing cells as in the built map, false obstacles red, missed obstacles blue, unobserved
// grey). `truth` must have the built map's geometry.
cv::Mat drawBuiltVsTrue(const World& world, const CellMap& built, const BinaryGrid& truth);

// The built map with its frontier cells, the centroids of the frontier clusters of at least
// `min_cluster_cells` (crosses) and the exploration goals numbered 1, 2, ... joined in order.
cv::Mat drawFrontiers(const World& world, const CellMap& built,
                      std::span<const Eigen::Vector2d> goals_m, int min_cluster_cells);

// Writes DIR/map_built_vs_true.png and DIR/frontiers.png when the trace has a built map;
// otherwise writes a one-line note to `notes` saying which pictures were skipped and why.
void writeMapPictures(const Scenario& scenario, const EpisodeTrace& trace,
                      const std::filesystem::path& dir, std::ostream& notes);

}  // namespace ab::cli
