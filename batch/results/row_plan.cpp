// Row selection for full runs, shards and single episodes; see row_plan.hpp.
#include "batch/results/row_plan.hpp"

#include <algorithm>
#include <charconv>

#include "robot/api/input_error.hpp"

namespace ab {
namespace {

bool parsePositive(std::string_view text, int& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && value >= 1;
}

}  // namespace

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos ||
      !parsePositive(std::string_view(text).substr(0, slash), shard.index) ||
      !parsePositive(std::string_view(text).substr(slash + 1), shard.count))
    throw InputError("--shard", 0, "",
                     "expected K/N with whole numbers 1 <= K <= N, got '" + text + "'");
  if (shard.index > shard.count)
    throw InputError("--shard", 0, "", "K must be between 1 and N in K/N, got '" + text + "'");
  return shard;
}

std::vector<RowRef> allRows(const ScenarioSet& set) {
  std::vector<RowRef> rows;
  for (std::size_t c = 0; c < set.configs.size(); ++c)
    for (int e = 0; e < set.configs[c].episodes; ++e) rows.push_back({static_cast<int>(c), e});
  return rows;
}

std::vector<RowRef> selectRows(const ScenarioSet& set, const RowSelection& selection) {
  const Shard& shard = selection.shard;
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw InputError("--shard", 0, "", "K must be between 1 and N in K/N");
  if (selection.episode) {
    int most = 0;
    for (const Scenario& config : set.configs) most = std::max(most, config.episodes);
    if (*selection.episode < 0 || *selection.episode >= most)
      throw InputError("--episode", 0, "",
                       "episode " + std::to_string(*selection.episode) +
                           " does not exist; "
                           "episodes are numbered 0.." +
                           std::to_string(most - 1));
  }
  const std::vector<RowRef> all = allRows(set);
  std::vector<RowRef> rows;
  // The shard test uses the global index so that shards of a single-episode run still
  // partition exactly the rows a full run's shards would.
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) != shard.index - 1) continue;
    if (selection.episode && all[i].episode != *selection.episode) continue;
    rows.push_back(all[i]);
  }
  return rows;
}

}  // namespace ab
