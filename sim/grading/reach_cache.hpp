// The batch's reach analyses, shared by its workers: blocks_reachable is a pure function of the
// store and the robot (the key reachKey() writes), so the batch computes it once per key, not
// once per worker. The first worker to ask for a key computes it; a worker asking for the same
// key meanwhile waits for that result instead of computing it again. Thread-safe.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace ab {

class ReachCache {
 public:
  // Where a key this cache lacks comes from: `compute` here by default; an isolated worker asks
  // its batch's parent instead (which has the count from another worker, or has one compute it
  // while the others wait, as threads do here).
  using Fetch = std::function<int(const std::string& key, const std::function<int()>& compute)>;
  explicit ReachCache(Fetch fetch = {}) : fetch_(std::move(fetch)) {}

  // The count for `key`: `compute`'s result, from the first call with this key. A compute that
  // throws leaves the key unknown (the next call computes it again).
  int count(const std::string& key, const std::function<int()>& compute);
  int computed() const;  // keys computed so far

 private:
  struct Entry {
    std::once_flag once;
    int count = 0;
  };
  mutable std::mutex mutex_;  // guards entries_ (not the computations)
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  int computed_ = 0;
  Fetch fetch_;
};

}  // namespace ab
