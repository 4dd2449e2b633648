// The Webots controller as a robot program; see webots_program.hpp.
#include "webots/host/webots_program.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thread>

namespace ab::webots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Webots' default position controller: velocity = P * error, within the motor's speed.
constexpr double kPositionGain_1_s = 10.0;

bool isArmJoint(const std::string& name, int& joint) {
  for (int j = 0; j < kArmJointCount; ++j)
    if (name == kArmJointNames[j]) {
      joint = j;
      return true;
    }
  return false;
}

double clampToLimits(const abwb_device& d, double position) {
  if (d.min_position == 0.0 && d.max_position == 0.0) return position;  // no limits
  return std::clamp(position, d.min_position, d.max_position);
}

// A motor's position target as the joint follows it: velocity control (an infinite target)
// runs the joint to the limit its speed points at.
double jointTarget(const abwb_device& d, const abwb_command& c) {
  if (std::isinf(c.target_position)) {
    const double dir = c.target_position > 0 ? 1.0 : -1.0;
    return c.velocity * dir >= 0 ? d.max_position : d.min_position;
  }
  return clampToLimits(d, c.target_position);
}

}  // namespace

WebotsProgram::WebotsProgram(const RobotKnowledge& knowledge, RobotDevices devices,
                             ControllerLaunch launch, WebotsRunOptions options)
    : knowledge_(knowledge),
      devices_(std::move(devices)),
      launch_(std::move(launch)),
      options_(std::move(options)),
      region_(devices_.layOut(ChannelRegion::bulkStart())),
      state_(devices_.devices.size()),
      basic_step_s_(devices_.basic_time_step_ms / 1000.0),
      head_pan_rad_(knowledge.robot.camera.head_pan_rad),
      head_tilt_rad_(knowledge.robot.camera.head_tilt_rad) {
  abwb_region& h = region_.header();
  h.basic_time_step_ms = devices_.basic_time_step_ms;
  std::snprintf(h.robot_name, sizeof h.robot_name, "%s", devices_.name.c_str());
  std::snprintf(h.robot_model, sizeof h.robot_model, "%s", devices_.model.c_str());
  std::snprintf(h.custom_data, sizeof h.custom_data, "%s", devices_.custom_data.c_str());
  h.device_count = static_cast<int32_t>(devices_.devices.size());
  for (std::size_t i = 0; i < devices_.devices.size(); ++i) {
    const abwb_device& d = devices_.devices[i];
    h.devices[i] = d;
    abwb_command& c = h.commands[i];
    c.target_position = 0.0;
    c.velocity = d.type == ABWB_MOTOR ? d.max_velocity : 0.0;
    c.acceleration = d.max_acceleration;
    abwb_reading& r = h.readings[i];
    r.sample_time_s = kNaN;  // nothing sampled yet: the controller reads NaN
    r.values[0] = r.values[1] = r.values[2] = r.speed = kNaN;
  }
  // The joints start where the robot is: a motor's target is its joint's position (the arm's
  // first reading, the head as the robot starts, the wheels at 0).
}

