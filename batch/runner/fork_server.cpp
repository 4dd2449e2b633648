// The fork server's two sides; see fork_server.hpp. They speak over a Unix datagram-like
// socket (SOCK_SEQPACKET: one message per send, descriptors travel with it): the tool asks
// "F <memory_limit_bytes>" with the worker's channel and breadcrumbs attached, answered by
// "P <pid>" (or "N <errno>" when fork failed), and "K <pid>" (kill it); the server reports
// "X <pid> <wait status>" whenever a worker has ended.
#include "batch/runner/fork_server.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <set>
#include <stdexcept>
#include <vector>

#include "batch/runner/worker_protocol.hpp"

namespace ab {
namespace {

constexpr std::size_t kMessageBytes = 64;  // the longest message is "X <pid> <status>"

int threadCount() {
  DIR* dir = opendir("/proc/self/task");
  if (!dir) return -1;  // unknown: treated as more than one
  int count = 0;
  while (const dirent* entry = readdir(dir))
    if (entry->d_name[0] != '.') ++count;
  closedir(dir);
  return count;
}

bool sendMessage(int fd, const std::string& text, const int* fds = nullptr, int fd_count = 0) {
  iovec iov{const_cast<char*>(text.data()), text.size()};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(2 * sizeof(int))] = {};
  if (fd_count > 0) {
    msg.msg_control = control;
    msg.msg_controllen = CMSG_SPACE(static_cast<std::size_t>(fd_count) * sizeof(int));
    cmsghdr* c = CMSG_FIRSTHDR(&msg);
    c->cmsg_level = SOL_SOCKET;
    c->cmsg_type = SCM_RIGHTS;
    c->cmsg_len = CMSG_LEN(static_cast<std::size_t>(fd_count) * sizeof(int));
    std::memcpy(CMSG_DATA(c), fds, static_cast<std::size_t>(fd_count) * sizeof(int));
  }
  for (;;) {
    const ssize_t n = sendmsg(fd, &msg, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    return n == static_cast<ssize_t>(text.size());
  }
}

// One message and the descriptors that came with it (close-on-exec). False at the end of the
// stream or on an error.
bool receiveMessage(int fd, std::string& text, std::vector<int>& fds) {
  char data[kMessageBytes];
  iovec iov{data, sizeof data};
  alignas(cmsghdr) char control[CMSG_SPACE(2 * sizeof(int))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  ssize_t n = -1;
  do n = recvmsg(fd, &msg, MSG_CMSG_CLOEXEC);
  while (n < 0 && errno == EINTR);
  fds.clear();
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); n > 0 && c; c = CMSG_NXTHDR(&msg, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_RIGHTS)
      for (std::size_t k = 0; k < (c->cmsg_len - CMSG_LEN(0)) / sizeof(int); ++k) {
        int received = -1;
        std::memcpy(&received, CMSG_DATA(c) + k * sizeof(int), sizeof(int));
        fds.push_back(received);
      }
  if (n <= 0) {
    for (const int received : fds) close(received);
    return false;
  }
  text.assign(data, static_cast<std::size_t>(n));
  return true;
}

// The forked worker: its descriptors where a started worker finds them, stdin empty, then its
// life. _exit, not exit: the destructors and exit handlers registered before the fork belong to
// the tool's own life, not to this copy.
[[noreturn]] void runWorker(const std::vector<int>& fds, const WorkerSetup& setup,
                            const ForkServer::WorkerMain& main) {
  // Above 10 first, so that moving one into 3 or 4 cannot overwrite the other.
  const int channel = fcntl(fds[0], F_DUPFD_CLOEXEC, 10);
  const int crumbs = fcntl(fds[1], F_DUPFD_CLOEXEC, 10);
  if (channel < 0 || crumbs < 0 || dup2(channel, kWorkerChannelFd) < 0 ||
      dup2(crumbs, kWorkerCrumbsFd) < 0)
    _exit(1);
  for (const int fd : {fds[0], fds[1], channel, crumbs}) close(fd);
  const int null = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null >= 0) {
    dup2(null, STDIN_FILENO);
    close(null);
  }
  int code = 2;  // as the tool's main() exits after an unexpected error
  try {
    code = main(setup);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aislebench: error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "aislebench: error of unknown type\n");
  }
  std::cout.flush();
  std::fflush(nullptr);
  _exit(code);
}

