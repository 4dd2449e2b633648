// Assembling the report page; see report_page.hpp.
#include "analysis/report/report_page.hpp"

#include <sstream>
#include <stdexcept>

namespace ab {

std::string scriptSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t end = text.find('\n', i);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(i, end - i);
    if (line.rfind("//# sourceMappingURL=", 0) != 0) {
      for (std::size_t k = 0; k < line.size(); ++k) {
        out += line[k];
        if (line[k] == '<' && line.substr(k + 1, 7) == "/script") out += '\\';
      }
      if (end < text.size()) out += '\n';
    }
    i = end + 1;
  }
  return out;
}

std::string jsonInScript(std::string json) {
  for (std::size_t k = json.find("</"); k != std::string::npos; k = json.find("</", k + 2))
    json.replace(k, 2, "<\\/");
  return json;
}

void writeReportPage(std::ostream& out, const nlohmann::json& data,
                     const std::map<std::string, StoredReplay>& replays) {
  const std::string_view page = report_assets::embeddedFile("report.html");
  if (page.empty()) throw std::logic_error("report.html is not compiled into the tool");
  const std::string open = "<!--INLINE ", close = "-->";
  std::size_t i = 0;
  for (;;) {
    const std::size_t at = page.find(open, i);
    if (at == std::string_view::npos) break;
    const std::size_t end = page.find(close, at);
    out << page.substr(i, at - i);
    const std::string name(page.substr(at + open.size(), end - at - open.size()));
    if (name == "data") {
      out << jsonInScript(data.dump());
    } else if (name == "replays") {
      for (const auto& [key, replay] : replays)
        if (replay.file.empty())
          out << "<script type=\"application/json\" id=\"replay-" << key << "\">" << replay.embedded
              << "</script>\n";
    } else {
      const std::string_view asset = report_assets::embeddedFile(name);
      if (asset.empty()) throw std::logic_error("report.html names unknown asset " + name);
      out << (name.ends_with(".css") ? std::string(asset) : scriptSafe(asset));
    }
    i = end + close.size();
  }
  out << page.substr(i);
}

std::string reportPage(const nlohmann::json& data,
                       const std::map<std::string, StoredReplay>& replays) {
  std::ostringstream out;
  writeReportPage(out, data, replays);
  return out.str();
}

}  // namespace ab
