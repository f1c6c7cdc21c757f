#include "base/json_document.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/text_file.h"

namespace hashire {

namespace {

// Editors count columns in characters, not bytes: a Japanese name before the mistake must not
// shift the column by two per character.
SourceLocation locateOffset(const std::string& text, std::size_t offset, const std::string& file) {
  SourceLocation where{file, 1, 1, {}};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++where.column;
    }
  }
  return where;
}

// "[json.exception.parse_error.101] parse error at line 2, column 3: syntax error while parsing value -
// invalid literal; last read: '...'" → "syntax error while parsing value - invalid literal": the
// position is ours, and the "last read" excerpt can hold control characters.
std::string parseMessage(const std::string& what) {
  std::string msg = what;
  if (auto p = msg.find("syntax error"); p != std::string::npos) msg = msg.substr(p);
  if (auto p = msg.find("; last read"); p != std::string::npos) {
    auto expected = msg.find("; expected", p);
    msg = msg.substr(0, p) + (expected != std::string::npos ? msg.substr(expected) : "");
  }
  for (char& c : msg)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return "invalid JSON: " + msg;
}

// nlohmann keeps no positions, so this walks the text it has already accepted (so it may assume
// valid JSON) and records where each value starts, by field path. It also refuses a key given twice,
// at the second one, which nlohmann would let replace the first.
class StartScanner {
 public:
  static constexpr int kMaxDepth = 512;  // recursion here; nlohmann's own parser is iterative

  StartScanner(const std::string& text, const std::string& file, std::map<std::string, std::size_t>& starts,
               std::map<std::string, std::size_t>& keyStarts)
      : text_(text), file_(file), starts_(starts), keyStarts_(keyStarts) {}

  void run() {
    whitespace();
    value("", 0);
  }

 private:
  char at() const { return i_ < text_.size() ? text_[i_] : '\0'; }
  void whitespace() {
    while (at() == ' ' || at() == '\t' || at() == '\n' || at() == '\r') ++i_;
  }
  [[noreturn]] void fail(std::size_t offset, const std::string& field, const std::string& message) const {
    SourceLocation where = locateOffset(text_, offset, file_);
    where.field = field;
    throw UserError(where, message);
  }

  void value(const std::string& path, int depth) {
    if (depth > kMaxDepth) fail(i_, path, fmt::format("nested deeper than {} levels", kMaxDepth));
    starts_.emplace(path, i_);
    switch (at()) {
      case '{': object(path, depth); break;
      case '[': array(path, depth); break;
      case '"': skipString(); break;
      default:
        while (i_ < text_.size() && at() != ',' && at() != ']' && at() != '}' && at() != ' ' && at() != '\t' && at() != '\n' && at() != '\r') ++i_;
    }
  }

  void skipString() {
    ++i_;
    while (i_ < text_.size() && at() != '"') i_ += at() == '\\' ? 2 : 1;
    ++i_;
  }

  void object(const std::string& path, int depth) {
    ++i_;
    whitespace();
    std::set<std::string> keys;
    while (at() != '}') {
      const std::size_t keyStart = i_;
      skipString();
      const std::string raw = text_.substr(keyStart, i_ - keyStart);
      const std::string key = raw.find('\\') == std::string::npos ? raw.substr(1, raw.size() - 2) : Json::parse(raw).get<std::string>();
      const std::string field = JsonDocument::join(path, key);
      if (!keys.insert(key).second) fail(keyStart, field, "appears twice in the same object (JSON would keep the last silently)");
      keyStarts_.emplace(field, keyStart);
      whitespace();
      ++i_;  // ':'
      whitespace();
      value(field, depth + 1);
      whitespace();
      if (at() == ',') ++i_, whitespace();
    }
    ++i_;
  }

  void array(const std::string& path, int depth) {
    ++i_;
    whitespace();
    for (std::size_t k = 0; at() != ']'; ++k) {
      value(JsonDocument::index(path, k), depth + 1);
      whitespace();
      if (at() == ',') ++i_, whitespace();
    }
    ++i_;
  }

  const std::string& text_;
  const std::string& file_;
  std::map<std::string, std::size_t>& starts_;
  std::map<std::string, std::size_t>& keyStarts_;
  std::size_t i_ = 0;
};

const char* typeName(const Json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "true/false";
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array";
  return "an object";
}

}  // namespace

