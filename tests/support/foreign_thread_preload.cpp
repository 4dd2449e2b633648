// Test-only LD_PRELOAD library: starts a thread from a shared-library constructor, before main,
// with every signal unblocked, as OpenBLAS's pthread build does when OpenCV loads it. Since the
// tool blocks SIGINT/SIGTERM in all of its own threads, a process-directed signal can only be
// delivered to this one. Each signal handled here appends a line to $AB_FOREIGN_THREAD_LOG, so a
// test can show where the signal landed.
#include <fcntl.h>
#include <pthread.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace {

void* idle(void*) {
  const char* log = std::getenv("AB_FOREIGN_THREAD_LOG");
  for (;;) {
    ::pause();  // returns after a handler ran on this thread
    if (log == nullptr) continue;
    const int fd = ::open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) continue;
    static const char line[] = "foreign thread handled a signal\n";
    [[maybe_unused]] const ssize_t n = ::write(fd, line, sizeof line - 1);
    ::close(fd);
  }
  return nullptr;
}

__attribute__((constructor)) void startForeignThread() {
  pthread_t thread;
  if (pthread_create(&thread, nullptr, idle, nullptr) == 0) pthread_detach(thread);
}

}  // namespace
