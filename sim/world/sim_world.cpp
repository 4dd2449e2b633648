// The simulated robot of one episode: Box2D base and store, SUNDIALS wheel/sway dynamics, implicit
// wheel traction, and the sensors read through SensorPort; see sim_world.hpp.
#include "sim/world/sim_world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "robot/rng/rng.hpp"
#include "sim/world/contact_counter.hpp"
#include "sim/world/drive_ode.hpp"
#include "sim/world/lidar_model.hpp"
#include "sim/world/load_transfer.hpp"
#include "sim/world/ray_caster.hpp"
#include "sim/world/static_geometry.hpp"
#include "sim/world/traction.hpp"

// How the two integrators are coupled, and why that is stable and deterministic.
//
// Each physics step of h = 16 ms runs, in this order:
//   1. SUNDIALS (ARKODE's ERKStep, or CVODE) advances the wheel motors and the torso sway over
//      [t, t+h] with the inputs held: the wheel commands and the base acceleration measured
//      over the PREVIOUS Box2D step.
//   2. The traction solve takes the wheels' mean surface speed over the step (r * dtheta / h,
//      so the body moves exactly as far as the encoders turn when it rolls, r being each
//      wheel's rolling radius under its load at the step START) and the sway reaction force
//      from the step START, and finds the creep forces implicitly.
//   3. Box2D advances the base under traction + sway reaction, with the static store.
// The coupling through the sway is explicit in both directions (a one-step lag each way). It is
// stable because (a) the sway frequency (~1.5 Hz) is far below the step rate (62.5 Hz), so
// holding its force for one step is a small, well-resolved perturbation; (b) the torso is light
// next to the base it reacts on, and the base is held by wheel creep much stiffer than the
// sway spring (the base barely accelerates from the sway force, so the lagged a_base fed back
// is small: the loop gain per step is << 1); (c) the stiff part, the creep (time constant
// m / (2C) ~ 1.5 ms << h), is solved implicitly (backward Euler), so it is stable at any C.
// It is deterministic because every step performs the same sequence of floating-point
// operations for the same inputs: a fixed step, a serial N_Vector, the integrator's error control
// working on simulated time only, no threads, no wall-clock logic, and random numbers only from
// this episode's own streams.

namespace ab {
namespace {

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
constexpr double kScheduleSlack = 1e-9;
// Box2D's pose may differ from the double-precision free-motion update by float rounding only
// (~1e-6 m at store coordinates); more than this means a contact or a time-of-impact event moved
// it.
constexpr double kFreeMotionTolerance_m = 1e-4;
constexpr double kFreeMotionTolerance_rad = 1e-5;

}  // namespace

struct SimWorld::Impl {
  Impl(const Scenario& scenario, const EpisodeSetup& setup);

  void step();
  // Each wheel's rolling radius under its load now, from the roll moment of the base's last
  // lateral acceleration and of the torso (swaying, with `sway_fy` its force on the base; or
  // rigid, riding on the base).
  void rollingRadii(double sway_fy, double out_m[2]) const;
  void syncPose();
  Pose2 pose() const;

  RobotParams robot;
  double step_s;
  b2World world{b2Vec2(0.0f, 0.0f)};
  bool geometry_built;  // static bodies exist before the caster copies them
  StaticRayCaster caster;
  b2Body* base = nullptr;
  ContactCounter contacts;
  DriveOde ode;
  LidarModel lidar;
  Rng encoder_rng, compass_rng, sway_rng;

  // True kinematics of the base.
  double radius_m[2];  // left, right
  double half_track_m;
  double body_mass_kg, body_inertia_kg_m2;
  double max_traction_n;  // mu * N per wheel
  double static_load_n;   // N per drive wheel at rest
  bool sway_on;
  bool noise;

