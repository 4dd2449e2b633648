// One Webots controller as the process Webots would start: a `.py` file run by Python, an
// executable run as it is, with its arguments, in its own folder, its output to a log the
// episode keeps in memory. It dies with the process that started it (the episode's worker).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace ab::webots {

struct ControllerLaunch {
  std::string file;  // the controller: NAME.py or an executable
  std::vector<std::string> args;
  std::string python = "python3";  // the interpreter of .py controllers
  std::string library;             // libController.so (AISLEBENCH_WEBOTS_LIBRARY)
  std::string python_path;         // the folder holding the `controller` package
  std::string library_dir;         // prepended to LD_LIBRARY_PATH (C and C++ controllers)
};

// How a controller ended, as its row reports it.
struct ControllerEnd {
  bool ended = false;
  bool clean = false;       // exit status 0
  std::string description;  // "exited with status 1", "killed by signal 11 (SIGSEGV)"
};

class ControllerProcess {
 public:
  // Starts the controller with the channel's descriptor as ABWB_CHANNEL_FD. Throws
  // std::runtime_error naming the file when it cannot be started (missing, not executable, an
  // unsupported kind).
  ControllerProcess(const ControllerLaunch& launch, int channel_fd);
  ~ControllerProcess();  // kills it if it still runs
  ControllerProcess(const ControllerProcess&) = delete;
  ControllerProcess& operator=(const ControllerProcess&) = delete;

  // Whether it has ended (without waiting); its end once it has.
  const ControllerEnd& poll();
  // Ends it now (SIGKILL) and reaps it.
  void kill();
  // Its stdout and stderr so far.
  std::string log() const;
  // Its last `lines` non-empty lines of output, joined by " | " (for a row's message).
  std::string logTail(int lines) const;

 private:
  void reap(int status);

  pid_t pid_ = -1;
  int log_fd_ = -1;
  ControllerEnd end_;
};

}  // namespace ab::webots
