// The lidar safety layer in whole episodes: in the built-in store with odometry 5 % wrong (the
// true right wheel 5 % larger than the left, which the robot believes equal, and the heading from
// the encoders, which then drifts), the autonomous mission's drifted base runs into the shelves
// within its first 40 s without the layer and never touches one with it.
#include <gtest/gtest.h>

#include <string>

#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

EpisodeOutput run(bool safety, int episode) {
  const std::string text = std::string("base: ") + AB_SOURCE_DIR +
                           "/scenarios/grocery.yaml\n"
                           "robot: {base: {wheel_diameter_ratio: 1.05}}\n"
                           "odometry: {heading: encoders}\n"
                           "sim: {max_time_s: 40}\n"
                           "control: {safety: {enabled: " +
                           (safety ? "true" : "false") + "}}\n";
  const ScenarioSet set = loadScenarioText(text, "drifting.yaml", LoadOptions{});
  return runEpisode(set.configs.at(0), 0, episode, true);
}

double metric(const EpisodeRow& row, const char* name) {
  return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
}

int eventsWith(const EpisodeTrace& trace, const std::string& text) {
  int n = 0;
  for (const std::string& e : trace.events) n += e.find(text) != std::string::npos;
  return n;
}

TEST(SafetyEpisode, TheDriftedBaseStaysOffTheShelves) {
  applyLlvmpipeSettings();  // the head camera renders with the settings every run uses
  for (const int episode : {0, 3}) {
    const EpisodeOutput off = run(false, episode);
    ASSERT_NE(off.row.status, EpisodeStatus::Error) << off.row.message;
    EXPECT_GE(metric(off.row, "collisions"), 1.0) << episode;
    const EpisodeOutput on = run(true, episode);
    ASSERT_NE(on.row.status, EpisodeStatus::Error) << on.row.message;
    EXPECT_EQ(metric(on.row, "collisions"), 0.0) << episode;
    EXPECT_EQ(eventsWith(on.trace, "base collision"), 0) << episode;
    // It does so by driving with care, not by standing still.
    EXPECT_GT(metric(on.row, "distance_m"), 3.0) << episode;
  }
}

}  // namespace
}  // namespace ab