  // State between steps.
  long long steps = 0;
  // The true pose in double precision (yaw unwrapped). Box2D keeps float positions; adding a
  // float increment of ~8 mm per step to a coordinate of ~10 m rounds the same way step after
  // step, a systematic error of several ppm of the distance driven (more than the < 1 mm per
  // 100 m the drift scores must resolve). So while the base moves freely its pose is
  // integrated here in double exactly as Box2D does it (x += h v_new) and Box2D's body is
  // re-synchronised to it; in contact Box2D's own pose (with its position correction) is taken.
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  WheelCommand cmd;
  bool cmd_changed = true;
  double forcing_x_n = 0.0, forcing_y_n = 0.0;
  long long next_forcing_index = 0;
  double accel_x_m_s2 = 0.0, accel_y_m_s2 = 0.0;  // torso point, body frame, last step
  double base_accel_y_m_s2 = 0.0;                 // axle centre, body frame, last step
  double torso_lift_m = 0.0;
  double slip_m_s[2] = {0.0, 0.0};
};

SimWorld::Impl::Impl(const Scenario& scenario, const EpisodeSetup& setup)
    : robot(setup.robot),
      step_s(scenario.sim.physics_step_s),
      geometry_built((addStaticGeometry(world, scenario.world), true)),
      caster(world),
      ode(setup.robot, driveOdeSettings(scenario.sim.drive_integrator)),
      lidar(setup.robot.lidar, setup.robot.noise_enabled, setup.seed),
      encoder_rng(setup.seed, Stream::Encoders),
      compass_rng(setup.seed, Stream::Compass),
      sway_rng(setup.seed, Stream::Sway) {
  if (!(step_s > 0.0)) throw std::invalid_argument("sim.physics_step_s must be > 0");
  const BaseParams& b = robot.base;
  if (!(b.wheel_diameter_ratio > 0.0) || !(b.track_scale > 0.0) || !(b.mass_kg > 0.0) ||
      !(b.yaw_inertia_kg_m2 > 0.0) || !(b.footprint_radius_m > 0.0)) {
    throw std::invalid_argument("robot.base: ratios, mass, inertia and footprint must be > 0");
  }
  // True radii from E_d = D_R / D_L with the mean diameter kept.
  const double ed = b.wheel_diameter_ratio;
  radius_m[0] = b.wheel_radius_m * 2.0 / (1.0 + ed);
  radius_m[1] = b.wheel_radius_m * 2.0 * ed / (1.0 + ed);
  half_track_m = 0.5 * b.track_m * b.track_scale;
  sway_on = robot.swayActive();
  noise = robot.noise_enabled;
  // With sway off the torso is rigid: its mass rides on the body (taken at the axle centre,
  // its small offset adding only to the yaw inertia).
  const double torso_kg = robot.sway.mass_kg;
  body_mass_kg = b.mass_kg + (sway_on ? 0.0 : torso_kg);
  body_inertia_kg_m2 = b.yaw_inertia_kg_m2 +
                       (sway_on ? 0.0 : torso_kg * robot.sway.offset_x_m * robot.sway.offset_x_m);
  static_load_n = (b.mass_kg + torso_kg) * kGravity_m_s2 * b.normal_force_share / 2.0;
  max_traction_n = b.friction_mu * static_load_n;
  torso_lift_m = scenario.arm.torso_m;

  world.SetAllowSleeping(false);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(robot.start.x_m), static_cast<float>(robot.start.y_m));
  def.angle = static_cast<float>(robot.start.yaw_rad);
  def.allowSleep = false;
  base = world.CreateBody(&def);
  x_m = robot.start.x_m;
  y_m = robot.start.y_m;
  yaw_rad = robot.start.yaw_rad;
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(b.footprint_radius_m);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = 0.0f;  // mass set explicitly below
  fixture.friction = 0.3f;
  base->CreateFixture(&fixture);
  b2MassData mass;
  mass.mass = static_cast<float>(body_mass_kg);
  mass.center.SetZero();  // origin = wheel-axle centre = centre of mass
  mass.I = static_cast<float>(body_inertia_kg_m2);
  base->SetMassData(&mass);
  contacts.base = base;
  world.SetContactListener(&contacts);
}

Pose2 SimWorld::Impl::pose() const { return {x_m, y_m, wrapAngle(yaw_rad)}; }

