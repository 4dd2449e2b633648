// JUnit XML writer; see junit.hpp.
#include "analysis/compare/junit.hpp"

namespace ab {

std::string xmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string junitXml(const std::vector<CheckResult>& results, const std::string& suite_name) {
  std::size_t failures = 0;
  for (const CheckResult& r : results)
    if (!r.passed) ++failures;
  const std::string counts = " tests=\"" + std::to_string(results.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"0\"";
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"aislebench check\"" + counts + ">\n";
  out += "  <testsuite name=\"" + xmlEscape(suite_name) + "\"" + counts + ">\n";
  for (const CheckResult& r : results) {
    out += "    <testcase classname=\"aislebench.check." + xmlEscape(r.metric) + "\" name=\"" +
           xmlEscape(r.bound + " [" + r.config + "]") + "\"";
    if (r.passed) {
      out += ">\n      <system-out>" + xmlEscape(r.message) + "</system-out>\n    </testcase>\n";
    } else {
      out += ">\n      <failure type=\"threshold\" message=\"" + xmlEscape(r.message) + "\">" +
             xmlEscape(r.metric + " " + r.bound + " [" + r.config + "]: " + r.message) +
             "</failure>\n    </testcase>\n";
    }
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace ab