// The server's life: forks a worker per request and reports each end, until the tool closes its
// end (its batch is over, or it is gone); then no worker may outlive it.
[[noreturn]] void serve(int control, pid_t tool, const ForkServer::WorkerMain& main) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != tool) _exit(1);
  // The tool takes SIGINT and SIGTERM and decides what becomes of the workers, so the server
  // and its workers keep them blocked, as a started worker does; SIGPIPE kills, as in a started
  // worker. SIGCHLD is read from a descriptor, in the same poll as the requests.
  sigset_t worker_mask;
  sigemptyset(&worker_mask);
  sigaddset(&worker_mask, SIGINT);
  sigaddset(&worker_mask, SIGTERM);
  sigset_t server_mask = worker_mask;
  sigaddset(&server_mask, SIGCHLD);
  sigprocmask(SIG_SETMASK, &server_mask, nullptr);
  signal(SIGPIPE, SIG_DFL);
  sigset_t child;
  sigemptyset(&child);
  sigaddset(&child, SIGCHLD);
  const int ended = signalfd(-1, &child, SFD_CLOEXEC | SFD_NONBLOCK);
  if (ended < 0) _exit(1);
  std::set<pid_t> live;
  const auto endAll = [&](int code) {
    for (const pid_t pid : live) ::kill(pid, SIGKILL);
    for (const pid_t pid : live) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    _exit(code);
  };
  for (;;) {
    pollfd fds[2] = {{control, POLLIN, 0}, {ended, POLLIN, 0}};
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      endAll(1);
    }
    if (fds[1].revents != 0) {
      signalfd_siginfo info;
      while (read(ended, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
      }
      int status = 0;
      for (pid_t pid; (pid = waitpid(-1, &status, WNOHANG)) > 0;) {
        live.erase(pid);
        if (!sendMessage(control, "X " + std::to_string(pid) + " " + std::to_string(status)))
          endAll(0);
      }
    }
    if (fds[0].revents == 0) continue;
    std::string text;
    std::vector<int> received;
    if (!receiveMessage(control, text, received)) endAll(0);
    long pid_value = 0;
    unsigned long long memory = 0;
    if (std::sscanf(text.c_str(), "K %ld", &pid_value) == 1) {
      if (live.count(static_cast<pid_t>(pid_value)) != 0)
        ::kill(static_cast<pid_t>(pid_value), SIGKILL);
    } else if (std::sscanf(text.c_str(), "F %llu", &memory) == 1 && received.size() == 2) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        close(control);
        close(ended);
        sigprocmask(SIG_SETMASK, &worker_mask, nullptr);
        runWorker(received, WorkerSetup{static_cast<long>(getppid()), memory}, main);
      }
      const int fork_errno = errno;
      for (const int fd : received) close(fd);
      if (pid > 0) live.insert(pid);
      if (!sendMessage(control,
                       pid > 0 ? "P " + std::to_string(pid) : "N " + std::to_string(fork_errno)))
        endAll(0);
    } else {
      for (const int fd : received) close(fd);
      endAll(1);  // not the tool speaking
    }
  }
}

}  // namespace

std::unique_ptr<ForkServer> ForkServer::start(WorkerMain main) {
  if (threadCount() != 1) return nullptr;
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0) return nullptr;
  // What the tool has buffered would otherwise be written again by every copy.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t tool = getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    close(sv[0]);
    serve(sv[1], tool, main);
  }
  close(sv[1]);
  if (pid < 0) {
    close(sv[0]);
    return nullptr;
  }
  return std::unique_ptr<ForkServer>(new ForkServer(pid, sv[0]));
}

ForkServer::~ForkServer() {
  close(fd_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

void ForkServer::request(const std::string& text, const int* fds, int fd_count) {
  if (!sendMessage(fd_, text, fds, fd_count))
    throw std::runtime_error("the fork server of the isolated workers is gone");
}

std::string ForkServer::report() {
  std::string text;
  std::vector<int> fds;
  if (!receiveMessage(fd_, text, fds))
    throw std::runtime_error("the fork server of the isolated workers is gone");
  for (const int fd : fds) close(fd);
  long pid = 0;
  int status = 0;
  if (std::sscanf(text.c_str(), "X %ld %d", &pid, &status) == 2) {
    ended_[static_cast<pid_t>(pid)] = status;
    return "";
  }
  return text;
}

pid_t ForkServer::fork(int channel_fd, int crumbs_fd, std::uint64_t memory_limit_bytes) {
  const int fds[2] = {channel_fd, crumbs_fd};
  request("F " + std::to_string(memory_limit_bytes), fds, 2);
  for (;;) {
    const std::string answer = report();
    long value = 0;
    if (std::sscanf(answer.c_str(), "P %ld", &value) == 1) return static_cast<pid_t>(value);
    if (std::sscanf(answer.c_str(), "N %ld", &value) == 1)
      throw std::runtime_error(std::string("cannot start a worker: ") +
                               std::strerror(static_cast<int>(value)));
    if (!answer.empty()) throw std::runtime_error("the fork server answered '" + answer + "'");
  }
}

void ForkServer::kill(pid_t pid) { request("K " + std::to_string(pid), nullptr, 0); }

int ForkServer::wait(pid_t pid) {
  for (;;) {
    if (const auto it = ended_.find(pid); it != ended_.end()) {
      const int status = it->second;
      ended_.erase(it);
      return status;
    }
    if (const std::string other = report(); !other.empty())
      throw std::runtime_error("the fork server answered '" + other + "'");
  }
}

}  // namespace ab
