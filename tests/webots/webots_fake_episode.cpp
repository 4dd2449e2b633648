// The test-only episode of webots_fake_episode.hpp: builds a TIAGo-like channel region in a
// memfd, starts the controller with it as descriptor 3, and serves steps with synthetic
// readings until the episode's step budget ends or the controller exits.
#include "tests/webots/webots_fake_episode.hpp"

#include <fcntl.h>
#include <linux/futex.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace abwb_test {
namespace {

struct MotorSpec {
  const char* name;
  bool linear;
  double min_position, max_position, max_velocity, max_acceleration;
};

// The store's TIAGo: its motors (each with a "<name>_sensor") and sensors by their Webots names.
constexpr MotorSpec motors[] = {
    {"head_1_joint", false, -1.24, 1.24, 3.0, -1},
    {"head_2_joint", false, -0.98, 0.72, 3.0, -1},
    {"torso_lift_joint", true, 0.0, 0.35, 0.07, -1},
    {"arm_1_joint", false, 0.07, 2.68, 1.95, -1},
    {"arm_2_joint", false, -1.5, 1.02, 1.95, -1},
    {"arm_3_joint", false, -3.46, 1.5, 2.35, -1},
    {"arm_4_joint", false, -0.32, 2.29, 2.35, -1},
    {"arm_5_joint", false, -2.07, 2.07, 1.95, -1},
    {"arm_6_joint", false, -1.39, 1.39, 1.76, -1},
    {"arm_7_joint", false, -2.07, 2.07, 1.76, -1},
    {"wheel_left_joint", false, 0.0, 0.0, 10.1523, 5.0762},
    {"wheel_right_joint", false, 0.0, 0.0, 10.1523, 5.0762},
    {"gripper_left_finger_joint", true, 0.0, 0.045, 0.05, -1},
    {"gripper_right_finger_joint", true, 0.0, 0.045, 0.05, -1},
};

constexpr int display_side = 360;

uint64_t aligned(uint64_t bytes) { return (bytes + 63u) & ~uint64_t{63}; }

abwb_device& add(abwb_region& r, const std::string& name, int type) {
  abwb_device& d = r.devices[r.device_count++];
  std::snprintf(d.name, sizeof d.name, "%s", name.c_str());
  d.type = type;
  d.linked = -1;
  return d;
}

// Fills the device table; returns the bytes the bulk data needs after the region.
uint64_t build_devices(abwb_region& r) {
  for (const MotorSpec& m : motors) {
    const int motor = r.device_count;
    abwb_device& d = add(r, m.name, ABWB_MOTOR);
    d.linear = m.linear;
    d.min_position = m.min_position;
    d.max_position = m.max_position;
    d.max_velocity = m.max_velocity;
    d.max_acceleration = m.max_acceleration;
    d.max_torque = m.linear ? 100.0 : 40.0;
    d.linked = motor + 1;
    abwb_device& s = add(r, std::string(m.name) + "_sensor", ABWB_POSITION_SENSOR);
    s.linear = m.linear;
    s.linked = motor;
  }
  uint64_t offset = aligned(sizeof(abwb_region));
  abwb_device& lidar = add(r, "Hokuyo URG-04LX-UG01", ABWB_LIDAR);
  lidar.horizontal_resolution = fake_lidar_width;
  lidar.number_of_layers = 1;
  lidar.fov = 4.18879;
  lidar.vertical_fov = 0.0;
  lidar.min_range = 0.02;
  lidar.max_range = 5.6;
  lidar.frequency = 10.0;
  lidar.data_offset = offset;
  lidar.data_bytes = sizeof(float) * fake_lidar_width;
  offset = aligned(offset + lidar.data_bytes);
  abwb_device& camera = add(r, "camera", ABWB_CAMERA);
  camera.width = fake_camera_width;
  camera.height = fake_camera_height;
  camera.camera_fov = 2.0;
  camera.has_recognition = 1;
  camera.data_offset = offset;
  camera.data_bytes =
      4u * fake_camera_width * fake_camera_height + sizeof(abwb_recognized) * ABWB_MAX_RECOGNIZED;
  offset = aligned(offset + camera.data_bytes);
  abwb_device& display = add(r, "display", ABWB_DISPLAY);
  display.width = display_side;
  display.height = display_side;
  display.data_offset = offset;
  display.data_bytes = 4u * display_side * display_side;
  offset = aligned(offset + display.data_bytes);
  add(r, "compass", ABWB_COMPASS);
  add(r, "gps", ABWB_GPS);
  return offset;
}

void initial_commands(abwb_region& r) {
  for (int i = 0; i < r.device_count; ++i) {
    abwb_command& c = r.commands[i];
    c = abwb_command{};
    if (r.devices[i].type == ABWB_MOTOR) {
      c.target_position = 0.0;
      c.velocity = r.devices[i].max_velocity;
      c.acceleration = r.devices[i].max_acceleration;
    }
    r.readings[i].sample_time_s = std::numeric_limits<double>::quiet_NaN();
  }
}

void sample(abwb_region& r, int i, double time_s) {
  abwb_device& d = r.devices[i];
  abwb_reading& out = r.readings[i];
  uint8_t* bulk = reinterpret_cast<uint8_t*>(&r) + d.data_offset;
  out.sample_time_s = time_s;
  switch (d.type) {
    case ABWB_POSITION_SENSOR:
      out.values[0] = fake_position(i, time_s);
      break;
    case ABWB_COMPASS: {
      const auto v = fake_compass(time_s);
      std::memcpy(out.values, v.data(), sizeof out.values);
      break;
    }
    case ABWB_GPS: {
      const auto v = fake_gps(time_s);
      std::memcpy(out.values, v.data(), sizeof out.values);
      out.speed = fake_gps_speed();
      break;
    }
    case ABWB_LIDAR: {
      auto* ranges = reinterpret_cast<float*>(bulk);
      for (int layer = 0; layer < d.number_of_layers; ++layer) {
        for (int j = 0; j < d.horizontal_resolution; ++j) {
          ranges[layer * d.horizontal_resolution + j] = fake_range(layer, j);
        }
      }
      break;
    }
    case ABWB_CAMERA: {
      for (int y = 0; y < d.height; ++y) {
        for (int x = 0; x < d.width; ++x) {
          const auto p = fake_bgra(x, y);
          std::memcpy(bulk + 4 * (y * d.width + x), p.data(), 4);
        }
      }
      out.recognized_count = 0;
      if (r.commands[i].recognition_period_ms > 0) {
        auto* seen = reinterpret_cast<abwb_recognized*>(bulk + 4 * d.width * d.height);
        seen[0] = abwb_recognized{};
        seen[0].id = 7;
        seen[0].number_of_colors = 1;
        seen[0].position[0] = 0.5;
        seen[0].position[1] = 0.1;
        seen[0].position[2] = 0.2;
        seen[0].size[0] = 0.05;
        seen[0].size[1] = 0.05;
        seen[0].position_on_image[0] = 120;
        seen[0].position_on_image[1] = 60;
        seen[0].size_on_image[0] = 12;
        seen[0].size_on_image[1] = 10;
        seen[0].colors[2] = 1.0;
        std::snprintf(seen[0].model, sizeof seen[0].model, "%s", "blue block");
        out.recognized_count = 1;
      }
      break;
    }
    default:
      break;
  }
}

uint32_t load_acquire(const uint32_t* word) { return __atomic_load_n(word, __ATOMIC_ACQUIRE); }

}  // namespace

