// The robot's software loop; see robot_stack.hpp.
#include "robot/stack/robot_stack.hpp"

#include <algorithm>
#include <stdexcept>

namespace ab {
ArmCommand armHoldCommand(const ArmParams& arm, ArmHold hold) {
  const ArmPreset& q = hold == ArmHold::Tuck ? arm.tuck : arm.basket;
  ArmCommand c;
  c.joints[0] = arm.torso_m;
  for (int i = 0; i < 7; ++i) c.joints[i + 1] = q[i];
  c.finger_m = arm.finger_open_m;
  return c;
}

RobotStack::RobotStack(const RobotKnowledge& knowledge, const StackSettings& settings,
                       const ArmModel& arm, const RandomStreams& random, bool keep_plans,
                       const Components& components)
    : knowledge_(knowledge),
      settings_(settings),
      components_(components),
      task_(makeMission(knowledge.mission, components)),
      protocol_(task_->protocol()),
      keep_plans_(keep_plans),
      planner_seed_(random.seed("planner")),
      queries_seed_(random.seed("plan_queries")),
      odometry_(knowledge.robot.odometry),
      follower_(settings.control, knowledge.robot.odometry, components),
      grasp_(arm, settings.arm, armHoldCommand(settings.arm, protocol_.hold), random.seed("ik")),
      model_(knowledge, settings, random.seed("particle_filter"), components),
      safety_(settings.control.safety, knowledge.robot.footprint_radius_m,
              knowledge.robot.odometry.wheel_radius_m, knowledge.robot.odometry.track_m) {
  if (knowledge.robot.camera.enabled)
    perception_.emplace(knowledge.store, knowledge.robot.camera, settings.perception, components);
  if (protocol_.task == MissionTask::CollectBlocks) {
    mission_.emplace(knowledge, settings, arm.base_height_m, random.seed("planner"),
                     random.seed("explorer"), keep_plans, components);
    sensing_.emplace(knowledge, model_.localizing() || settings.control.safety.enabled);
  }
  head_pan_rad_ = knowledge.robot.camera.head_pan_rad;
}

// The compass is read only when odometry takes its heading from it: an unused sensor costs
// nothing and draws nothing from its noise stream.
CompassReading RobotStack::readCompass(SensorPort& sensors) const {
  return knowledge_.robot.odometry.heading == HeadingSource::Compass ? sensors.compass()
                                                                     : CompassReading{};
}

// The sensors the stack reads, each at the rate its consumers use: the encoders every control
// step, the compass only when odometry takes its heading from it, the lidar and the camera at
// their full rates when the robot has them (the autonomous mission then senses on demand, see
// sensing_schedule.hpp).
void RobotStack::enableSensors(SensorPort& sensors) const {
  const BelievedRobot& robot = knowledge_.robot;
  sensors.enable(Sensor::Encoders, knowledge_.control_step_s);
  if (robot.odometry.heading == HeadingSource::Compass)
    sensors.enable(Sensor::Compass, knowledge_.control_step_s);
  if (robot.lidar.present) sensors.enable(Sensor::Lidar, 1.0 / robot.lidar.rate_hz);
  if (perception_) sensors.enable(Sensor::Camera, 1.0 / robot.camera.rate_hz);
}

void RobotStack::resetOdometry(SensorPort& sensors) {
  enableSensors(sensors);
  encoders_ = sensors.encoders();
  odometry_.reset(encoders_, readCompass(sensors));
  applied_ = {};
}

void RobotStack::begin(SensorPort& sensors, const RunStart& run) {
  switch (protocol_.task) {
    case MissionTask::CollectBlocks:
      startAutonomous(sensors);
      break;
    case MissionTask::PlanQueries:
      // From where the robot is told it starts; nothing moves, so no sensor is read.
      queries_ = runPlanQueries(knowledge_, settings_, {knowledge_.start.x_m, knowledge_.start.y_m},
                                planner_seed_, queries_seed_, keep_plans_, components_);
      break;
    case MissionTask::FollowRoute:
      startRoute(sensors, task_->route(run));
      break;
  }
}

void RobotStack::report(StepReport& out) const {
  out.odometry_pose = odometry_.pose();
  out.world_pose = worldPose();
  out.waypoints_reached = follower_.reached();
  out.detections = detections_;
  out.activity = graspStateName(grasp_.state());
}

void RobotStack::reportBeliefs(BeliefReport& out) const {
  if (const OccupancyGrid* map = model_.map()) out.map = map->cellMap();
  if (perception_) {
    out.blocks.emplace();
    for (const Eigen::Vector3d& p : perception_->map().positions()) out.blocks->push_back({p});
  }
  if (out.snapshot) return;
  if (mission_) {
    out.plans = mission_->planner().plans();
    out.driven_route_m = mission_->drivenPaths();
    out.exploration_goals_m = mission_->explorationGoals();
  }
  if (queries_) out.plans = queries_->plans;
}

void RobotStack::startRoute(SensorPort& sensors, std::vector<RoutePoint> route) {
  resetOdometry(sensors);
  follower_.start(std::move(route), {0.0, 0.0});
}

void RobotStack::startAutonomous(SensorPort& sensors) {
  if (!mission_ || !perception_ || !model_.map())
    throw std::logic_error("the autonomous mission needs its camera and map");
  resetOdometry(sensors);
}

void RobotStack::beginGrasp(int action, double t_s, std::vector<std::string>& events) {
  GraspRequest request;
  request.level = action == 1 ? ShelfLevel::High : ShelfLevel::Low;
  grasp_.begin(request, t_s);
  events.push_back(std::string("grasp ") + (action == 1 ? "high" : "low"));
}

RobotCommand RobotStack::step(SensorPort& sensors, std::vector<std::string>& events) {
  detections_.reset();
  if (protocol_.task == MissionTask::PlanQueries) return {};  // planned in begin(), done
  encoders_ = sensors.encoders();
  odometry_.update(encoders_, readCompass(sensors), applied_);
  // Once the autonomous mission's exploration is over nothing reads the map again: it takes no
  // more sweeps (a route's map is built all the way).
  const bool mapping = !mission_ || mission_->exploring();
  const bool map_wants_sweep = mapping && model_.wantsSweepAt(odometry_.pose());
  if (sensing_) {
    sensing_->beforeLidar(sensors, sensors.time_s(), map_wants_sweep);
    sensing_->beforeCamera(sensors, sensors.time_s(), [&] {
      return grasp_.idle() &&
             mission_->frameCanInform(worldPose(), head_pan_rad_, perception_->map());
    });
  }
  if (sensing_ && knowledge_.robot.lidar.present) {
    // A sweep that neither the map (it takes only sweeps from a pose it has moved on from) nor
    // a localiser reads serves the safety layer alone: its near returns are enough.
    const bool full = model_.localizing() || map_wants_sweep;
    sensors.limitLidarRange(full || !settings_.control.safety.enabled
                                ? 0.0
                                : safety_.neededRange_m(knowledge_.robot.lidar.mount_x_m,
                                                        knowledge_.robot.lidar.mount_y_m));
  }
  const LidarScan* scan = knowledge_.robot.lidar.present ? sensors.lidar() : nullptr;
  model_.update(odometry_.pose(), scan, mapping);
  // While the arm works the base stands still and the mission waits, so the head camera is not
  // read (as a controller disables a camera it does not need): a frame then would only repeat
  // the last view, and one costs more than the rest of a control step together.
  if (perception_ && grasp_.idle()) {
    if (const CameraImage* frame = sensors.camera()) {
      const int frames = perception_->frames();
      perception_->observe(*frame, worldPose());
      if (perception_->frames() != frames) {
        FrameDetections& d = detections_.emplace();
        d.t_s = frame->t_s;
        for (const Blob& b : perception_->lastBlobs()) d.found.push_back({b.u_px, b.v_px});
      }
    }
  }
  RobotCommand cmd;
  if (mission_ && grasp_.idle()) {
    MissionView view;
    view.t_s = encoders_.t_s;
    view.pose = worldPose();
    view.measured = odometry_.measuredSpeeds();
    view.map = model_.map();
    view.perception = &*perception_;
    view.arm = sensors.arm();
    view.grasp_closings = grasp_.attempts();
    view.last_grasp_believed = grasp_.lastGraspBelieved();
    if (safety_.takeReplan()) mission_->replan(view, events);
    MissionOutput out = mission_->step(view, events);
    std::string stop;
    applied_ = safety_.filter(out.wheels, scan, view.measured, odometry_.pose(),
                              knowledge_.control_step_s, &stop);
    if (!stop.empty()) events.push_back(std::move(stop));
    cmd.head = out.head;
    if (out.head) head_pan_rad_ = out.head->pan_rad;
    cmd.arm = out.arm;
    if (out.grasp) grasp_.begin(*out.grasp, encoders_.t_s);
  } else if (grasp_.idle()) {
    std::string event;
    // With a localiser the route (odometry frame) is followed by its belief, not raw odometry.
    const Pose2 pose = model_.localizing() ? model_.poseInOdometryFrame() : odometry_.pose();
    applied_ = follower_.step(pose, odometry_.measuredSpeeds(), knowledge_.control_step_s, &event);
    if (!event.empty()) events.push_back(std::move(event));
    if (const std::optional<int> action = follower_.takeStop(); action && *action >= 0)
      beginGrasp(*action, encoders_.t_s, events);
  }
  if (!grasp_.idle()) {
    applied_ = {};  // the base stays at rest while the arm works
    cmd.arm = grasp_.step(encoders_, sensors.arm());
  }
  const std::vector<GraspEvent>& ge = grasp_.events();
  for (; grasp_events_seen_ < ge.size(); ++grasp_events_seen_)
    events.push_back("arm " + ge[grasp_events_seen_].state);
  cmd.wheels = applied_;
  return cmd;
}

}  // namespace ab
