// The robot's software for one episode: reads sensors through the SensorPort, keeps odometry,
// follows its route, runs the reference project's grasp state machine at grasp waypoints and
// returns wheel and arm commands. It never sees the simulator's ground truth.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/api/commands.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/api/robot_report.hpp"
#include "robot/api/sensor_port.hpp"
#include "robot/arm/grasp_machine.hpp"
#include "robot/rng/random_streams.hpp"
#include "robot/stack/autonomous_mission.hpp"
#include "robot/stack/block_perception.hpp"
#include "robot/stack/odometry.hpp"
#include "robot/stack/plan_queries.hpp"
#include "robot/stack/route_follower.hpp"
#include "robot/stack/safety_layer.hpp"
#include "robot/stack/sensing_schedule.hpp"
#include "robot/stack/stack_settings.hpp"
#include "robot/stack/world_model.hpp"

namespace ab {

class RobotStack {
 public:
  // `settings`: the stack's tuning, each section handed to the part it makes; it, `knowledge`
  // and `arm` must outlive the stack. `random` gives the stack's own random numbers (the streams
  // "ik", "particle_filter", "planner", "explorer"). `keep_plans`: the autonomous mission keeps
  // its plans. `components`: the registry its parts are made from (control.controller, ...).
  RobotStack(const RobotKnowledge& knowledge, const StackSettings& settings, const ArmModel& arm,
             const RandomStreams& random, bool keep_plans = false,
             const Components& components = builtinComponents());

  // Starts run `run` of the scenario's mission from the robot's current place: resets odometry,
  // then follows the mission's route for the run or, for a mission that collects the blocks,
  // starts the autonomous mission; a planner study plans its queries here and is done.
  void begin(SensorPort& sensors, const RunStart& run);
  // Resets odometry at the robot's current place and starts following `route` from there.
  void startRoute(SensorPort& sensors, std::vector<RoutePoint> route);
  // Resets odometry and starts the autonomous mission (a mission that collects the blocks).
  void startAutonomous(SensorPort& sensors);
  // One control step: read sensors, update odometry, return the commands for the next interval.
  // Mission events of this step are appended to `events` ("t_s" is added by the caller).
  RobotCommand step(SensorPort& sensors, std::vector<std::string>& events);

  // The route (or the autonomous mission) is finished and no grasp is under way.
  bool routeDone() const {
    if (protocol_.task == MissionTask::PlanQueries) return queries_.has_value();
    return (mission_ ? mission_->finished() : follower_.done()) && grasp_.idle();
  }
  // What the stack believes, as every program reports it (robot/api/robot_report.hpp).
  void report(StepReport& out) const;
  void reportBeliefs(BeliefReport& out) const;
  int pointsReached() const { return follower_.reached(); }
  const Pose2& odometryPose() const { return odometry_.pose(); }
  const GraspMachine& grasp() const { return grasp_; }
  // The pose belief in the world frame: the start pose the robot is given (the scenario's
  // nominal start, without any start jitter) composed with odometry, or the localiser's.
  Pose2 worldPose() const { return model_.pose(); }
  const WorldModel& model() const { return model_; }
  // The vision loop, when the head camera is on.
  const BlockPerception* perception() const { return perception_ ? &*perception_ : nullptr; }

 private:
  CompassReading readCompass(SensorPort& sensors) const;
  void enableSensors(SensorPort& sensors) const;
  void resetOdometry(SensorPort& sensors);
  // The reference project's grasp at a waypoint with action 1 (high block) or 0 (low block).
  void beginGrasp(int action, double t_s, std::vector<std::string>& events);

  const RobotKnowledge& knowledge_;
  const StackSettings& settings_;
  const Components& components_;
  std::unique_ptr<Mission> task_;  // the scenario's mission: what each run asks
  MissionProtocol protocol_;
  bool keep_plans_;
  std::uint64_t planner_seed_, queries_seed_;  // a planner study's streams
  std::optional<PlanQueriesResult> queries_;   // a planner study's plans, once made
  Odometry odometry_;
  RouteFollower follower_;
  GraspMachine grasp_;
  WorldModel model_;
  std::optional<BlockPerception> perception_;
  std::optional<AutonomousMission> mission_;
  SafetyLayer safety_;                      // between the autonomous mission and the wheels
  std::optional<SensingSchedule> sensing_;  // the autonomous mission senses on demand
  double head_pan_rad_ = 0.0;               // as last commanded
  std::size_t grasp_events_seen_ = 0;
  WheelCommand applied_;
  EncoderReading encoders_;
  std::optional<FrameDetections> detections_;  // of the frame examined in the last step
};

// The arm command in force while the base drives, gripper open: the mission's preset (the
// reference project's basket pose, or tucked).
ArmCommand armHoldCommand(const ArmParams& arm, ArmHold hold = ArmHold::Basket);

}  // namespace ab
