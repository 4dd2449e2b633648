// The shared breadcrumb page; see breadcrumbs.hpp. Two label slots and an atomic index: the
// worker writes the slot not in use and then flips the index, so a worker killed in the middle
// of a write still leaves the previous label whole.
#include "batch/plugins/breadcrumbs.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace ab {

struct Breadcrumbs::Page {
  static constexpr std::size_t kLabelBytes = 240;
  std::atomic<std::uint32_t> slot;           // which of `labels` is current
  std::atomic<std::uint32_t> out_of_memory;  // 1 once an allocation failed under the limit
  std::uint32_t length[2];
  char labels[2][kLabelBytes];
};
static_assert(std::atomic<std::uint32_t>::is_always_lock_free);

namespace {
constexpr std::size_t kPageBytes = 4096;
static_assert(sizeof(std::uint32_t) * 4 + 2 * 240 <= kPageBytes);

void* mapPage(int fd) {
  void* page = mmap(nullptr, kPageBytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (page == MAP_FAILED) throw std::runtime_error("cannot map the breadcrumb page");
  return page;
}
}  // namespace

Breadcrumbs Breadcrumbs::create() {
  const int low = memfd_create("aislebench-breadcrumbs", MFD_CLOEXEC);
  // Above the descriptors a worker is handed its page and channel on: a page that happened to
  // get number 4 would be "moved" onto itself when a worker starts and keep its close-on-exec.
  const int fd = low < 0 ? -1 : fcntl(low, F_DUPFD_CLOEXEC, 10);
  if (low >= 0) close(low);
  if (fd < 0 || ftruncate(fd, kPageBytes) != 0)
    throw std::runtime_error("cannot create the breadcrumb page");
  Breadcrumbs crumbs(fd, mapPage(fd));
  crumbs.clear();
  return crumbs;
}

Breadcrumbs Breadcrumbs::attach(int fd) { return Breadcrumbs(fd, mapPage(fd)); }

Breadcrumbs::Breadcrumbs(Breadcrumbs&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      page_(std::exchange(other.page_, nullptr)),
      current_(std::exchange(other.current_, nullptr)) {}

Breadcrumbs& Breadcrumbs::operator=(Breadcrumbs&& other) noexcept {
  if (this != &other) {
    this->~Breadcrumbs();
    fd_ = std::exchange(other.fd_, -1);
    page_ = std::exchange(other.page_, nullptr);
    current_ = std::exchange(other.current_, nullptr);
  }
  return *this;
}

Breadcrumbs::~Breadcrumbs() {
  if (page_) munmap(page_, kPageBytes);
  if (fd_ >= 0) close(fd_);
}

void Breadcrumbs::set(const std::string* label) {
  if (label == current_) return;
  current_ = label;
  Page& p = page();
  const std::uint32_t next = 1 - p.slot.load(std::memory_order_relaxed);
  const std::size_t n = std::min(label->size(), Page::kLabelBytes);
  std::memcpy(p.labels[next], label->data(), n);
  p.length[next] = static_cast<std::uint32_t>(n);
  p.slot.store(next, std::memory_order_release);
}

void Breadcrumbs::markOutOfMemory() { page().out_of_memory.store(1, std::memory_order_release); }

std::string Breadcrumbs::label() const {
  const Page& p = page();
  const std::uint32_t slot = p.slot.load(std::memory_order_acquire) & 1;
  const std::size_t n = std::min<std::size_t>(p.length[slot], Page::kLabelBytes);
  return std::string(p.labels[slot], n);
}

bool Breadcrumbs::outOfMemory() const {
  return page().out_of_memory.load(std::memory_order_acquire) != 0;
}

void Breadcrumbs::clear() {
  Page& p = page();
  p.slot.store(0);
  p.out_of_memory.store(0);
  p.length[0] = p.length[1] = 0;
  current_ = nullptr;
}

const std::string& Breadcrumbs::ownCode() {
  static const std::string label = "aislebench's own code";
  return label;
}

}  // namespace ab
