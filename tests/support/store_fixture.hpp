// The reference project's store built in code, with a robot parked in an aisle: a fixture for the
// simulator's tests and benchmarks that does not depend on the YAML loader.
#pragma once

#include <string>

#include "sim/scenario/scenario.hpp"

namespace ab {

// Walls, the 8 shelf units and the table of the reference project's store; no blocks or items.
inline World referenceStoreGeometry() {
  World w;
  auto box = [](const std::string& name, double cx, double cy, double sx, double sy) {
    BoxObstacle b;
    b.name = name;
    b.center_m = {cx, cy};
    b.size_m = {sx, sy};
    b.height_m = 7.0;
    return b;
  };
  w.walls = {box("wall_x_min", -15.0, -0.24, 0.5, 16.1), box("wall_x_max", 14.5, -0.24, 0.5, 16.1),
             box("wall_y_max", -0.25, 7.57, 29.0, 0.5), box("wall_y_min", -0.25, -8.05, 29.0, 0.5)};
  const double shelf_y[8] = {-7.29, -4.20, -3.70, -0.25, 0.25, 3.70, 4.20, 7.29};
  for (int i = 0; i < 8; ++i) {
    ShelfUnit s;
    s.name = "shelf_" + std::to_string(i);
    s.center_m = {4.0, shelf_y[i]};
    s.size_m = {15.0, 0.5};
    s.front_yaw_rad = 0.0;  // not used by the simulator
    s.board_heights_m = {0.5, 1.0};
    w.shelves.push_back(s);
  }
  BoxObstacle table = box("table", -13.74, 0.0, 0.5, 5.0);
  table.height_m = 1.0;
  w.tables.push_back(table);
  return w;
}

// A scenario in that store with the robot at (-5, 0) facing +x, and its episode set-up.
inline Scenario referenceStoreScenario() {
  Scenario s;
  s.name = "sim-fixture";
  s.world = referenceStoreGeometry();
  s.robot.start = {-5.0, 0.0, 0.0};
  return s;
}

inline EpisodeSetup fixtureSetup(const Scenario& s, std::uint64_t seed) {
  EpisodeSetup e;
  e.seed = seed;
  e.robot = s.robot;
  return e;
}

}  // namespace ab
