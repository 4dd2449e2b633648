// Names of episode statuses as the CSV writes them.
#include "sim/episode/episode_row.hpp"

namespace ab {

std::string_view statusName(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::Ok: return "ok";
    case EpisodeStatus::Timeout: return "timeout";
    case EpisodeStatus::Error: return "error";
  }
  return "error";
}

}  // namespace ab
