// The controller's side of the lockstep channel: maps the region handed over as descriptor
// ABWB_CHANNEL_FD, checks it, and runs the per-step exchange with the episode (spin briefly,
// then sleep on the futex; an episode that is gone ends the controller).
#include "webots/controller/client.hpp"

#include <linux/futex.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace abwb {
namespace {

// About 12 us of pause instructions (~58 ns each here): an answer that comes that fast is
// caught without a context switch; a slower one (a physics step, a Python control step) is
// slept for on the futex, so a loaded machine is not burnt spinning.
constexpr int spin_iterations = 200;
constexpr long wait_slice_ns = 100'000'000;  // how often a sleeping controller checks its parent

[[noreturn]] void refuse_start(const char* why) {
  std::fprintf(stderr,
               "Error: this Webots controller runs inside aislebench episodes only (%s).\n"
               "Start it with `aislebench run SCENARIO --controller FILE`.\n",
               why);
  std::exit(1);
}

abwb_region* map_region() {
  const char* value = std::getenv(ABWB_CHANNEL_ENV);
  if (value == nullptr) refuse_start(ABWB_CHANNEL_ENV " is not set");
  char* end = nullptr;
  const long fd = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || fd != ABWB_CHANNEL_FD) {
    refuse_start(ABWB_CHANNEL_ENV " does not name descriptor 3");
  }
  struct stat info {};
  if (fstat(static_cast<int>(fd), &info) != 0) refuse_start("descriptor 3 is not open");
  if (static_cast<size_t>(info.st_size) < sizeof(abwb_region)) {
    refuse_start("descriptor 3 is not an aislebench channel");
  }
  void* memory = mmap(nullptr, static_cast<size_t>(info.st_size), PROT_READ | PROT_WRITE,
                      MAP_SHARED, static_cast<int>(fd), 0);
  if (memory == MAP_FAILED) refuse_start("descriptor 3 cannot be mapped");
  auto* region = static_cast<abwb_region*>(memory);
  if (region->magic != ABWB_MAGIC) refuse_start("descriptor 3 is not an aislebench channel");
  if (region->version != ABWB_VERSION) {
    refuse_start("the channel's version differs from this libController's");
  }
  if (region->region_bytes > static_cast<uint64_t>(info.st_size) || region->device_count < 0 ||
      region->device_count > ABWB_MAX_DEVICES) {
    refuse_start("the channel's region is malformed");
  }
  return region;
}

uint32_t load_acquire(const uint32_t* word) { return __atomic_load_n(word, __ATOMIC_ACQUIRE); }

void futex_wake(uint32_t* word) { syscall(SYS_futex, word, FUTEX_WAKE, 1, nullptr, nullptr, 0); }

// Spinning helps only when the episode runs on another core: on one it only delays it.
int spins_for_this_machine() {
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  return sched_getaffinity(0, sizeof cpus, &cpus) == 0 && CPU_COUNT(&cpus) < 2 ? 0
                                                                               : spin_iterations;
}

// Waits for the episode to answer (server_seq no longer `seen`).
void wait_for_episode(Client& c, uint32_t seen) {
  uint32_t* word = &c.region->server_seq;
  for (int i = 0; i < c.spins; ++i) {
    if (load_acquire(word) != seen) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  const timespec slice{0, wait_slice_ns};
  while (load_acquire(word) == seen) {
    syscall(SYS_futex, word, FUTEX_WAIT, seen, &slice, nullptr, 0);
    if (load_acquire(word) != seen) return;
    // The episode that started us is gone: nothing will ever answer.
    if (getppid() != c.parent_pid) _exit(1);
  }
}

}  // namespace

Client& client() {
  static Client instance;  // the process's one channel (see client.hpp)
  if (instance.region == nullptr) {
    instance.region = map_region();
    instance.parent_pid = static_cast<int>(getppid());
    instance.spins = spins_for_this_machine();
    instance.caches.resize(static_cast<size_t>(instance.region->device_count));
  }
  return instance;
}

int step(int duration_ms) {
  Client& c = client();
  if (c.ended) return -1;
  abwb_region* r = c.region;
  r->step_ms = duration_ms;
  r->request = ABWB_REQUEST_STEP;
  const uint32_t seen = load_acquire(&r->server_seq);
  __atomic_fetch_add(&r->client_seq, 1u, __ATOMIC_RELEASE);
  futex_wake(&r->client_seq);
  wait_for_episode(c, seen);
  if (r->ended != 0) {
    c.ended = true;
    return -1;
  }
  return 0;
}

void fail(const std::string& message) {
  std::fprintf(stderr, "Error: %s\n", message.c_str());
  std::fflush(stderr);
  Client& c = client();
  abwb_region* r = c.region;
  std::snprintf(r->message, sizeof r->message, "%s", message.c_str());
  r->request = ABWB_REQUEST_FAIL;
  __atomic_fetch_add(&r->client_seq, 1u, __ATOMIC_RELEASE);
  futex_wake(&r->client_seq);
  std::fflush(stdout);
  std::exit(1);
}

int index_of(WbDeviceTag tag) { return static_cast<int>(tag) - 1; }

const abwb_device* device_of(WbDeviceTag tag, int type, const char* function) {
  Client& c = client();
  const int i = index_of(tag);
  if (i < 0 || i >= c.region->device_count || c.region->devices[i].type != type) {
    std::fprintf(stderr, "Error: %s(): invalid device tag.\n", function);
    return nullptr;
  }
  return &c.region->devices[i];
}

abwb_command& command_of(WbDeviceTag tag) { return client().region->commands[index_of(tag)]; }

const abwb_reading& reading_of(WbDeviceTag tag) { return client().region->readings[index_of(tag)]; }

DeviceCache& cache_of(WbDeviceTag tag) {
  return client().caches[static_cast<size_t>(index_of(tag))];
}

uint8_t* bulk_of(const abwb_device& device) {
  return reinterpret_cast<uint8_t*>(client().region) + device.data_offset;
}

bool has_sample(WbDeviceTag tag) {
  return command_of(tag).sampling_period_ms > 0 && !std::isnan(reading_of(tag).sample_time_s);
}

}  // namespace abwb
