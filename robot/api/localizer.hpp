// The robot's pose belief in the store's frame, a component a user may replace
// (localization.method, localization.params): fed every control step with the odometry pose, the
// newest lidar sweep and the map the robot builds, it says where the robot is. The built-ins:
// "odometry" (the given start composed with dead reckoning) and "mcl" (Monte Carlo localisation
// on the known store plan or on the built map, localization.*).
#pragma once

#include <cstdint>

#include "robot/api/component_params.hpp"
#include "robot/api/readings.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/geom/cell_map.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

// The map the robot builds from its lidar, as a localiser may read it.
class BuiltMap {
 public:
  virtual ~BuiltMap() = default;
  // Its cells now (computed on each call: take it when updates() says it changed enough).
  virtual CellMap snapshot() const = 0;
  // Sweeps integrated into it so far.
  virtual int updates() const = 0;
};

struct LocalizerInput {
  Pose2 odometry;                    // the run's odometry frame
  const LidarScan* scan = nullptr;   // the newest sweep, nullptr when none arrived this step
  const BuiltMap* map = nullptr;     // the robot's own map, when it builds one (else nullptr);
                                     // this step's sweep is integrated after the update
};

class Localizer {
 public:
  virtual ~Localizer() = default;
  virtual void update(const LocalizerInput& in) = 0;
  // The belief, world frame.
  virtual Pose2 pose() const = 0;
  // False when the belief is dead reckoning alone: routes given in the odometry frame are then
  // followed by the odometry itself, not by the belief brought back into that frame.
  virtual bool correctsOdometry() const { return true; }
  // True when it needs the built map even with mapping off (the stack then builds one).
  virtual bool usesBuiltMap() const { return false; }
};

// What a localiser is made from: all the robot may know (its start is knowledge.start), its own
// parameters (localization.params) and the seed of its random stream. The built-in stack adds
// its localization and mapping sections to the parameters as settings
// (robot/mapping/mapping_params.hpp), which the built-in "mcl" reads.
struct LocalizerContext {
  const RobotKnowledge& knowledge;
  const ComponentParams& params;
  std::uint64_t seed = 0;
};

}  // namespace ab
