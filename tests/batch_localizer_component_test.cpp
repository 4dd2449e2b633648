// Localisers as components: one registered in code is fed the odometry and every sweep and its
// belief is what the localisation columns score; the built map is handed to one that asks for
// it even with mapping off; unknown localiser names and parameters are load errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

struct Seen {
  int updates = 0, sweeps = 0, with_map = 0, map_updates = 0;
};

// Dead reckoning shifted sideways by localization.params.offset_m: a belief off by a known
// amount. With wants_map = 1 it asks for the built map and records what it sees of it.
class Offset final : public Localizer {
 public:
  Offset(const LocalizerContext& c, Seen* seen)
      : start_(c.knowledge.start),
        offset_m_(c.params.get("offset_m")),
        wants_map_(c.params.get("wants_map") > 0.0),
        seen_(seen) {}
  void update(const LocalizerInput& in) override {
    odometry_ = in.odometry;
    ++seen_->updates;
    if (in.scan) ++seen_->sweeps;
    if (in.map) {
      ++seen_->with_map;
      seen_->map_updates = in.map->updates();
      if (in.map->snapshot().cells.empty()) throw std::runtime_error("an empty map");
    }
  }
  Pose2 pose() const override { return start_.compose(odometry_).compose({0.0, offset_m_, 0.0}); }
  bool usesBuiltMap() const override { return wants_map_; }
  bool correctsOdometry() const override { return false; }  // the route follows the odometry

 private:
  Pose2 start_, odometry_;
  double offset_m_;
  bool wants_map_;
  Seen* seen_;
};

class LocalizerComponent : public ::testing::Test {
 protected:
  LocalizerComponent() : components_(componentsWithBuiltins()) {
    components_.localizers.add(
        {"offset",
         "dead reckoning shifted sideways (test)",
         {{"offset_m", "m", 0.0, -5.0, 5.0, "sideways shift of the belief"},
          {"wants_map", "", 0.0, 0.0, 1.0, "ask for the built map"}},
         [this](const LocalizerContext& c) { return std::make_unique<Offset>(c, &seen_); }});
  }
  EpisodeRow run(const std::string& localization) {
    seen_ = {};
    LoadOptions options;
    options.components = &components_;
    const ScenarioSet set = loadScenarioText(
        "base: " AB_SOURCE_DIR "/scenarios/reference-waypoints.yaml\nsim: {max_time_s: 40}\n"
        "localization:\n" + localization,
        "t.yaml", options);
    return runEpisode(set.configs.at(0), 0, 0, false).row;
  }
  static double metric(const EpisodeRow& row, const char* name) {
    return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
  }
  Components components_;
  Seen seen_;
};

TEST_F(LocalizerComponent, ItsBeliefIsWhatTheLocalisationColumnsScore) {
  const EpisodeRow exact = run("  method: offset\n");
  ASSERT_NE(exact.status, EpisodeStatus::Error) << exact.message;
  const double sim_steps = metric(exact, "sim_time_s") / 0.032;
  EXPECT_NEAR(seen_.updates, sim_steps, 2.0);
  EXPECT_GT(seen_.sweeps, 10);  // the lidar runs at 10 Hz: every sweep reaches it
  EXPECT_EQ(seen_.with_map, 0) << "mapping is off and it did not ask";
  const EpisodeRow shifted = run("  method: offset\n  params: {offset_m: 0.5}\n");
  // Odometry is the same, only the belief moved: its error at the end is about the shift.
  EXPECT_EQ(metric(shifted, "drift_final_m"), metric(exact, "drift_final_m"));
  // Unshifted, its belief is the odometry; shifted, the end error moves by at most the shift.
  EXPECT_EQ(metric(exact, "loc_drift_final_m"), metric(exact, "drift_final_m"));
  const double moved_m = metric(shifted, "loc_drift_final_m") - metric(exact, "loc_drift_final_m");
  EXPECT_GT(std::abs(moved_m), 0.01);
  EXPECT_LE(std::abs(moved_m), 0.5 + 1e-9);
  EXPECT_GT(metric(shifted, "loc_ate_rmse_m"), metric(exact, "loc_ate_rmse_m") + 0.1);
}

TEST_F(LocalizerComponent, ALocaliserThatAsksForTheBuiltMapGetsIt) {
  const EpisodeRow row = run("  method: offset\n  params: {wants_map: 1}\n");
  ASSERT_NE(row.status, EpisodeStatus::Error) << row.message;
  EXPECT_EQ(seen_.with_map, seen_.updates);
  EXPECT_GT(seen_.map_updates, 0);
}

TEST_F(LocalizerComponent, UnknownLocalisersAndParametersAreLoadErrors) {
  try {
    run("  method: amcl\n");
    FAIL() << "an unknown localiser loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "localization.method");
    EXPECT_NE(std::string(e.what()).find("registered: odometry, mcl, offset"), std::string::npos)
        << e.what();
  }
  try {
    run("  method: offset\n  params: {ofset_m: 1}\n");
    FAIL() << "an unknown localiser parameter loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "localization.params.ofset_m");
  }
}

}  // namespace
}  // namespace ab
