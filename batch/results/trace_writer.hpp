// --trace output: per episode DIR/c<config>_e<episode>_truth.tum and _odom.tum in the TUM
// format (`timestamp tx ty tz qx qy qz qw`, what evo reads unchanged) and _events.txt.
#pragma once

#include <string>
#include <vector>

#include "robot/geom/pose2.hpp"
#include "sim/episode/episode.hpp"

namespace ab {

// The TUM text of a planar trajectory: one "# timestamp tx ty tz qx qy qz qw" comment line,
// then one line per pose with tz = 0 and the quaternion of a rotation by yaw about z.
std::string tumText(const std::vector<StampedPose2>& poses);

// The file name stem "c<config>_e<episode>" shared by an episode's trace files.
std::string traceStem(int config, int episode);

// Writes the three files of one episode into `dir` (which must exist), each atomically.
void writeEpisodeTrace(const std::string& dir, int config, int episode, const EpisodeTrace& trace);

}  // namespace ab
