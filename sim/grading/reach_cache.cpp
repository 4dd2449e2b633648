// The batch's shared reach analyses; see reach_cache.hpp.
#include "sim/grading/reach_cache.hpp"

namespace ab {

int ReachCache::count(const std::string& key, const std::function<int()>& compute) {
  std::shared_ptr<Entry> entry;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<Entry>& slot = entries_[key];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  // Outside the map's lock: a long analysis of one key does not hold up the others.
  std::call_once(entry->once, [&] {
    entry->count = fetch_ ? fetch_(key, compute) : compute();
    const std::lock_guard<std::mutex> lock(mutex_);
    ++computed_;
  });
  return entry->count;
}

int ReachCache::computed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return computed_;
}

}  // namespace ab
