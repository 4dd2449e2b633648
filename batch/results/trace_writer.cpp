// TUM trajectory and event files for --trace; see trace_writer.hpp.
#include "batch/results/trace_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "batch/results/file_io.hpp"

namespace ab {

std::string tumText(const std::vector<StampedPose2>& poses) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  char buf[256];
  for (const StampedPose2& p : poses) {
    const double half = 0.5 * p.pose.yaw_rad;
    // Fixed digits: nanosecond time stamps, sub-micrometre positions; evo parses any floats.
    std::snprintf(buf, sizeof buf, "%.9f %.9f %.9f 0 0 0 %.12f %.12f\n", p.t_s, p.pose.x_m,
                  p.pose.y_m, std::sin(half), std::cos(half));
    text += buf;
  }
  return text;
}

std::string traceStem(int config, int episode) {
  return "c" + std::to_string(config) + "_e" + std::to_string(episode);
}

void writeEpisodeTrace(const std::string& dir, int config, int episode, const EpisodeTrace& trace) {
  const std::filesystem::path base = std::filesystem::path(dir) / traceStem(config, episode);
  writeFileAtomically(base.string() + "_truth.tum", tumText(trace.truth));
  writeFileAtomically(base.string() + "_odom.tum", tumText(trace.odometry));
  std::string events;
  for (const std::string& line : trace.events) events += line + "\n";
  writeFileAtomically(base.string() + "_events.txt", events);
}

}  // namespace ab