void SimWorld::Impl::syncPose() {
  const b2Vec2 v = base->GetLinearVelocity();
  const double w = base->GetAngularVelocity();
  // Box2D's own update (x += h v_new) tells whether the body moved freely or was corrected by
  // a contact; the comparison needs Box2D's scheme, not ours.
  const double px = x_m + step_s * v.x, py = y_m + step_s * v.y;
  const double pa = yaw_rad + step_s * w;
  const b2Vec2 pb = base->GetPosition();
  bool free = std::abs(pb.x - px) < kFreeMotionTolerance_m &&
              std::abs(pb.y - py) < kFreeMotionTolerance_m &&
              std::abs(base->GetAngle() - pa) < kFreeMotionTolerance_rad;
  for (const b2ContactEdge* e = base->GetContactList(); free && e != nullptr; e = e->next) {
    if (e->contact->IsTouching()) free = false;
  }
  if (!free) {
    x_m = pb.x;
    y_m = pb.y;
    yaw_rad = base->GetAngle();
    return;
  }
  // Moving freely, the base is integrated exactly for a constant body-frame twist over the
  // step (the SE(2) exponential), and its velocity turns with it. Box2D's x += h v_new moves
  // along the heading of the step's start and keeps the world velocity still while the body
  // turns, which leaves a lateral slip of v h ω each step for the creep to remove: an O(h)
  // error of the true path on every curve that the wheel encoders, rolling along the arc,
  // would then count as odometry drift.
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double vbx = c * v.x + s * v.y, vby = -s * v.x + c * v.y;
  const double half = 0.5 * step_s * w;
  const double k = std::abs(half) < 1e-9 ? 1.0 : std::sin(half) / half;
  const double ch = std::cos(half), sh = std::sin(half);
  const double dxb = step_s * k * (vbx * ch - vby * sh);
  const double dyb = step_s * k * (vbx * sh + vby * ch);
  x_m += c * dxb - s * dyb;
  y_m += s * dxb + c * dyb;
  yaw_rad = pa;
  const double c1 = std::cos(yaw_rad), s1 = std::sin(yaw_rad);
  base->SetTransform(b2Vec2(static_cast<float>(x_m), static_cast<float>(y_m)),
                     static_cast<float>(yaw_rad));
  base->SetLinearVelocity(b2Vec2(static_cast<float>(c1 * vbx - s1 * vby),
                                 static_cast<float>(s1 * vbx + c1 * vby)));
}

void SimWorld::Impl::rollingRadii(double sway_fy, double out_m[2]) const {
  LoadTransferInput in = loadTransferInput(robot, 2.0 * half_track_m, static_load_n, torso_lift_m);
  in.base_accel_y_m_s2 = base_accel_y_m_s2;
  in.torso_offset_y_m = sway_on ? ode.swayY() : 0.0;
  in.torso_force_on_base_y_n = sway_on ? sway_fy : -robot.sway.mass_kg * accel_y_m_s2;
  const WheelLoads loads = wheelLoads(in);
  const double k = robot.base.rolling_radius_stiffness_n_per_m;
  out_m[0] = rollingRadius_m(radius_m[0], loads.left_n, static_load_n, k);
  out_m[1] = rollingRadius_m(radius_m[1], loads.right_n, static_load_n, k);
}