JsonDocument::JsonDocument(const std::string& text, std::string file) : file_(std::move(file)), text_(text) {
  try {
    root_ = Json::parse(text_);
  } catch (const Json::parse_error& e) {
    // e.byte is the 1-based index of the last character read: the end of the offending token.
    throw UserError(locateOffset(text_, e.byte > 0 ? e.byte - 1 : 0, file_), parseMessage(e.what()));
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("1e999"): nlohmann names the literal but not its position.
    std::string literal = e.what();
    const auto q = literal.find('\'');
    literal = q == std::string::npos ? "" : literal.substr(q + 1, literal.rfind('\'') - q - 1);
    const auto at = literal.empty() ? std::string::npos : text_.find(literal);
    const SourceLocation where = at == std::string::npos ? SourceLocation{file_, 0, 0, {}} : locateOffset(text_, at, file_);
    throw UserError(where, fmt::format("invalid JSON: number {} is out of range", literal));
  }
  StartScanner(text_, file_, starts_, keyStarts_).run();
}

JsonDocument JsonDocument::load(const std::string& path) { return JsonDocument(readTextFile(path), path); }

std::string JsonDocument::join(const std::string& field, std::string_view key) {
  std::string out = field;
  if (!out.empty()) out += '.';
  return out.append(key);
}

std::string JsonDocument::index(const std::string& field, std::size_t i) { return fmt::format("{}[{}]", field, i); }

SourceLocation JsonDocument::locate(const std::string& field) const {
  // A missing field has no start of its own: walk up ("a.b[2].c" → "a.b[2]" → "a.b" → "a" → "").
  std::string path = field;
  for (;;) {
    if (auto it = starts_.find(path); it != starts_.end()) {
      SourceLocation where = locateOffset(text_, it->second, file_);
      where.field = field;
      return where;
    }
    if (path.empty()) return SourceLocation{file_, 0, 0, field};
    const auto cut = path.find_last_of(".[");
    path = cut == std::string::npos ? "" : path.substr(0, cut);
  }
}

void JsonDocument::fail(const std::string& field, const std::string& message) const {
  SourceLocation where = locate(field);
  if (where.field.empty()) where.field = "(top level)";
  throw UserError(where, message);
}

void JsonDocument::failAtKey(const std::string& field, const std::string& message) const {
  const auto it = keyStarts_.find(field);
  if (it == keyStarts_.end()) fail(field, message);
  SourceLocation where = locateOffset(text_, it->second, file_);
  where.field = field;
  throw UserError(where, message);
}

double JsonDocument::number(const Json& v, const std::string& field) const {
  if (!v.is_number()) fail(field, fmt::format("expected a number, found {}", typeName(v)));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(field, "expected a finite number");
  return x;
}

std::int64_t JsonDocument::integer(const Json& v, const std::string& field, std::int64_t min, std::int64_t max) const {
  const auto range = [&] { return fmt::format("expected a whole number from {} to {}", min, max); };
  if (!v.is_number_integer()) fail(field, v.is_number() ? range() : fmt::format("{}, found {}", range(), typeName(v)));
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) fail(field, range());
  const std::int64_t x = v.get<std::int64_t>();
  if (x < min || x > max) fail(field, range());
  return x;
}

std::uint64_t JsonDocument::unsignedInteger(const Json& v, const std::string& field) const {
  if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0)) fail(field, "expected a whole number >= 0");
  return v.get<std::uint64_t>();
}

std::string JsonDocument::string(const Json& v, const std::string& field) const {
  if (!v.is_string()) fail(field, fmt::format("expected a string, found {}", typeName(v)));
  return v.get<std::string>();
}

bool JsonDocument::boolean(const Json& v, const std::string& field) const {
  if (!v.is_boolean()) fail(field, fmt::format("expected true or false, found {}", typeName(v)));
  return v.get<bool>();
}

const Json& JsonDocument::array(const Json& v, const std::string& field, std::optional<std::size_t> size) const {
  if (!v.is_array() || (size && v.size() != *size))
    fail(field, size ? fmt::format("expected an array of {} elements", *size) : fmt::format("expected an array, found {}", typeName(v)));
  return v;
}

JsonObject::JsonObject(const JsonDocument& doc, const Json& value, std::string field) : doc_(doc), value_(value), field_(std::move(field)) {
  if (!value_.is_object()) doc_.fail(field_, fmt::format("expected an object, found {}", typeName(value_)));
}

const Json* JsonObject::optional(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  const auto it = value_.find(std::string(key));
  return it == value_.end() ? nullptr : &*it;
}

const Json& JsonObject::required(std::string_view key) {
  const Json* v = optional(key);
  if (!v) fail(key, "missing required field");
  return *v;
}

void JsonObject::allow(std::initializer_list<std::string_view> keys) {
  for (std::string_view k : keys)
    if (std::find(known_.begin(), known_.end(), k) == known_.end()) known_.emplace_back(k);
}

void JsonObject::finish() const {
  for (const auto& [key, v] : value_.items()) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    doc_.failAtKey(field(key), fmt::format("unknown field (expected one of: {})", fmt::join(known_, ", ")));
  }
}

}  // namespace hashire
