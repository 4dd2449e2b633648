// The episode's end of the controller channel; see channel_region.hpp.
#include "webots/host/channel_region.hpp"

#include <linux/futex.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ab::webots {
namespace {

std::runtime_error systemError(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

// A shared (not process-private) futex: the controller is another process.
long futex(std::uint32_t* word, int op, std::uint32_t value, const timespec* timeout) {
  return syscall(SYS_futex, word, op, value, timeout, nullptr, 0);
}

}  // namespace

std::uint64_t ChannelRegion::bulkStart() {
  return (sizeof(abwb_region) + 63) / 64 * 64;  // cache-line aligned
}

ChannelRegion::ChannelRegion(std::size_t bulk_bytes) : bytes_(bulkStart() + bulk_bytes) {
  fd_ = memfd_create("aislebench-webots-channel", MFD_CLOEXEC);
  if (fd_ < 0) throw systemError("cannot create the controller channel");
  if (ftruncate(fd_, static_cast<off_t>(bytes_)) != 0) {
    close(fd_);
    throw systemError("cannot size the controller channel");
  }
  void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
  if (p == MAP_FAILED) {
    close(fd_);
    throw systemError("cannot map the controller channel");
  }
  base_ = static_cast<std::uint8_t*>(p);  // a fresh memfd reads as zeros
  header_ = reinterpret_cast<abwb_region*>(base_);
  header_->magic = ABWB_MAGIC;
  header_->version = ABWB_VERSION;
  header_->region_bytes = bytes_;
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  if (sched_getaffinity(0, sizeof cpus, &cpus) == 0 && CPU_COUNT(&cpus) < 2) spin_iterations_ = 0;
}

ChannelRegion::~ChannelRegion() {
  if (base_) munmap(base_, bytes_);
  if (fd_ >= 0) close(fd_);
}

bool ChannelRegion::waitForRequest(double slice_s) {
  std::uint32_t* word = &header_->client_seq;
  // A controller on another core usually answers within microseconds: spin a little (about
  // 12 us) before sleeping. On one core spinning only delays the controller.
  for (int i = 0; i < spin_iterations_; ++i) {
    if (__atomic_load_n(word, __ATOMIC_ACQUIRE) != seen_client_seq_) {
      seen_client_seq_ = __atomic_load_n(word, __ATOMIC_ACQUIRE);
      return true;
    }
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  timespec timeout{};
  timeout.tv_sec = static_cast<time_t>(slice_s);
  timeout.tv_nsec = static_cast<long>((slice_s - std::floor(slice_s)) * 1e9);
  futex(word, FUTEX_WAIT, seen_client_seq_, &timeout);
  const std::uint32_t now = __atomic_load_n(word, __ATOMIC_ACQUIRE);
  if (now == seen_client_seq_) return false;
  seen_client_seq_ = now;
  return true;
}

void ChannelRegion::release() {
  __atomic_add_fetch(&header_->server_seq, 1u, __ATOMIC_RELEASE);
  futex(&header_->server_seq, FUTEX_WAKE, 1, nullptr);
}

}  // namespace ab::webots
