// A report's replays, embedded or in side files; see replay_files.hpp.
#include "analysis/report/replay_files.hpp"

#include <regex>
#include <system_error>

#include "analysis/report/report_page.hpp"
#include "batch/results/file_io.hpp"

namespace ab {

namespace fs = std::filesystem;

std::string replayFileName(std::size_t run, int config, int episode) {
  return "replays/" + std::to_string(run) + "-" + std::to_string(config) + "-" +
         std::to_string(episode) + ".js";
}

void clearReplayFiles(const fs::path& dir) {
  const fs::path folder = dir / "replays";
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  const std::regex ours("[0-9]+-[0-9]+-[0-9]+\\.js");
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file(ec) && std::regex_match(e.path().filename().string(), ours))
      fs::remove(e.path(), ec);
  fs::remove(folder, ec);  // only when empty: files of someone else's stay with their folder
}

std::string replayScript(const std::string& key, const std::string& json) {
  return "aislebenchReplay(" + nlohmann::json(key).dump() + ",\n" + json + ");\n";
}

StoredReplay storeReplay(const fs::path& dir, const std::string& key, const std::string& file,
                         const nlohmann::json& replay, bool embed) {
  StoredReplay out;
  std::string json = replay.dump();
  out.bytes = json.size();
  if (embed) {
    out.embedded = jsonInScript(std::move(json));
    return out;
  }
  out.file = file;
  const fs::path path = dir / file;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  writeFileAtomically(path.string(), replayScript(key, json));
  return out;
}

}  // namespace ab
