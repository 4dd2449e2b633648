// The report page: the HTML template with its styles, scripts, the Vega libraries and the
// report's data inlined, so the one file opens offline from disk.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace ab {

namespace report_assets {
// A file compiled into the tool (report.html, report.css, report.js, replay.js, vega.js,
// vega-lite.js, vega-embed.js); "" for an unknown name.
std::string_view embeddedFile(std::string_view name);
}  // namespace report_assets

// Script text safe inside a <script> element: "</script" becomes "<\/script" (the same to
// JavaScript), and source-map comments are dropped (the page is offline, nothing to fetch).
std::string scriptSafe(std::string_view text);

// The whole page: report.html with every <!--INLINE name--> marker replaced by that asset and
// <!--INLINE data--> by `data` as JSON.
std::string reportPage(const nlohmann::json& data);

}  // namespace ab
