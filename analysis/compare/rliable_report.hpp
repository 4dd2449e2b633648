// rliable's summaries (IQM, performance profile, probability of improvement) as the text block
// and the JSON object of `compare`'s report and of the HTML report's data.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/compare/rliable.hpp"

namespace ab {

// A few aligned lines ending in "\n"; "" when the runs share no seed pairs.
std::string rliableText(const RliableSummary& s);

nlohmann::ordered_json rliableJson(const RliableSummary& s);

}  // namespace ab
