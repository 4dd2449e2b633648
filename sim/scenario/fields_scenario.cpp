// The whole schema: top-level keys and the sim, odometry, control, mission, score and randomize
// sections, joined with the robot and world tables into the one table of a scenario file.
#include "sim/scenario/fields.hpp"

namespace ab {
namespace {

Field waypointsField(std::vector<Waypoint>& ref) {
  const std::string key = "mission.waypoints";
  Field f;
  f.key = key;
  f.type = "list of [x_m, y_m, action(, heading_rad)]";
  f.read = [&ref, key](const YAML::Node& n, const Reader& r) {
    ref.clear();
    if (n.IsNull()) return;
    if (!n.IsSequence())
      r.fail(n, key, "expected a list of [x, y], [x, y, action] or [x, y, action, heading]");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node e = n[i];
      const Reader er = r.child(e);
      const std::string k = key + "[" + std::to_string(i) + "]";
      if (!e.IsSequence() || e.size() < 2 || e.size() > 4) {
        er.fail(e, k,
                "a waypoint is [x_m, y_m], [x_m, y_m, action] or [x_m, y_m, action, heading_rad]");
      }
      Waypoint w;
      w.x_m = er.child(e[0]).real(e[0], k, anyValue());
      w.y_m = er.child(e[1]).real(e[1], k, anyValue());
      if (e.size() >= 3) {
        const Reader ar = er.child(e[2]);
        w.action = ar.integer(e[2], k, closed(-1, 1));  // -1 turn only, 1 high block, 0 low block
      }
      if (e.size() == 4) {  // the heading to stop at, odometry frame
        w.heading_rad = er.child(e[3]).real(e[3], k, closed(-6.283185307179586, 6.283185307179586));
      }
      ref.push_back(w);
    }
  };
  f.text = [&ref] {
    std::string s;
    for (const Waypoint& w : ref) {
      s += "[" + numberText(w.x_m) + "," + numberText(w.y_m) + "," + std::to_string(w.action);
      if (w.heading_rad) s += "," + numberText(*w.heading_rad);  // absent: the 3-element text
      s += "]";
    }
    return s;
  };
  return f;
}

// `matrix`, `base` and `plugins` are resolved on the YAML tree before a configuration is read
// (load.cpp); here they are only known keys.
Field treeField(std::string key) {
  Field f;
  f.type = key == "base" ? "file" : key == "plugins" ? "list of files" : "map of key: [values]";
  f.key = std::move(key);
  f.read = [](const YAML::Node&, const Reader&) {};
  f.text = [] { return std::string(); };
  return f;
}

}  // namespace

