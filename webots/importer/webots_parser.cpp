// The .wbt tokenizer and recursive-descent parser; see webots_parser.hpp. One pass over the
// bytes with string_view tokens, so a 5 MB world parses in tens of milliseconds.
#include "webots/importer/webots_parser.hpp"

#include <cctype>
#include <charconv>
#include <unordered_map>

#include "robot/api/input_error.hpp"

namespace ab {
namespace {

constexpr int kMaxDepth = 200;

enum class Tok { End, Open, Close, OpenList, CloseList, String, Word };

struct Token {
  Tok kind = Tok::End;
  std::string_view text;  // the word, or the string's raw contents without quotes
  int line = 1;
};

bool isNumber(std::string_view w, double& value) {
  if (w.empty()) return false;
  const char* begin = w.data();
  if (*begin == '+') ++begin;  // from_chars does not take a leading '+'
  const auto [end, ec] = std::from_chars(begin, w.data() + w.size(), value);
  return ec == std::errc() && end == w.data() + w.size();
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  const Token& peek() {
    if (!peeked_) {
      next_ = scan();
      peeked_ = true;
    }
    return next_;
  }
  Token take() {
    const Token t = peek();
    peeked_ = false;
    return t;
  }
  // The token after peek(), for "word {" lookahead.
  Token peekSecond() {
    peek();
    const std::size_t pos = pos_;
    const int line = line_;
    const Token second = scan();
    pos_ = pos;
    line_ = line;
    return second;
  }

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(source_, line, "", message);
  }

