// A worker's breadcrumbs: before each call into user code the worker writes which component it
// is about to run ("controller 'my_pid'") into a page of memory it shares with the parent, so
// that after the worker died (a signal, an abort, a memory limit, the wall-clock watchdog) the
// parent can name the component in the episode's error row. Nothing here reaches a result
// other than that label.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

namespace ab {

class Breadcrumbs {
 public:
  // The parent's side: a fresh page in a memfd the worker inherits (fd() is not close-on-exec
  // once dup'ed into the worker). Throws std::runtime_error when the kernel refuses.
  static Breadcrumbs create();
  // The worker's side: maps the page behind an inherited descriptor.
  static Breadcrumbs attach(int fd);

  Breadcrumbs(Breadcrumbs&& other) noexcept;
  Breadcrumbs& operator=(Breadcrumbs&& other) noexcept;
  Breadcrumbs(const Breadcrumbs&) = delete;
  Breadcrumbs& operator=(const Breadcrumbs&) = delete;
  ~Breadcrumbs();

  int fd() const { return fd_; }

  // The worker: `label` is running from now on. The pointer is remembered (labels live in the
  // components that set them, or are static), so setting the same label again costs nothing.
  void set(const std::string* label);
  const std::string* current() const { return current_; }
  // The worker: an allocation failed under the memory limit (read by the parent after death).
  void markOutOfMemory();

  // The parent: the last label the worker set ("" when none), and whether it ran out of memory.
  std::string label() const;
  bool outOfMemory() const;
  // The parent, before a new worker uses the page.
  void clear();

  // The label of the episode's own code: no user component is running.
  static const std::string& ownCode();

 private:
  Breadcrumbs(int fd, void* page) : fd_(fd), page_(page) {}
  struct Page;
  Page& page() const { return *static_cast<Page*>(page_); }

  int fd_ = -1;
  void* page_ = nullptr;
  const std::string* current_ = nullptr;
};

// Sets a label for the life of the scope and puts the previous one back after it (also when
// the call throws), so a crash in the episode's code after a user call is not blamed on it.
class CrumbScope {
 public:
  CrumbScope(Breadcrumbs* crumbs, const std::string* label)
      : crumbs_(crumbs), previous_(crumbs ? crumbs->current() : nullptr) {
    if (crumbs_) crumbs_->set(label);
  }
  ~CrumbScope() {
    if (crumbs_) crumbs_->set(previous_ ? previous_ : &Breadcrumbs::ownCode());
  }
  CrumbScope(const CrumbScope&) = delete;
  CrumbScope& operator=(const CrumbScope&) = delete;

 private:
  Breadcrumbs* crumbs_;
  const std::string* previous_;
};

}  // namespace ab
