// Frames and payloads of the worker protocol; see worker_protocol.hpp.
#include "batch/runner/worker_protocol.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>

#include "batch/results/row_journal.hpp"

namespace ab {
namespace {

constexpr std::uint32_t kMaxFrameBytes = 64u << 20;  // a row is a few kB; guards a garbled length

std::string header(std::size_t n) {
  std::string h(4, '\0');
  for (int i = 0; i < 4; ++i) h[i] = static_cast<char>((n >> (8 * i)) & 0xff);
  return h;
}

std::uint32_t lengthOf(std::string_view h) {
  std::uint32_t n = 0;
  for (int i = 0; i < 4; ++i)
    n |= static_cast<std::uint32_t>(static_cast<unsigned char>(h[i])) << (8 * i);
  return n;
}

bool readExactly(int fd, char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t got = ::read(fd, data, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    data += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

}  // namespace

std::string taskPayload(RowRef ref) {
  return "T " + std::to_string(ref.config) + " " + std::to_string(ref.episode);
}

std::optional<RowRef> parseTaskPayload(std::string_view payload) {
  RowRef ref;
  int used = 0;
  const std::string text(payload);
  if (std::sscanf(text.c_str(), "T %d %d%n", &ref.config, &ref.episode, &used) != 2 ||
      used != static_cast<int>(text.size()) || ref.config < 0 || ref.episode < 0)
    return std::nullopt;
  return ref;
}

std::string rowPayload(const EpisodeRow& row) {
  std::string record = journalRecord(row);
  if (!record.empty() && record.back() == '\n') record.pop_back();
  return "R " + record;
}

std::optional<EpisodeRow> parseRowPayload(std::string_view payload) {
  if (payload.substr(0, 2) != "R ") return std::nullopt;
  EpisodeRow row;
  if (!parseJournalRecord(payload.substr(2), row)) return std::nullopt;
  return row;
}

std::string reachQueryPayload(const std::string& key) { return "Q " + key; }
std::string reachAnswerPayload(int count) { return "A " + std::to_string(count); }
std::string reachComputedPayload(int count) { return "K " + std::to_string(count); }

namespace {
std::optional<int> countAfter(std::string_view payload, std::string_view tag) {
  if (payload.substr(0, tag.size()) != tag) return std::nullopt;
  const std::string text(payload.substr(tag.size()));
  int count = 0;
  int used = 0;
  if (std::sscanf(text.c_str(), "%d%n", &count, &used) != 1 ||
      used != static_cast<int>(text.size()))
    return std::nullopt;
  return count;
}
}  // namespace

std::optional<int> parseReachAnswer(std::string_view payload) { return countAfter(payload, "A "); }
std::optional<int> parseReachComputed(std::string_view payload) {
  return countAfter(payload, "K ");
}

bool sendFrame(int fd, std::string_view payload) {
  const std::string bytes = header(payload.size()) + std::string(payload);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<std::string> receiveFrame(int fd) {
  char h[4];
  if (!readExactly(fd, h, 4)) return std::nullopt;
  const std::uint32_t n = lengthOf(std::string_view(h, 4));
  if (n > kMaxFrameBytes) return std::nullopt;
  std::string payload(n, '\0');
  if (!readExactly(fd, payload.data(), n)) return std::nullopt;
  return payload;
}

bool FrameBuffer::readFrom(int fd) {
  char chunk[16384];
  for (;;) {
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n > 0) {
      bytes_.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    return false;  // 0: the worker closed its end (it exited); < 0: it is gone
  }
}

std::optional<std::string> FrameBuffer::next() {
  if (bytes_.size() < 4) return std::nullopt;
  const std::uint32_t n = lengthOf(bytes_);
  if (bytes_.size() < 4 + static_cast<std::size_t>(n)) return std::nullopt;
  std::string payload = bytes_.substr(4, n);
  bytes_.erase(0, 4 + static_cast<std::size_t>(n));
  return payload;
}

}  // namespace ab