Table scenarioFields(Scenario& s) {
  const Check pos = positive(), nonneg = nonNegative();
  SimParams& sim = s.sim;
  OdometryParams& o = s.odometry;
  ControlParams& c = s.control;
  MissionParams& m = s.mission;
  ScoreParams& sc = s.score;
  Randomization& rz = s.randomize;
  Table t = {
      textField("name", s.name),
      seedField("seed", s.seed),
      intField("episodes", s.episodes, closed(1, 10000000)),
      treeField("base"),
      treeField("matrix"),
      treeField("plugins"),

      realField("sim.physics_step_s", sim.physics_step_s, {0.0, 1.0, true, false}),
      realField("sim.control_step_s", sim.control_step_s, pos),
      realField("sim.max_time_s", sim.max_time_s, pos),
      enumField("sim.drive_integrator", sim.drive_integrator,
                {{"arkode_erk3", DriveIntegrator::ArkodeErk3},
                 {"cvode_adams", DriveIntegrator::CvodeAdams}}),

      enumField("odometry.source", o.source,
                {{"encoders", OdometrySource::Encoders}, {"commands", OdometrySource::Commands}}),
      enumField("odometry.heading", o.heading,
                {{"encoders", HeadingSource::Encoders}, {"compass", HeadingSource::Compass}}),
      realField("odometry.wheel_radius_m", o.wheel_radius_m, pos),
      realField("odometry.track_m", o.track_m, pos),
      realField("odometry.left_gain", o.left_gain, pos),
      realField("odometry.right_gain", o.right_gain, pos),

      textField("program.name", s.program.name),  // a registered name, checked after parsing
      componentParamsField("program.params", s.program.params),

      textField("control.controller", c.controller),  // a registered name, checked after parsing
      componentParamsField("control.params", c.params),
      boolField("control.velocity_matching", c.velocity_matching),
      realField("control.matching_tolerance_rad_s", c.matching_tolerance_rad_s, pos),
      realField("control.matching_offset_rad_s", c.matching_offset_rad_s, nonneg),
      realField("control.drive_speed_rad_s", c.drive_speed_rad_s, pos),
      realField("control.turn_speed_rad_s", c.turn_speed_rad_s, pos),
      realField("control.bearing_tolerance_rad", c.bearing_tolerance_rad, pos),
      realField("control.bearing_retry_rad", c.bearing_retry_rad, pos),
      realField("control.goal_tolerance_m", c.goal_tolerance_m, pos),
      realField("control.lookahead_m", c.lookahead_m, pos),
      realField("control.heading_kp", c.heading_kp, nonneg),
      realField("control.max_accel_m_s2", c.max_accel_m_s2, pos),
      realField("control.align_first_rad", c.align_first_rad, closed(0.0, 3.15)),
      realField("control.corner_slow_rad", c.corner_slow_rad, closed(0.0, 3.15)),
      realField("control.stop_position_tolerance_m", c.stop_position_tolerance_m, nonneg),
      realField("control.stop_heading_tolerance_rad", c.stop_heading_tolerance_rad, pos),
      realField("control.stop_turn_gain", c.stop_turn_gain, pos),
      realField("control.creep_gain", c.creep_gain, pos),
      realField("control.creep_speed_rad_s", c.creep_speed_rad_s, pos),
      realField("control.stop_min_speed_rad_s", c.stop_min_speed_rad_s, nonneg),
      boolField("control.safety.enabled", c.safety.enabled),
      realField("control.safety.margin_m", c.safety.margin_m, nonneg),
      realField("control.safety.reaction_s", c.safety.reaction_s, nonneg),
      realField("control.safety.sector_half_angle_rad", c.safety.sector_half_angle_rad,
                closed(0.0, 3.15)),
      realField("control.safety.stop_s", c.safety.stop_s, nonneg),
      realField("control.safety.backoff_m", c.safety.backoff_m, nonneg),
      realField("control.safety.backoff_speed_rad_s", c.safety.backoff_speed_rad_s, pos),
      realField("control.safety.backoff_timeout_s", c.safety.backoff_timeout_s, pos),
      intField("control.safety.stops_per_leg", c.safety.stops_per_leg, closed(1, 1000)),
      realField("control.safety.memory_s", c.safety.memory_s, nonneg),
      realField("control.safety.memory_range_m", c.safety.memory_range_m, pos),
      realField("control.safety.brake_gain", c.safety.brake_gain, nonneg),

      textField("mission.strategy", m.strategy),  // a registered name, checked after parsing
      componentParamsField("mission.params", m.params),
      waypointsField(m.waypoints),
      realField("mission.square.side_m", m.square.side_m, pos),
      intField("mission.square.runs_per_direction", m.square.runs_per_direction, closed(1, 1000)),
      realField("mission.autonomous.front_clearance_m", m.autonomous.front_clearance_m, pos),
      realField("mission.autonomous.block_ahead_m", m.autonomous.block_ahead_m, anyValue()),
      realField("mission.autonomous.approach_m", m.autonomous.approach_m, nonneg),
      intField("mission.autonomous.attempts_per_block", m.autonomous.attempts_per_block,
               closed(1, 100)),
      intField("mission.autonomous.min_sightings", m.autonomous.min_sightings, closed(1, 1000)),
      realField("mission.autonomous.view_range_m", m.autonomous.view_range_m, pos),
      realField("mission.autonomous.leg_speed_m_s", m.autonomous.leg_speed_m_s, pos),
      realField("mission.autonomous.look_settle_s", m.autonomous.look_settle_s, nonneg),
      realField("mission.autonomous.look_timeout_s", m.autonomous.look_timeout_s, pos),
      realField("mission.autonomous.explore_first_s", m.autonomous.explore_first_s, nonneg),
      intField("mission.queries.count", m.queries.count, closed(1, 100000)),
      realField("mission.queries.min_distance_m", m.queries.min_distance_m, nonneg),

      realsField("score.rpe_segment_lengths_m", sc.rpe_segment_lengths_m, pos),
      intField("score.rpe_start_stride", sc.rpe_start_stride, atLeast(1)),

      boolField("randomize.blocks", rz.blocks),
      intField("randomize.block_count", rz.block_count, closed(0, 100000)),
      realField("randomize.start_xy_m", rz.start_xy_m, nonneg),
      realField("randomize.start_yaw_rad", rz.start_yaw_rad, closed(0.0, 3.141592653589793)),
  };
  for (Table part : {mappingFields(s.mapping, s.localization, s.exploration),
                     plannerFields(s.planner), perceptionFields(s.perception),
                     armFields(s.arm, s.arm_physics), robotFields(s.robot), worldFields(s.world)}) {
    for (Field& f : part) t.push_back(std::move(f));
  }
  return t;
}

}  // namespace ab
