// The report page: the HTML template with its styles, scripts, the Vega libraries, the report's
// data and any embedded replays inlined, so the page opens offline from disk.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>

#include "analysis/report/replay_files.hpp"

namespace ab {

namespace report_assets {
// A file compiled into the tool (report.html, report.css, report.js, replay.js, vega.js,
// vega-lite.js, vega-embed.js); "" for an unknown name.
std::string_view embeddedFile(std::string_view name);
}  // namespace report_assets

// Script text safe inside a <script> element: "</script" becomes "<\/script" (the same to
// JavaScript), and source-map comments are dropped (the page is offline, nothing to fetch).
std::string scriptSafe(std::string_view text);

// JSON text safe inside a <script> element: "</" becomes "<\/" (the same string to JSON).
std::string jsonInScript(std::string json);

// The whole page: report.html with every <!--INLINE name--> marker replaced by that asset,
// <!--INLINE data--> by `data` as JSON and <!--INLINE replays--> by one
// <script type="application/json" id="replay-KEY"> element per embedded replay of `replays`
// (the page parses one only when its episode is opened). Written to `out` piece by piece.
void writeReportPage(std::ostream& out, const nlohmann::json& data,
                     const std::map<std::string, StoredReplay>& replays = {});
std::string reportPage(const nlohmann::json& data,
                       const std::map<std::string, StoredReplay>& replays = {});

}  // namespace ab
