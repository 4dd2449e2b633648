// A test-only episode for the Webots controller library: a channel region with a device table
// like the store's TIAGo, a controller process started on it (descriptor 3, as aislebench's
// host starts one), and N steps served with synthetic readings. What the controller asked for
// (the commands at each step, its custom data, the display's pixels, a failure's message) and
// what it printed come back in a FakeRun. No part of aislebench's own host is used.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "webots/channel/abwb_channel.h"

namespace abwb_test {

struct FakeOptions {
  int steps = 5;  // the episode ends (step returns -1) after this many steps
  double basic_time_step_ms = 32.0;
  std::string custom_data = "";  // the world's customData
  double wall_limit_s = 30.0;    // a controller that takes longer is killed
};

struct FakeRun {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  bool timed_out = false;
  int steps_served = 0;
  std::vector<int> step_ms;  // what each step asked for
  std::string fail_message;  // with ABWB_REQUEST_FAIL
  std::string output;        // the controller's stdout and stderr
  std::string custom_data;   // at the end
  // The commands as the episode saw them at each step (index: step), one per device.
  std::vector<std::vector<abwb_command>> commands;
  std::vector<std::string> device_names;
  // The display's RGBA image at the end.
  int display_width = 0, display_height = 0;
  std::vector<uint8_t> display_rgba;

  int device(const std::string& name) const;  // index, -1 when absent
  std::array<uint8_t, 4> display_pixel(int x, int y) const;
};

// The synthetic readings the fake episode writes, so tests can predict them.
double fake_position(int device_index, double time_s);
std::array<double, 3> fake_compass(double time_s);
std::array<double, 3> fake_gps(double time_s);
double fake_gps_speed();
float fake_range(int layer, int column);         // +inf for every 10th column
std::array<uint8_t, 4> fake_bgra(int x, int y);  // the camera's pixel
constexpr int fake_lidar_width = 667, fake_camera_width = 240, fake_camera_height = 135;

// Runs `argv` (argv[0] found on PATH or a path) as the episode's controller. `library` is the
// libController.so path given as AISLEBENCH_WEBOTS_LIBRARY, `python_path` the PYTHONPATH.
FakeRun run_fake_episode(const std::vector<std::string>& argv, const FakeOptions& options,
                         const std::string& library = "", const std::string& python_path = "");

}  // namespace abwb_test
