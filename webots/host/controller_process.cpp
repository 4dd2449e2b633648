// Starting, watching and ending a controller process; see controller_process.hpp.
#include "webots/host/controller_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "webots/channel/abwb_channel.h"

extern char** environ;

namespace ab::webots {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string folderOf(const std::string& file) {
  const std::size_t slash = file.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : file.substr(0, slash);
}

// The environment Webots gives a controller, as far as ours goes: the parent's, plus the
// channel, the controller library for Python and the loader, and a fixed hash seed so that a
// Python controller iterates its sets in the same order every run.
std::vector<std::string> controllerEnvironment(const ControllerLaunch& launch) {
  const auto prepend = [](const char* name, const std::string& dir) {
    const char* old = std::getenv(name);
    return std::string(name) + "=" + dir + (old && *old ? ":" + std::string(old) : "");
  };
  // The variables set below replace the parent's.
  const auto replaced = [](const std::string& v) {
    for (const char* name : {ABWB_CHANNEL_ENV "=", "AISLEBENCH_WEBOTS_LIBRARY=", "PYTHONPATH=",
                             "LD_LIBRARY_PATH=", "PYTHONHASHSEED=", "PYTHONUNBUFFERED="})
      if (v.rfind(name, 0) == 0) return true;
    return false;
  };
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (!replaced(*e)) env.push_back(*e);
  env.push_back(std::string(ABWB_CHANNEL_ENV) + "=" + std::to_string(ABWB_CHANNEL_FD));
  env.push_back("AISLEBENCH_WEBOTS_LIBRARY=" + launch.library);
  env.push_back(prepend("PYTHONPATH", launch.python_path));
  env.push_back(prepend("LD_LIBRARY_PATH", launch.library_dir));
  env.push_back("PYTHONHASHSEED=0");
  env.push_back("PYTHONUNBUFFERED=1");  // the last lines reach the log before a crash
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

}  // namespace

ControllerProcess::ControllerProcess(const ControllerLaunch& given, int channel_fd) {
  // The controller runs in its own folder: its path must not depend on where the tool runs.
  ControllerLaunch launch = given;
  char* real = realpath(given.file.c_str(), nullptr);
  if (real) {
    launch.file = real;
    std::free(real);
  }
  struct stat st {};
  if (stat(launch.file.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw std::runtime_error("controller '" + launch.file + "' not found");
  std::vector<std::string> argv;
  if (endsWith(launch.file, ".py")) {
    argv = {launch.python, launch.file};
  } else if (access(launch.file.c_str(), X_OK) == 0) {
    argv = {launch.file};
  } else {
    throw std::runtime_error("controller '" + launch.file +
                             "' is neither a .py file nor an executable");
  }
  argv.insert(argv.end(), launch.args.begin(), launch.args.end());
  std::vector<std::string> env = controllerEnvironment(launch);
  const std::string folder = folderOf(launch.file);
  std::vector<char*> argv_p = pointers(argv);
  std::vector<char*> env_p = pointers(env);

  log_fd_ = memfd_create("aislebench-controller-log", MFD_CLOEXEC);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (log_fd_ < 0 || null_fd < 0) throw std::runtime_error("cannot open the controller's log");
  const pid_t parent = getpid();
  const bool path_search = argv[0].find('/') == std::string::npos;
  pid_t pid = fork();
  if (pid < 0) {
    close(null_fd);
    throw std::runtime_error(std::string("cannot start the controller: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec (the parent has threads).
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    dup2(null_fd, 0);
    dup2(log_fd_, 1);
    dup2(log_fd_, 2);
    if (channel_fd == ABWB_CHANNEL_FD)
      fcntl(channel_fd, F_SETFD, 0);
    else
      dup2(channel_fd, ABWB_CHANNEL_FD);
    close_range(ABWB_CHANNEL_FD + 1, ~0U, 0);
    if (chdir(folder.c_str()) != 0) _exit(126);
    if (path_search)
      execvpe(argv_p[0], argv_p.data(), env_p.data());
    else
      execve(argv_p[0], argv_p.data(), env_p.data());
    static const char msg[] = "aislebench: cannot execute the controller\n";
    if (write(2, msg, sizeof msg - 1) < 0) _exit(127);
    _exit(127);
  }
  close(null_fd);
  pid_ = pid;
}

ControllerProcess::~ControllerProcess() {
  kill();
  if (log_fd_ >= 0) close(log_fd_);
}

void ControllerProcess::reap(int status) {
  end_.ended = true;
  pid_ = -1;
  if (WIFEXITED(status)) {
    end_.clean = WEXITSTATUS(status) == 0;
    end_.description = "exited with status " + std::to_string(WEXITSTATUS(status));
  } else if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    end_.description = "killed by signal " + std::to_string(sig) +
                       (name ? " (SIG" + std::string(name) + ")" : std::string());
  } else {
    end_.description = "ended";
  }
}

const ControllerEnd& ControllerProcess::poll() {
  if (pid_ > 0) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) reap(status);
  }
  return end_;
}

void ControllerProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  reap(status);
}

std::string ControllerProcess::log() const {
  std::string text;
  if (log_fd_ < 0) return text;
  char buffer[65536];
  off_t at = 0;
  for (;;) {
    const ssize_t n = pread(log_fd_, buffer, sizeof buffer, at);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    at += n;
  }
  return text;
}

std::string ControllerProcess::logTail(int lines) const {
  // Only the end of the log is read: a chatty controller may have printed megabytes.
  struct stat st {};
  if (log_fd_ < 0 || fstat(log_fd_, &st) != 0) return "";
  const off_t size = st.st_size;
  const off_t from = size > 8192 ? size - 8192 : 0;
  std::string text(static_cast<std::size_t>(size - from), '\0');
  const ssize_t n = pread(log_fd_, text.data(), text.size(), from);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  std::vector<std::string> found;
  std::size_t end = text.size();
  while (end > 0 && static_cast<int>(found.size()) < lines) {
    const std::size_t start = text.rfind('\n', end - 1);
    const std::size_t b = start == std::string::npos ? 0 : start + 1;
    std::string line = text.substr(b, end - b);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) found.insert(found.begin(), line);
    if (start == std::string::npos) break;
    end = start;
  }
  std::string joined;
  for (const std::string& l : found) joined += (joined.empty() ? "" : " | ") + l;
  return joined;
}

}  // namespace ab::webots
