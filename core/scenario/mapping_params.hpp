// The robot's mapping, localisation and exploration software (mapping.*, localization.*,
// exploration.*).
#pragma once

namespace ab {

enum class MapSource { Lidar, GroundTruth };
enum class MapRule { Seed, LogOdds };
enum class LocalizationMethod { Odometry, Mcl };
enum class ExplorationKind { NearestFrontier, InformationGain, RrtWander };

struct MappingParams {
  MapSource source = MapSource::Lidar;
  MapRule rule = MapRule::LogOdds;
  double resolution_m = 0.05;
};

struct LocalizationParams {
  LocalizationMethod method = LocalizationMethod::Odometry;
  int particles = 500;
};

struct ExplorationParams {
  ExplorationKind strategy = ExplorationKind::NearestFrontier;
  double coverage_goal = 0.95;   // stop exploring when this share of free space is observed
  double budget_s = 600.0;       // or when this much simulated time has passed
};

}  // namespace ab
