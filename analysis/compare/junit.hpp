// JUnit XML for check results, the format every CI system displays: one testsuite per run file,
// one testcase per check (metric, bound, configuration), a <failure> for each failed check.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/compare/check.hpp"

namespace ab {

// Escapes &, <, >, " and ' for XML text and attribute values.
std::string xmlEscape(std::string_view text);

// The whole document. No timestamps or durations, so the file is reproducible.
std::string junitXml(const std::vector<CheckResult>& results, const std::string& suite_name);

}  // namespace ab
