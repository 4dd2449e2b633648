// What an isolated batch's parent and its worker processes say to each other over one Unix
// stream socket: length-prefixed frames (4 bytes little-endian, then the payload). The parent
// sends a task ("T <config> <episode>"); the worker answers with the row ("R " + the row's
// resume-journal record, whose exact hexadecimal floats make it the same bytes in the CSV).
// A worker first says "H" once it has loaded the scenario and its plugins: an episode's
// wall-clock limit counts from then, not from the worker's start.
// During an episode a worker may ask for a reach analysis ("Q <key>"): the parent answers with
// the count ("A <count>") once it has it, or "C" when this worker is to compute it, which it
// then reports ("K <count>"); other workers asking meanwhile wait for that report.
// The parent closes its end when there is no more work; the worker then exits 0.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "batch/results/row_plan.hpp"
#include "sim/episode/episode_row.hpp"

namespace ab {

// The descriptors an isolated worker finds open (the pool dup2s them there).
inline constexpr int kWorkerChannelFd = 3;
inline constexpr int kWorkerCrumbsFd = 4;
// A worker's exit status after an allocation failed under --worker-memory.
inline constexpr int kWorkerOutOfMemoryExit = 86;

inline constexpr const char* kHelloPayload = "H";
std::string taskPayload(RowRef ref);
std::optional<RowRef> parseTaskPayload(std::string_view payload);
std::string rowPayload(const EpisodeRow& row);
std::optional<EpisodeRow> parseRowPayload(std::string_view payload);

std::string reachQueryPayload(const std::string& key);
std::string reachAnswerPayload(int count);
inline constexpr const char* kReachComputePayload = "C";
std::string reachComputedPayload(int count);
// The count of an "A" (or "K") payload; nullopt for anything else ("C").
std::optional<int> parseReachAnswer(std::string_view payload);
std::optional<int> parseReachComputed(std::string_view payload);

// Sends one frame whole (blocking; no SIGPIPE). False when the other end is gone.
bool sendFrame(int fd, std::string_view payload);
// Reads one frame (blocking). Nullopt at end of stream or on an error.
std::optional<std::string> receiveFrame(int fd);

// The non-blocking side (the parent's poll loop): collects bytes and cuts frames.
class FrameBuffer {
 public:
  // Reads what is available. False once the stream has ended (or failed).
  bool readFrom(int fd);
  // The next complete frame, if one has arrived.
  std::optional<std::string> next();
  void clear() { bytes_.clear(); }

 private:
  std::string bytes_;
};

}  // namespace ab
