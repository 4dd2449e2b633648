// Formatting rliable's summaries; see rliable_report.hpp.
#include "analysis/compare/rliable_report.hpp"

#include <vector>

#include "analysis/compare/text_table.hpp"

namespace ab {
namespace {

std::string withCi(double v, const Interval& ci, const char* format) {
  return formatNumber(format, v) + " [" + formatNumber(format, ci.lo) + ", " +
         formatNumber(format, ci.hi) + "]";
}

nlohmann::ordered_json pair(const Interval& ci) { return {ci.lo, ci.hi}; }

}  // namespace

std::string rliableText(const RliableSummary& s) {
  if (s.pairs == 0) return "";
  std::string out = s.metric + ", rliable summaries over " + std::to_string(s.pairs) +
                    " seed pairs in " + std::to_string(s.strata) +
                    (s.strata == 1 ? " configuration" : " configurations") +
                    std::string(" (95% seed-paired stratified bootstrap):\n");
  out += alignedTable({{"", "base", "candidate", "candidate - base"},
                       {"IQM", withCi(s.base_iqm, s.base_iqm_ci, "%.3f"),
                        withCi(s.candidate_iqm, s.candidate_iqm_ci, "%.3f"),
                        withCi(s.iqm_diff, s.iqm_diff_ci, "%+.3f")}});
  out += "P(candidate > base) + 1/2 P(equal), paired by seed: " +
         withCi(s.p_improvement, s.p_improvement_ci, "%.3f") + "\n";
  std::vector<std::vector<std::string>> profile = {{"fraction >= k"}, {"base"}, {"candidate"}};
  for (std::size_t k = 0; k < s.thresholds.size(); ++k) {
    profile[0].push_back(formatNumber("%g", s.thresholds[k]));
    profile[1].push_back(formatNumber("%.2f", s.base_profile[k]));
    profile[2].push_back(formatNumber("%.2f", s.candidate_profile[k]));
  }
  return out + alignedTable(profile);
}

nlohmann::ordered_json rliableJson(const RliableSummary& s) {
  using nlohmann::ordered_json;
  ordered_json base_ci = ordered_json::array(), candidate_ci = ordered_json::array();
  for (const Interval& ci : s.base_profile_ci) base_ci.push_back(pair(ci));
  for (const Interval& ci : s.candidate_profile_ci) candidate_ci.push_back(pair(ci));
  return {{"metric", s.metric},
          {"strata", s.strata},
          {"pairs", s.pairs},
          {"iqm",
           {{"base", s.base_iqm},
            {"base_ci", pair(s.base_iqm_ci)},
            {"candidate", s.candidate_iqm},
            {"candidate_ci", pair(s.candidate_iqm_ci)},
            {"diff", s.iqm_diff},
            {"diff_ci", pair(s.iqm_diff_ci)}}},
          {"profile",
           {{"thresholds", s.thresholds},
            {"base", s.base_profile},
            {"base_ci", base_ci},
            {"candidate", s.candidate_profile},
            {"candidate_ci", candidate_ci}}},
          {"p_improvement", {{"value", s.p_improvement}, {"ci", pair(s.p_improvement_ci)}}}};
}

}  // namespace ab