void SimWorld::Impl::step() {
  const double t0 = static_cast<double>(steps) * step_s;
  const double t1 = static_cast<double>(steps + 1) * step_s;
  bool jump = cmd_changed;
  cmd_changed = false;

  // Random forcing between base and torso, piecewise constant on its own grid.
  const SwayParams& sw = robot.sway;
  if (sway_on && noise && sw.forcing_std_n > 0.0 && sw.forcing_interval_s > 0.0 &&
      t0 / sw.forcing_interval_s + kScheduleSlack >= static_cast<double>(next_forcing_index)) {
    forcing_x_n = sw.forcing_std_n * sway_rng.normal();
    forcing_y_n = sw.forcing_std_n * sway_rng.normal();
    next_forcing_index =
        static_cast<long long>(std::floor(t0 / sw.forcing_interval_s + kScheduleSlack)) + 1;
    jump = true;
  }
  // The torso's reaction on the base at the step start: k d + c d' - F_r (body frame).
  double sway_fx = 0.0, sway_fy = 0.0;
  if (sway_on) {
    sway_fx = ode.swayStiffness() * ode.swayX() + ode.swayDamping() * ode.swayVx() - forcing_x_n;
    sway_fy = ode.swayStiffness() * ode.swayY() + ode.swayDamping() * ode.swayVy() - forcing_y_n;
  }

  // 1. Wheels and torso over the step.
  const double vmax = robot.base.max_wheel_speed_rad_s;
  DriveInputs in;
  in.cmd_left_rad_s = std::clamp(cmd.left_rad_s, -vmax, vmax);
  in.cmd_right_rad_s = std::clamp(cmd.right_rad_s, -vmax, vmax);
  in.base_accel_x_m_s2 = accel_x_m_s2;
  in.base_accel_y_m_s2 = accel_y_m_s2;
  in.force_x_n = forcing_x_n;
  in.force_y_n = forcing_y_n;
  ode.setInputs(in, jump);
  const double theta0[2] = {ode.wheelAngle(0), ode.wheelAngle(1)};
  ode.advance(t1);
  double rolling_m[2] = {radius_m[0], radius_m[1]};
  if (noise && robot.base.rolling_radius_stiffness_n_per_m > 0.0) rollingRadii(sway_fy, rolling_m);
  double wheel_m_s[2];
  for (int w = 0; w < 2; ++w)
    wheel_m_s[w] = rolling_m[w] * (ode.wheelAngle(w) - theta0[w]) / step_s;

  // 2. Traction, implicit in the creep.
  const b2Rot q0 = base->GetTransform().q;
  const double c0 = q0.c, s0 = q0.s;
  const b2Vec2 v0w = base->GetLinearVelocity();
  const double w0 = base->GetAngularVelocity();
  TractionInput ti;
  ti.vx_m_s = c0 * v0w.x + s0 * v0w.y;
  ti.vy_m_s = -s0 * v0w.x + c0 * v0w.y;
  ti.yaw_rate_rad_s = w0;
  ti.wheel_left_m_s = wheel_m_s[0];
  ti.wheel_right_m_s = wheel_m_s[1];
  ti.ext_fx_n = sway_fx;
  ti.ext_fy_n = sway_fy;
  ti.ext_torque_n_m = sw.offset_x_m * sway_fy;  // force applied at (offset_x, 0)
  ti.mass_kg = body_mass_kg;
  ti.yaw_inertia_kg_m2 = body_inertia_kg_m2;
  ti.half_track_m = half_track_m;
  ti.slip_stiffness_n_per_m_s = robot.base.slip_stiffness_n_per_m_s;
  ti.max_force_n = max_traction_n;
  ti.step_s = step_s;
  const TractionForces tf = solveTraction(ti);

  // 3. Box2D. Wheel forces at (0, ±b/2) and the sway force at (offset_x, 0) are applied as
  // their sum and moment about the centre of mass: the same generalised force in fewer float
  // roundings than one ApplyForce per point.
  const double fx = tf.fx_n + sway_fx, fy = tf.fy_n + sway_fy;
  const double torque = tf.torque_n_m + ti.ext_torque_n_m;
  base->ApplyForceToCenter(
      b2Vec2(static_cast<float>(c0 * fx - s0 * fy), static_cast<float>(s0 * fx + c0 * fy)), true);
  base->ApplyTorque(static_cast<float>(torque), true);
  // Velocity of the torso point before the step (world frame).
  const double ox = sw.offset_x_m;
  const double pvx0 = v0w.x - w0 * (s0 * ox), pvy0 = v0w.y + w0 * (c0 * ox);
  world.Step(static_cast<float>(step_s), kVelocityIterations, kPositionIterations);
  ++steps;
  syncPose();

  // Base acceleration at the torso point over the step, in the new body frame (for the drive ODE).
  const b2Rot q1 = base->GetTransform().q;
  const double c1 = q1.c, s1 = q1.s;
  const b2Vec2 v1w = base->GetLinearVelocity();
  const double w1 = base->GetAngularVelocity();
  const double pvx1 = v1w.x - w1 * (s1 * ox), pvy1 = v1w.y + w1 * (c1 * ox);
  const double ax = (pvx1 - pvx0) / step_s, ay = (pvy1 - pvy0) / step_s;
  accel_x_m_s2 = c1 * ax + s1 * ay;
  accel_y_m_s2 = -s1 * ax + c1 * ay;
  base_accel_y_m_s2 = (-s1 * (v1w.x - v0w.x) + c1 * (v1w.y - v0w.y)) / step_s;
  const double vx1 = c1 * v1w.x + s1 * v1w.y;
  slip_m_s[0] = vx1 - w1 * half_track_m - wheel_m_s[0];
  slip_m_s[1] = vx1 + w1 * half_track_m - wheel_m_s[1];
}

SimWorld::SimWorld(const Scenario& scenario, const EpisodeSetup& setup)
    : impl_(std::make_unique<Impl>(scenario, setup)) {}