WebotsProgram::~WebotsProgram() {
  if (process_ && !process_->poll().ended) {
    // The episode is over: the controller's step returns -1 and it may end by itself, as
    // Webots lets it; then it is ended.
    region_.header().ended = 1;
    region_.release();
    for (int i = 0; i < 200 && !process_->poll().ended; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    process_->kill();
  }
  keepLogs();
}

std::string WebotsProgram::controllerName() const {
  const std::size_t slash = launch_.file.rfind('/');
  return slash == std::string::npos ? launch_.file : launch_.file.substr(slash + 1);
}

void WebotsProgram::begin(SensorPort& sensors, const RunStart& run) {
  (void)run;  // a Webots controller runs once; later runs of a mission go on with it
  if (process_) return;
  // The encoders and compass cost nothing: the port samples them every step, and a device
  // reads them at its own period.
  sensors.enable(Sensor::Encoders, basic_step_s_);
  sensors.enable(Sensor::Compass, basic_step_s_);
  const ArmReading arm = sensors.arm();
  abwb_region& h = region_.header();
  for (std::size_t i = 0; i < devices_.devices.size(); ++i) {
    const abwb_device& d = devices_.devices[i];
    int joint = -1;
    if (d.type != ABWB_MOTOR) continue;
    if (isArmJoint(d.name, joint)) h.commands[i].target_position = arm.joints[joint];
    if (std::strstr(d.name, "finger")) h.commands[i].target_position = arm.finger_m;
    if (!std::strcmp(d.name, "head_1_joint")) h.commands[i].target_position = head_pan_rad_;
    if (!std::strcmp(d.name, "head_2_joint")) h.commands[i].target_position = head_tilt_rad_;
  }
  process_.emplace(launch_, region_.fd());
}

void WebotsProgram::step(SensorPort& sensors, CommandSink& commands) {
  if (ended_) return;
  const double t = sensors.time_s();
  if (started_) sample(sensors, t);
  if (--steps_left_ <= 0) {
    if (started_) {
      region_.header().time_s = t;
      region_.release();
    }
    started_ = true;
    if (!awaitRequest()) return;
    readCommands(sensors, t);
    const double ms = std::max(1, region_.header().step_ms);
    steps_left_ = std::max(1, static_cast<int>(std::ceil(ms / devices_.basic_time_step_ms - 1e-9)));
  }
  drive(sensors, commands);
}

bool WebotsProgram::awaitRequest() {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    if (region_.waitForRequest(0.05)) break;
    const ControllerEnd& e = process_->poll();
    if (e.ended) {
      if (e.clean)
        end("");
      else {
        const std::string tail = process_->logTail(1);
        end("controller '" + controllerName() + "' " + e.description +
            (tail.empty() ? "" : ": " + tail));
      }
      return false;
    }
    // Wall time only decides whether a hung controller is given up on, never a result.
    const double waited_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (waited_s > options_.step_wall_limit_s) {
      process_->kill();
      char text[160];
      std::snprintf(text, sizeof text,
                    "controller '%s' did not return to step within %g s of wall time (killed)",
                    controllerName().c_str(), options_.step_wall_limit_s);
      end(text);
      return false;
    }
  }
  const abwb_region& h = region_.header();
  if (h.request == ABWB_REQUEST_FAIL) {
    end("controller '" + controllerName() +
        "': " + std::string(h.message, strnlen(h.message, sizeof h.message)));
    process_->kill();
    return false;
  }
  return true;
}

void WebotsProgram::end(const std::string& failure) {
  ended_ = true;
  failure_ = failure;
}

void WebotsProgram::readCommands(SensorPort& sensors, double t_s) {
  abwb_region& h = region_.header();
  parseCustomData();
  for (std::size_t i = 0; i < devices_.devices.size(); ++i) {
    const abwb_device& d = devices_.devices[i];
    DeviceState& s = state_[i];
    const int period = std::max(0, h.commands[i].sampling_period_ms);
    const int recognition =
        d.has_recognition ? std::max(0, h.commands[i].recognition_period_ms) : 0;
    if (d.type == ABWB_MOTOR || d.type == ABWB_DISPLAY ||
        (period == s.period_ms && recognition == s.recognition_ms))
      continue;
    // Webots: the first sample comes one period after enabling.
    s.period_ms = period;
    s.recognition_ms = recognition;
    s.next_due_s = t_s + period / 1000.0;
    if (d.type == ABWB_LIDAR) sensors.enable(Sensor::Lidar, period / 1000.0);
    if (d.type == ABWB_CAMERA) {
      // The recognition sees what the camera renders: the camera runs for either.
      const int either =
          period && recognition ? std::min(period, recognition) : std::max(period, recognition);
      sensors.enable(Sensor::Camera, either / 1000.0);
    }
    if (d.type == ABWB_GPS && period > 0) sensors.enable(Sensor::Gps, basic_step_s_);
  }
}

