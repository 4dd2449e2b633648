// Strict YAML value conversions and range checks for the scenario loader; see yaml_reader.hpp.
#include "sim/scenario/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "robot/api/input_error.hpp"
#include "sim/scenario/value_aliases.hpp"

namespace ab {

bool Check::ok(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Check::describe() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + numberText(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + numberText(hi);
  return "any number";
}

Check anyValue() { return {}; }
Check positive() { return {0.0, 1e300, true, false}; }
Check nonNegative() { return {0.0, 1e300, false, false}; }
Check probability() { return {0.0, 1.0, false, false}; }
Check atLeast(double lo) { return {lo, 1e300, false, false}; }
Check closed(double lo, double hi) { return {lo, hi, false, false}; }

Location ParseState::where(const std::string& key) const {
  const auto it = locations.find(key);
  return it != locations.end() ? it->second : Location{file, 0};
}

Reader Reader::child(const YAML::Node& node) const {
  Reader r = *this;
  for (const auto& [n, origin] : state_->origins) {
    if (node.is(n)) {
      r.origin_ = origin;
      break;
    }
  }
  return r;
}

std::string Reader::file() const { return origin_.file; }

int Reader::line(const YAML::Node& node) const {
  if (!origin_.has_lines) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

void Reader::fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  throw InputError(file(), line(at), key, message);
}

void Reader::record(const std::string& key, const YAML::Node& node) const {
  state_->locations[key] = Location{file(), line(node)};
}

namespace {

std::string kindName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

// The scalar text or a wrong-type error naming what was expected.
std::string scalarOf(const Reader& r, const YAML::Node& node, const std::string& key,
                     const char* expected) {
  if (!node.IsScalar())
    r.fail(node, key, std::string("expected ") + expected + ", got " + kindName(node));
  return node.Scalar();
}

template <class T>
bool parseWhole(std::string s, T& out) {
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end && !s.empty();
}

}  // namespace

double Reader::real(const YAML::Node& node, const std::string& key, const Check& check) const {
  const std::string s = scalarOf(*this, node, key, "a number");
  double v = 0.0;
  if (!parseWhole(s, v) || !std::isfinite(v)) fail(node, key, "expected a number, got '" + s + "'");
  if (!check.ok(v)) fail(node, key, "value " + s + " out of range: must be " + check.describe());
  return v;
}

int Reader::integer(const YAML::Node& node, const std::string& key, const Check& check) const {
  const std::string s = scalarOf(*this, node, key, "a whole number");
  int v = 0;
  if (!parseWhole(s, v)) fail(node, key, "expected a whole number, got '" + s + "'");
  if (!check.ok(v)) fail(node, key, "value " + s + " out of range: must be " + check.describe());
  return v;
}

std::uint64_t Reader::unsignedInt(const YAML::Node& node, const std::string& key) const {
  const std::string s = scalarOf(*this, node, key, "a whole number >= 0");
  std::uint64_t v = 0;
  if (!parseWhole(s, v)) fail(node, key, "expected a whole number in [0, 2^64), got '" + s + "'");
  return v;
}

bool Reader::boolean(const YAML::Node& node, const std::string& key) const {
  const std::string s = scalarOf(*this, node, key, "true or false");
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  fail(node, key, "expected true or false, got '" + s + "'");
}

std::string Reader::text(const YAML::Node& node, const std::string& key) const {
  // Every text value passes the alias table here, so old spellings work in every source.
  return canonicalValue(key, scalarOf(*this, node, key, "a text"));
}

std::vector<double> Reader::reals(const YAML::Node& node, const std::string& key,
                                  const Check& check, std::size_t n) const {
  const std::string want = n ? "a list of " + std::to_string(n) + " numbers" : "a list of numbers";
  if (!node.IsSequence()) fail(node, key, "expected " + want + ", got " + kindName(node));
  if ((n && node.size() != n) || (!n && node.size() == 0)) {
    fail(node, key, "expected " + want + ", got " + std::to_string(node.size()) + " entries");
  }
  std::vector<double> out;
  for (const YAML::Node& e : node) out.push_back(child(e).real(e, key, check));
  return out;
}

std::string numberText(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  // Only suggest when the typo is small next to the word (about a third of it wrong at most).
  return best_d <= std::max<std::size_t>(2, word.size() / 3) ? best : std::string();
}

}  // namespace ab