SimWorld::~SimWorld() = default;

void SimWorld::command(const WheelCommand& cmd) {
  Impl& m = *impl_;
  if (cmd.left_rad_s != m.cmd.left_rad_s || cmd.right_rad_s != m.cmd.right_rad_s)
    m.cmd_changed = true;
  m.cmd = cmd;
}

void SimWorld::step() { impl_->step(); }

TrueBaseState SimWorld::truth() const {
  const Impl& m = *impl_;
  TrueBaseState s;
  s.pose = m.pose();
  const b2Rot q = m.base->GetTransform().q;
  const b2Vec2 v = m.base->GetLinearVelocity();
  s.vx_m_s = q.c * v.x + q.s * v.y;
  s.vy_m_s = -q.s * v.x + q.c * v.y;
  s.yaw_rate_rad_s = m.base->GetAngularVelocity();
  s.wheel_left_rad_s = m.ode.wheelSpeed(0);
  s.wheel_right_rad_s = m.ode.wheelSpeed(1);
  s.wheel_left_rad = m.ode.wheelAngle(0);
  s.wheel_right_rad = m.ode.wheelAngle(1);
  s.sway_x_m = m.ode.swayX();
  s.sway_y_m = m.ode.swayY();
  s.slip_left_m_s = m.slip_m_s[0];
  s.slip_right_m_s = m.slip_m_s[1];
  return s;
}

int SimWorld::collisions() const { return impl_->contacts.count; }

void SimWorld::placeRobot(const Pose2& pose) {
  Impl& m = *impl_;
  m.base->SetTransform(b2Vec2(static_cast<float>(pose.x_m), static_cast<float>(pose.y_m)),
                       static_cast<float>(pose.yaw_rad));
  m.base->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  m.base->SetAngularVelocity(0.0f);
  m.x_m = pose.x_m;
  m.y_m = pose.y_m;
  m.yaw_rad = pose.yaw_rad;
  m.ode.stopAt(time_s());
  m.cmd = WheelCommand{};  // stopped wheels stay stopped until the stack commands again
  m.cmd_changed = true;
  m.accel_x_m_s2 = m.accel_y_m_s2 = m.base_accel_y_m_s2 = 0.0;
  m.slip_m_s[0] = m.slip_m_s[1] = 0.0;
}

double SimWorld::time_s() const { return static_cast<double>(impl_->steps) * impl_->step_s; }

EncoderReading SimWorld::encoders() {
  Impl& m = *impl_;
  EncoderReading r;
  r.t_s = time_s();
  r.left_rad = m.ode.wheelAngle(0);
  r.right_rad = m.ode.wheelAngle(1);
  if (m.noise) {
    const EncoderParams& e = m.robot.encoders;
    if (e.ticks_per_rev > 0) {
      const double tick = 2.0 * std::numbers::pi / e.ticks_per_rev;
      r.left_rad = std::round(r.left_rad / tick) * tick;
      r.right_rad = std::round(r.right_rad / tick) * tick;
    }
    if (e.noise_std_rad > 0.0) {
      r.left_rad += e.noise_std_rad * m.encoder_rng.normal();
      r.right_rad += e.noise_std_rad * m.encoder_rng.normal();
    }
  }
  return r;
}

CompassReading SimWorld::compass() {
  Impl& m = *impl_;
  CompassReading r;
  r.t_s = time_s();
  r.yaw_rad = m.pose().yaw_rad;
  if (m.noise && m.robot.compass.noise_std_rad > 0.0) {
    r.yaw_rad = wrapAngle(r.yaw_rad + m.robot.compass.noise_std_rad * m.compass_rng.normal());
  }
  return r;
}

void SimWorld::setTorsoLift(double lift_m) { impl_->torso_lift_m = lift_m; }

void SimWorld::setLidarRate(double rate_hz) { impl_->lidar.setRate(rate_hz, time_s()); }

void SimWorld::limitLidarRange(double range_m) { impl_->lidar.setRangeLimit(range_m); }

const LidarScan* SimWorld::lidar() {
  Impl& m = *impl_;
  if (!m.robot.lidar.enabled) return nullptr;
  const double t = time_s();
  if (!m.lidar.due(t)) return nullptr;
  return &m.lidar.sweep(t, m.pose(), m.caster);
}

}  // namespace ab