 private:
  Token scan() {
    // Commas are white space in VRML; '#' starts a comment to the end of the line.
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    const auto single = [&](Tok kind) {
      t.kind = kind;
      t.text = text_.substr(pos_++, 1);
      return t;
    };
    if (c == '{') return single(Tok::Open);
    if (c == '}') return single(Tok::Close);
    if (c == '[') return single(Tok::OpenList);
    if (c == ']') return single(Tok::CloseList);
    if (c == '"') {
      const std::size_t start = ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (pos_ >= text_.size()) fail(t.line, "unterminated string");
      t.kind = Tok::String;
      t.text = text_.substr(start, pos_ - start);
      ++pos_;
      return t;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char d = text_[pos_];
      if (d == ' ' || d == '\t' || d == '\r' || d == '\n' || d == ',' || d == '#' || d == '{' ||
          d == '}' || d == '[' || d == ']' || d == '"')
        break;
      ++pos_;
    }
    t.kind = Tok::Word;
    t.text = text_.substr(start, pos_ - start);
    return t;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
  bool peeked_ = false;
  Token next_;
};

std::string unescape(std::string_view raw) {
  std::string s;
  s.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '\\' && i + 1 < raw.size()) ++i;
    s += raw[i];
  }
  return s;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source, WbtDocument& doc)
      : lex_(text, source), doc_(doc) {}

  void document() {
    for (;;) {
      const Token t = lex_.peek();
      if (t.kind == Tok::End) return;
      if (t.kind == Tok::Word && (t.text == "EXTERNPROTO" || t.text == "IMPORTABLE")) {
        lex_.take();
        if (t.text == "IMPORTABLE") {
          const Token e = lex_.take();
          if (e.kind != Tok::Word || e.text != "EXTERNPROTO")
            lex_.fail(e.line, "expected EXTERNPROTO after IMPORTABLE");
        }
        const Token url = lex_.take();
        if (url.kind != Tok::String) lex_.fail(url.line, "expected a quoted url after EXTERNPROTO");
        doc_.externprotos.push_back(unescape(url.text));
        continue;
      }
      if (!startsNode()) lex_.fail(t.line, "expected a node, got '" + std::string(t.text) + "'");
      doc_.roots.push_back(node(0));
    }
  }

 private:
  // DEF, USE, or a type name followed by '{'.
  bool startsNode() {
    const Token& t = lex_.peek();
    if (t.kind != Tok::Word) return false;
    if (t.text == "DEF" || t.text == "USE") return true;
    return lex_.peekSecond().kind == Tok::Open;
  }

  const WbtNode* node(int depth) {
    if (depth > kMaxDepth) lex_.fail(lex_.peek().line, "nodes nested too deeply");
    Token t = lex_.take();
    if (t.text == "USE") {
      const Token name = lex_.take();
      if (name.kind != Tok::Word) lex_.fail(name.line, "expected a name after USE");
      const auto it = defs_.find(name.text);
      if (it == defs_.end())
        lex_.fail(name.line, "USE " + std::string(name.text) + " before any DEF of that name");
      return it->second;
    }
    std::string_view def;
    if (t.text == "DEF") {
      const Token name = lex_.take();
      if (name.kind != Tok::Word) lex_.fail(name.line, "expected a name after DEF");
      def = name.text;
      t = lex_.take();
      if (t.kind != Tok::Word || lex_.peek().kind != Tok::Open)
        lex_.fail(t.line, "expected a node after DEF " + std::string(def));
    }
    WbtNode& n = doc_.storage.emplace_back();
    ++doc_.node_count;
    n.type = std::string(t.text);
    n.def = std::string(def);
    n.line = t.line;
    lex_.take();  // '{'
    for (;;) {
      const Token f = lex_.take();
      if (f.kind == Tok::Close) break;
      if (f.kind != Tok::Word)
        lex_.fail(f.line, f.kind == Tok::End ? "missing '}' for " + n.type + " (line " +
                                                   std::to_string(n.line) + ")"
                                             : "expected a field name in " + n.type);
      bool hidden = false;
      Token name = f;
      if (f.text == "hidden") {
        hidden = true;
        name = lex_.take();
        if (name.kind != Tok::Word) lex_.fail(name.line, "expected a field name after hidden");
      }
      WbtField field;
      field.name = std::string(name.text);
      field.value.line = name.line;
      value(field.value, depth, field.name);
      (hidden ? n.hidden_fields : n.fields).push_back(std::move(field));
    }
    // Registered after the body: a node cannot USE itself.
    if (!def.empty()) defs_[def] = &n;
    return &n;
  }

  // One value: [ ... ], a string, a run of numbers, TRUE/FALSE/NULL, a node, or a bare word.
  void value(WbtValue& v, int depth, const std::string& field) {
    const Token& t = lex_.peek();
    if (t.kind == Tok::OpenList) {
      const int open_line = t.line;
      lex_.take();
      for (;;) {
        const Token& e = lex_.peek();
        if (e.kind == Tok::CloseList) {
          lex_.take();
          return;
        }
        if (e.kind == Tok::End) lex_.fail(open_line, "missing ']' for field " + field);
        if (e.kind == Tok::Open || e.kind == Tok::Close || e.kind == Tok::OpenList)
          lex_.fail(e.line, "unexpected '" + std::string(e.text) + "' in field " + field);
        item(v, depth);
      }
    }
    if (t.kind == Tok::String || t.kind == Tok::Word) {
      double number = 0.0;
      if (t.kind == Tok::Word && isNumber(t.text, number)) {
        // SFVec3f, SFRotation, SFColor ...: consecutive numbers.
        while (lex_.peek().kind == Tok::Word && isNumber(lex_.peek().text, number)) {
          v.numbers.push_back(number);
          lex_.take();
        }
        return;
      }
      item(v, depth);
      return;
    }
    lex_.fail(t.line, "field " + field + " has no value");
  }

  void item(WbtValue& v, int depth) {
    const Token& t = lex_.peek();
    double number = 0.0;
    if (t.kind == Tok::String) {
      v.strings.push_back(unescape(lex_.take().text));
    } else if (t.text == "TRUE" || t.text == "FALSE") {
      v.booleans.push_back(lex_.take().text == "TRUE");
    } else if (t.text == "NULL") {
      lex_.take();
    } else if (isNumber(t.text, number)) {
      v.numbers.push_back(number);
      lex_.take();
    } else if (startsNode()) {
      v.nodes.push_back(node(depth + 1));
    } else {
      v.strings.emplace_back(lex_.take().text);  // an unquoted word (not Webots; kept as text)
    }
  }

  Lexer lex_;
  WbtDocument& doc_;
  std::unordered_map<std::string_view, const WbtNode*> defs_;
};

}  // namespace

const WbtValue* WbtNode::field(std::string_view name) const {
  for (auto it = fields.rbegin(); it != fields.rend(); ++it)
    if (it->name == name) return &it->value;
  return nullptr;
}

WbtDocument parseWbt(std::string_view text, const std::string& source) {
  WbtDocument doc;
  doc.header = std::string(text.substr(0, text.find('\n')));
  if (!doc.header.empty() && doc.header.back() == '\r') doc.header.pop_back();
  Parser(text, source, doc).document();
  return doc;
}

}  // namespace ab