void WebotsProgram::sample(SensorPort& sensors, double t_s) {
  abwb_region& h = region_.header();
  std::optional<EncoderReading> wheels;
  std::optional<ArmReading> arm;
  for (std::size_t i = 0; i < devices_.devices.size(); ++i) {
    const abwb_device& d = devices_.devices[i];
    DeviceState& s = state_[i];
    abwb_reading& r = h.readings[i];
    if (s.period_ms <= 0 && s.recognition_ms <= 0) continue;
    if (d.type == ABWB_LIDAR) {  // a sweep as the lidar completes one
      if (const LidarScan* scan = sensors.lidar()) {
        float* out = reinterpret_cast<float*>(region_.at(d.data_offset));
        const std::size_t n = std::min<std::size_t>(
            scan->ranges_m.size(), static_cast<std::size_t>(d.horizontal_resolution));
        // Webots orders a scan from left to right: the last ray of ours (counter-clockwise) first.
        for (std::size_t k = 0; k < n; ++k)
          out[k] = static_cast<float>(scan->ranges_m[scan->ranges_m.size() - 1 - k]);
        r.sample_time_s = t_s;
      }
      continue;
    }
    if (d.type == ABWB_CAMERA) {  // a frame as the camera takes one
      const CameraImage* frame = sensors.camera();
      if (!frame) continue;
      std::uint8_t* out = region_.at(d.data_offset);
      const std::size_t px = static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height);
      if (s.period_ms > 0 && frame->rgb.size() == 3 * px) {
        for (std::size_t k = 0; k < px; ++k) {  // RGB to Webots' BGRA
          out[4 * k + 0] = frame->rgb[3 * k + 2];
          out[4 * k + 1] = frame->rgb[3 * k + 1];
          out[4 * k + 2] = frame->rgb[3 * k + 0];
          out[4 * k + 3] = 255;
        }
        r.sample_time_s = t_s;
      }
      if (s.recognition_ms > 0) writeRecognized(sensors.recognition(), out + 4 * px, r);
      continue;
    }
    if (t_s + 1e-9 < s.next_due_s) continue;
    while (s.next_due_s <= t_s + 1e-9) s.next_due_s += s.period_ms / 1000.0;
    r.sample_time_s = t_s;
    if (d.type == ABWB_COMPASS) {
      // The north vector (+y of the world: Webots' ENU) in the robot's frame.
      const double yaw = sensors.compass().yaw_rad;
      r.values[0] = std::sin(yaw);
      r.values[1] = std::cos(yaw);
      r.values[2] = 0.0;
    } else if (d.type == ABWB_GPS) {
      const GpsReading g = sensors.gps();
      r.values[0] = g.x_m;
      r.values[1] = g.y_m;
      r.values[2] = g.z_m;
      r.speed = g.speed_m_s;
    } else if (d.type == ABWB_POSITION_SENSOR) {
      const std::string name = d.name;
      int joint = -1;
      if (name == "wheel_left_joint_sensor" || name == "wheel_right_joint_sensor") {
        if (!wheels) wheels = sensors.encoders();
        r.values[0] = name == "wheel_left_joint_sensor" ? wheels->left_rad : wheels->right_rad;
      } else if (name == "head_1_joint_sensor") {
        r.values[0] = head_pan_rad_;
      } else if (name == "head_2_joint_sensor") {
        r.values[0] = head_tilt_rad_;
      } else {
        if (!arm) arm = sensors.arm();
        r.values[0] = name.find("finger") != std::string::npos             ? arm->finger_m
                      : isArmJoint(name.substr(0, name.size() - 7), joint) ? arm->joints[joint]
                                                                           : kNaN;
      }
    }
  }
}

void WebotsProgram::writeRecognized(const std::vector<RecognizedObject>* seen, std::uint8_t* at,
                                    abwb_reading& reading) {
  auto* objects = reinterpret_cast<abwb_recognized*>(at);
  const std::size_t n = seen ? std::min<std::size_t>(seen->size(), ABWB_MAX_RECOGNIZED) : 0;
  for (std::size_t k = 0; k < n; ++k) {
    const RecognizedObject& o = (*seen)[k];
    abwb_recognized out{};
    out.id = o.id;
    out.number_of_colors = 1;
    for (int a = 0; a < 3; ++a) out.position[a] = o.position_m[a];
    out.orientation[2] = 1.0;  // axis z, angle 0: the blocks stand upright
    out.size[0] = o.size_m[0];
    out.size[1] = o.size_m[1];
    out.position_on_image[0] = static_cast<int32_t>(o.u_px);
    out.position_on_image[1] = static_cast<int32_t>(o.v_px);
    out.size_on_image[0] = o.width_px;
    out.size_on_image[1] = o.height_px;
    for (int a = 0; a < 3; ++a) out.colors[a] = o.color[a];
    std::snprintf(out.model, sizeof out.model, "%s", o.model);
    objects[k] = out;
  }
  reading.recognized_count = static_cast<int32_t>(n);
}

