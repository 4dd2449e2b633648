// Episodes per configuration for the end-to-end tests' batches: the environment variable
// AB_E2E_EPISODES when set (for a sanitizer run of these tests: such builds run ~6x slower, and
// the properties checked, byte-identical CSVs for any -j, shard or resume, hold on any number of
// rows), else the test's own count. Empty result = leave the scenario file's count.
#pragma once

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ab::test {

inline std::string e2eEpisodes(const std::string& fallback = "") {
  const char* env = std::getenv("AB_E2E_EPISODES");
  if (env == nullptr || *env == '\0') return fallback;
  // At least 2: SingleEpisodeWritesTheBatchRows runs episode 1.
  if (std::atoi(env) < 2) throw std::invalid_argument("AB_E2E_EPISODES must be >= 2");
  return env;
}

}  // namespace ab::test
