// One lockstep round trip of the Webots controller channel (webots/channel/abwb_channel.h)
// between this process, as the episode, and a controller process (webots_channel_controller.c,
// linked against libController): each iteration waits for the controller's step request, reads
// two commands, writes one encoder reading and answers. The time per iteration is the channel's
// cost per control step plus the controller's few wb_* calls; target <= 5 us.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <linux/futex.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "webots/channel/abwb_channel.h"

namespace {

// About 12 us of pause instructions (~58 ns each here): an answer that comes that fast is
// caught without a context switch; a slower one (a physics step, a Python control step) is
// slept for on the futex, so a loaded machine is not burnt spinning.
constexpr int spin_iterations = 200;

uint32_t load_acquire(const uint32_t* word) { return __atomic_load_n(word, __ATOMIC_ACQUIRE); }

abwb_device& add(abwb_region& r, const char* name, int type) {
  abwb_device& d = r.devices[r.device_count++];
  std::snprintf(d.name, sizeof d.name, "%s", name);
  d.type = type;
  d.linked = -1;
  d.max_velocity = 10.1523;
  d.max_acceleration = -1;
  return d;
}

// The episode's side: a region with the two wheels and their encoders, the controller started.
struct Episode {
  abwb_region* region = nullptr;
  pid_t child = -1;
  uint32_t seen = 0;
  double time_ms = 0.0;
  bool pending = false;  // a step request not answered yet

  Episode() {
    const int fd = memfd_create("abwb-bench", 0);
    if (fd < 0 || ftruncate(fd, sizeof(abwb_region)) != 0) throw std::runtime_error("memfd");
    void* memory = mmap(nullptr, sizeof(abwb_region), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (memory == MAP_FAILED) throw std::runtime_error("mmap");
    region = static_cast<abwb_region*>(memory);
    region->magic = ABWB_MAGIC;
    region->version = ABWB_VERSION;
    region->region_bytes = sizeof(abwb_region);
    region->basic_time_step_ms = 32.0;
    add(*region, "wheel_left_joint", ABWB_MOTOR).linked = 1;
    add(*region, "wheel_left_joint_sensor", ABWB_POSITION_SENSOR).linked = 0;
    add(*region, "wheel_right_joint", ABWB_MOTOR).linked = 3;
    add(*region, "wheel_right_joint_sensor", ABWB_POSITION_SENSOR).linked = 2;
    for (int i = 0; i < region->device_count; ++i) {
      region->commands[i].velocity = region->devices[i].max_velocity;
      region->commands[i].acceleration = -1;
      region->readings[i].sample_time_s = std::numeric_limits<double>::quiet_NaN();
    }
    child = fork();
    if (child == 0) {
      dup2(fd, ABWB_CHANNEL_FD);
      setenv(ABWB_CHANNEL_ENV, "3", 1);
      execl(AB_WEBOTS_BENCH_CONTROLLER, AB_WEBOTS_BENCH_CONTROLLER, static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fd);
  }

  // Waits for the next step request; false when the controller is gone.
  bool wait_request() {
    uint32_t* word = &region->client_seq;
    for (int i = 0; i < spin_iterations; ++i) {
      if (load_acquire(word) != seen) break;
      __builtin_ia32_pause();
    }
    while (load_acquire(word) == seen) {
      const timespec slice{0, 10'000'000};
      syscall(SYS_futex, word, FUTEX_WAIT, seen, &slice, nullptr, 0);
      int status = 0;
      if (load_acquire(word) == seen && waitpid(child, &status, WNOHANG) == child) return false;
    }
    seen = load_acquire(word);
    pending = region->request == ABWB_REQUEST_STEP;
    return pending;
  }

  void answer(bool end) {
    time_ms += 32.0;
    region->time_s = time_ms / 1000.0;
    const double v = region->commands[0].velocity;
    region->readings[1].sample_time_s = region->time_s;
    region->readings[1].values[0] += v * 0.032;
    if (end) region->ended = 1;
    pending = false;
    __atomic_fetch_add(&region->server_seq, 1u, __ATOMIC_RELEASE);
    syscall(SYS_futex, &region->server_seq, FUTEX_WAKE, 1, nullptr, nullptr, 0);
  }

  ~Episode() {
    if (pending) answer(true);
    int status = 0;
    waitpid(child, &status, 0);
    munmap(region, sizeof(abwb_region));
  }
};

void BM_WebotsChannelRoundTrip(benchmark::State& state) {
  Episode episode;
  if (!episode.wait_request()) {
    state.SkipWithError("the controller did not start");
    return;
  }
  for (auto _ : state) {
    episode.answer(false);
    if (!episode.wait_request()) {
      state.SkipWithError("the controller ended");
      return;
    }
  }
  state.counters["steps"] = static_cast<double>(state.iterations());
}
BENCHMARK(BM_WebotsChannelRoundTrip)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