void WebotsProgram::drive(SensorPort& sensors, CommandSink& commands) {
  const abwb_region& h = region_.header();
  WheelCommand wheels;
  ArmCommand arm;
  if (arm_sent_) {
    arm = *arm_sent_;
  } else {
    const ArmReading now = sensors.arm();
    arm.joints = now.joints;
    arm.finger_m = now.finger_m;
  }
  ArmJointArray speeds{};
  double fingers_m = 0.0;
  double finger_speed_m_s = std::numeric_limits<double>::infinity();
  int finger_count = 0;
  HeadCommand head{head_pan_rad_, head_tilt_rad_};
  std::optional<EncoderReading> enc;
  for (std::size_t i = 0; i < devices_.devices.size(); ++i) {
    const abwb_device& d = devices_.devices[i];
    if (d.type != ABWB_MOTOR) continue;
    const abwb_command& c = h.commands[i];
    const std::string name = d.name;
    const bool left = name == "wheel_left_joint";
    if (left || name == "wheel_right_joint") {
      double speed = 0.0;
      if (std::isinf(c.target_position)) {
        speed = std::clamp(c.velocity, -d.max_velocity, d.max_velocity);
      } else {  // position control of a wheel, as Webots' P controller does it
        if (!enc) enc = sensors.encoders();
        const double at = left ? enc->left_rad : enc->right_rad;
        const double limit = std::min(std::fabs(c.velocity), d.max_velocity);
        speed = std::clamp(kPositionGain_1_s * (c.target_position - at), -limit, limit);
      }
      (left ? wheels.left_rad_s : wheels.right_rad_s) = speed;
      continue;
    }
    int joint = -1;
    // A joint moves at the speed set (Webots' setVelocity in position control), within its limit.
    const double speed = std::min(std::fabs(c.velocity), d.max_velocity);
    if (isArmJoint(name, joint)) {
      arm.joints[joint] = jointTarget(d, c);
      speeds[joint] = speed;
    } else if (name.find("finger") != std::string::npos) {
      fingers_m += jointTarget(d, c);
      finger_speed_m_s = std::min(finger_speed_m_s, speed);
      ++finger_count;
    } else if (name == "head_1_joint") {
      head.pan_rad = jointTarget(d, c);
    } else if (name == "head_2_joint") {
      head.tilt_rad = jointTarget(d, c);
    }
  }
  if (finger_count) {  // one gripper drives both fingers
    arm.finger_m = fingers_m / finger_count;
    // A finger set to speed 0 stands still in Webots; the gripper here then moves at its slowest.
    arm.finger_speed_m_s = std::max(finger_speed_m_s, 1e-6);
  }
  arm.joint_speed = speeds;
  commands.setWheels(wheels);
  if (!arm_sent_ || arm.joints != arm_sent_->joints || arm.finger_m != arm_sent_->finger_m ||
      arm.joint_speed != arm_sent_->joint_speed ||
      arm.finger_speed_m_s != arm_sent_->finger_speed_m_s) {
    commands.setArm(arm);
    arm_sent_ = arm;
  }
  if (!head_sent_ || head.pan_rad != head_sent_->pan_rad || head.tilt_rad != head_sent_->tilt_rad) {
    commands.setHead(head);
    head_sent_ = head;
    head_pan_rad_ = head.pan_rad;
    head_tilt_rad_ = head.tilt_rad;
  }
}

// customData "pose X Y YAW" (metres, radians, world frame as the GPS and compass measure it):
// the controller's own pose belief, scored like any program's.
void WebotsProgram::parseCustomData() {
  const abwb_region& h = region_.header();
  const std::string data(h.custom_data, strnlen(h.custom_data, sizeof h.custom_data));
  const std::size_t at = data.find("pose ");
  if (at == std::string::npos) return;
  std::istringstream in(data.substr(at + 5));
  in.imbue(std::locale::classic());
  double x = 0, y = 0, yaw = 0;
  if (in >> x >> y >> yaw && std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw))
    reported_ = Pose2{x, y, yaw};
}

void WebotsProgram::report(StepReport& out) const {
  if (!reported_) return;  // not told: the drift and localisation columns stay empty
  out.world_pose = *reported_;
  out.odometry_pose = knowledge_.start.between(*reported_);  // the run's frame: the start told
}

void WebotsProgram::keepLogs() {
  if (options_.log_dir.empty() || !process_) return;
  const std::string stem = options_.log_dir + "/" + options_.log_name;
  std::ofstream(stem + ".log", std::ios::binary) << process_->log();
  for (std::size_t i = 0; i < devices_.devices.size(); ++i) {
    const abwb_device& d = devices_.devices[i];
    if (d.type != ABWB_DISPLAY || !d.data_bytes) continue;
    const cv::Mat rgba(d.height, d.width, CV_8UC4, region_.at(d.data_offset));
    cv::Mat bgra;
    cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
    cv::imwrite(stem + "_" + d.name + ".png", bgra);
  }
}

}  // namespace ab::webots