double fake_position(int device_index, double time_s) { return 0.1 * device_index + time_s; }
std::array<double, 3> fake_compass(double time_s) { return {time_s, 1.0, 0.0}; }
std::array<double, 3> fake_gps(double time_s) { return {1.0 + time_s, 2.0, 0.095}; }
double fake_gps_speed() { return 0.5; }
float fake_range(int layer, int column) {
  if (column % 10 == 9) return std::numeric_limits<float>::infinity();
  return 1.0f + 0.001f * static_cast<float>(column) + static_cast<float>(layer);
}
std::array<uint8_t, 4> fake_bgra(int x, int y) {
  return {static_cast<uint8_t>(x % 256), static_cast<uint8_t>(y % 256),
          static_cast<uint8_t>((x + y) % 256), 255};
}

int FakeRun::device(const std::string& name) const {
  for (size_t i = 0; i < device_names.size(); ++i) {
    if (device_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::array<uint8_t, 4> FakeRun::display_pixel(int x, int y) const {
  const size_t p =
      4u * (static_cast<size_t>(y) * static_cast<size_t>(display_width) + static_cast<size_t>(x));
  return {display_rgba[p], display_rgba[p + 1], display_rgba[p + 2], display_rgba[p + 3]};
}

FakeRun run_fake_episode(const std::vector<std::string>& argv, const FakeOptions& options,
                         const std::string& library, const std::string& python_path) {
  // The region: header, device table, then the bulk data.
  abwb_region probe{};
  const uint64_t bytes = build_devices(probe);
  const int fd = memfd_create("abwb-fake-episode", 0);
  const int out_fd = memfd_create("abwb-fake-output", 0);
  if (fd < 0 || out_fd < 0 || ftruncate(fd, static_cast<off_t>(bytes)) != 0) {
    throw std::runtime_error("memfd");
  }
  void* memory = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (memory == MAP_FAILED) throw std::runtime_error("mmap");
  auto* r = static_cast<abwb_region*>(memory);
  std::memcpy(r, &probe, sizeof probe);
  r->magic = ABWB_MAGIC;
  r->version = ABWB_VERSION;
  r->region_bytes = bytes;
  r->basic_time_step_ms = options.basic_time_step_ms;
  std::snprintf(r->robot_name, sizeof r->robot_name, "%s", "TIAGo Steel");
  std::snprintf(r->robot_model, sizeof r->robot_model, "%s", "PAL Robotics - TIAGo Steel");
  std::snprintf(r->custom_data, sizeof r->custom_data, "%s", options.custom_data.c_str());
  initial_commands(*r);

  FakeRun run;
  for (int i = 0; i < r->device_count; ++i) run.device_names.emplace_back(r->devices[i].name);

  const pid_t child = fork();
  if (child == 0) {
    dup2(fd, ABWB_CHANNEL_FD);
    dup2(out_fd, 1);
    dup2(out_fd, 2);
    setenv(ABWB_CHANNEL_ENV, "3", 1);
    if (!library.empty()) setenv("AISLEBENCH_WEBOTS_LIBRARY", library.c_str(), 1);
    if (!python_path.empty()) setenv("PYTHONPATH", python_path.c_str(), 1);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::perror("execvp");
    _exit(127);
  }

  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options.wall_limit_s);
  int status = 0;
  bool exited = false;
  uint32_t seen = 0;
  std::array<double, ABWB_MAX_DEVICES> next_due_ms{};
  std::array<int, ABWB_MAX_DEVICES> period_seen{};
  double time_ms = 0.0;
  while (!exited) {
    // Wait for the controller's next request or its exit.
    while (load_acquire(&r->client_seq) == seen) {
      const timespec slice{0, 2'000'000};
      syscall(SYS_futex, &r->client_seq, FUTEX_WAIT, seen, &slice, nullptr, 0);
      if (load_acquire(&r->client_seq) != seen) break;
      if (waitpid(child, &status, WNOHANG) == child) {
        exited = true;
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        run.timed_out = true;
        kill(child, SIGKILL);
        waitpid(child, &status, 0);
        exited = true;
        break;
      }
    }
    if (exited) break;
    seen = load_acquire(&r->client_seq);
    if (r->request == ABWB_REQUEST_FAIL) {
      run.fail_message = r->message;
      waitpid(child, &status, 0);
      exited = true;
      break;
    }
    // A step: apply (record) the commands, simulate, write the readings that fell due.
    run.commands.emplace_back(r->commands, r->commands + r->device_count);
    run.step_ms.push_back(r->step_ms);
    const double dt = options.basic_time_step_ms;
    const double steps = std::max(1.0, std::ceil(r->step_ms / dt));
    const double before_ms = time_ms;
    time_ms += steps * dt;
    r->time_s = time_ms / 1000.0;
    for (int i = 0; i < r->device_count; ++i) {
      const int period = r->commands[i].sampling_period_ms;
      if (period != period_seen[i]) {
        period_seen[i] = period;
        next_due_ms[i] = before_ms + period;
      }
      if (period > 0 && time_ms >= next_due_ms[i]) {
        sample(*r, i, r->time_s);
        next_due_ms[i] = time_ms + period;
      }
    }
    run.steps_served++;
    if (run.steps_served >= options.steps) r->ended = 1;
    __atomic_fetch_add(&r->server_seq, 1u, __ATOMIC_RELEASE);
    syscall(SYS_futex, &r->server_seq, FUTEX_WAKE, 1, nullptr, nullptr, 0);
  }
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);

  run.custom_data = r->custom_data;
  for (int i = 0; i < r->device_count; ++i) {
    if (r->devices[i].type != ABWB_DISPLAY) continue;
    run.display_width = r->devices[i].width;
    run.display_height = r->devices[i].height;
    const uint8_t* p = reinterpret_cast<uint8_t*>(r) + r->devices[i].data_offset;
    run.display_rgba.assign(p, p + r->devices[i].data_bytes);
  }
  const off_t size = lseek(out_fd, 0, SEEK_END);
  run.output.resize(static_cast<size_t>(size));
  if (size > 0 && pread(out_fd, run.output.data(), static_cast<size_t>(size), 0) != size) {
    run.output.clear();
  }
  munmap(memory, bytes);
  close(fd);
  close(out_fd);
  return run;
}

}  // namespace abwb_test
