#include "base/json_document.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <set>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/text_file.h"

namespace hashire {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// Editors count columns in characters, not bytes: a Japanese name before the mistake must not
// shift the column by two per character. Lines end with LF, CRLF or CR alone, as in scripts; a byte
// order mark (which nlohmann skips) is no column.
SourceLocation locateOffset(const std::string& text, std::size_t offset, const std::string& file) {
  SourceLocation where{file, 1, 1, {}};
  const std::size_t start = text.starts_with(kByteOrderMark) ? kByteOrderMark.size() : 0;
  for (std::size_t i = start; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
      ++where.line;
      where.column = 1;
    } else if (text[i] != '\r' && (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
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

// A step of a field path: an object's key or an array's index.
struct Step {
  std::string key;
  std::size_t index = 0;
  bool isIndex = false;
};

// "capsules[3].radius" → capsules, [3], radius.
std::vector<Step> steps(const std::string& field) {
  std::vector<Step> out;
  std::size_t i = 0;
  while (i < field.size()) {
    if (field[i] == '.') {
      ++i;
    } else if (field[i] == '[') {
      const std::size_t close = field.find(']', i);
      if (close == std::string::npos) break;
      out.push_back({{}, static_cast<std::size_t>(std::strtoull(field.c_str() + i + 1, nullptr, 10)), true});
      i = close + 1;
    } else {
      const std::size_t end = std::min(field.find('.', i), field.find('[', i));
      out.push_back({field.substr(i, end - i), 0, false});
      i = end;
    }
  }
  return out;
}

// nlohmann keeps no positions, so this walks the text it has already accepted (it may assume valid
// JSON). check() refuses a key given twice, at the second one, which nlohmann would let replace the
// first, and nesting deeper than kMaxDepth; find() returns where the value (or key) at a path
// starts, or the deepest part of the path that is there. Memory grows with the depth only: paths
// are built for a message, never for every value.
class Walker {
 public:
  static constexpr int kMaxDepth = 512;  // this walk recurses; nlohmann's parser does not

  Walker(const std::string& text, const std::string& file) : text_(text), file_(file) {
    if (text_.starts_with(kByteOrderMark)) i_ = kByteOrderMark.size();
    whitespace();
    root_ = i_;
  }

  void check() {
    checking_ = true;
    i_ = root_;
    value(0);
  }

  // The byte offset of the value at `path` (or of its key, when `key`), and how many steps of the
  // path were found: fewer than all when the path goes where the document does not.
  std::pair<std::size_t, std::size_t> find(const std::vector<Step>& path, bool key) {
    checking_ = false;
    i_ = root_;
    std::size_t at = root_, found = 0;
    for (const Step& step : path) {
      const auto next = enter(step);
      if (!next) break;
      at = key && found + 1 == path.size() && !step.isIndex ? next->first : next->second;
      ++found;
    }
    return {at, found};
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
  std::string pathOfStack() const {
    std::string out;
    for (const Step& s : stack_) out += s.isIndex ? fmt::format("[{}]", s.index) : (out.empty() ? "" : ".") + s.key;
    return out;
  }

  void skipString() {
    ++i_;
    while (i_ < text_.size() && at() != '"') i_ += at() == '\\' ? 2 : 1;
    ++i_;
  }
  std::string readKey() {
    const std::size_t start = i_;
    skipString();
    const std::string raw = text_.substr(start, i_ - start);
    return raw.find('\\') == std::string::npos ? raw.substr(1, raw.size() - 2) : Json::parse(raw).get<std::string>();
  }

  // Moves past the value at i_ (checking it when check() runs).
  void value(int depth) {
    if (depth >= kMaxDepth) fail(i_, {}, fmt::format("nested deeper than {} levels", kMaxDepth));
    switch (at()) {
      case '{': object(depth); break;
      case '[': array(depth); break;
      case '"': skipString(); break;
      default:
        while (i_ < text_.size() && at() != ',' && at() != ']' && at() != '}' && at() != ' ' && at() != '\t' && at() != '\n' && at() != '\r') ++i_;
    }
  }
  void object(int depth) {
    ++i_;
    whitespace();
    std::set<std::string> keys;
    while (at() != '}') {
      const std::size_t keyStart = i_;
      const std::string key = readKey();
      stack_.push_back({key, 0, false});
      if (checking_ && !keys.insert(key).second)
        fail(keyStart, pathOfStack(), "appears twice in the same object (JSON would keep the last silently)");
      whitespace();
      ++i_;  // ':'
      whitespace();
      value(depth + 1);
      stack_.pop_back();
      whitespace();
      if (at() == ',') ++i_, whitespace();
    }
    ++i_;
  }
  void array(int depth) {
    ++i_;
    whitespace();
    for (std::size_t k = 0; at() != ']'; ++k) {
      stack_.push_back({{}, k, true});
      value(depth + 1);
      stack_.pop_back();
      whitespace();
      if (at() == ',') ++i_, whitespace();
    }
    ++i_;
  }

  // From the container at i_, to the element `step` names: its key's and its value's offsets.
  std::optional<std::pair<std::size_t, std::size_t>> enter(const Step& step) {
    if (step.isIndex ? at() != '[' : at() != '{') return std::nullopt;
    ++i_;
    whitespace();
    for (std::size_t k = 0; at() != (step.isIndex ? ']' : '}'); ++k) {
      const std::size_t keyStart = i_;
      bool match = step.isIndex && k == step.index;
      if (!step.isIndex) {
        match = readKey() == step.key;
        whitespace();
        ++i_;  // ':'
        whitespace();
      }
      if (match) return std::pair{keyStart, i_};
      value(0);
      whitespace();
      if (at() == ',') ++i_, whitespace();
    }
    return std::nullopt;
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t i_ = 0, root_ = 0;
  bool checking_ = false;
  std::vector<Step> stack_;
};

// Where a number literal stands outside strings (nlohmann names an overflowing one but not where).
std::optional<std::size_t> numberAt(const std::string& text, const std::string& literal) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') {
      for (++i; i < text.size() && text[i] != '"'; i += text[i] == '\\' ? 2 : 1) {
      }
      continue;
    }
    if (text.compare(i, literal.size(), literal) == 0 && (i == 0 || std::string_view(",[: \t\r\n").find(text[i - 1]) != std::string_view::npos))
      return i;
  }
  return std::nullopt;
}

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
    // e.byte is the 1-based index of the last character read: where the parser stopped.
    throw UserError(locateOffset(text_, e.byte > 0 ? e.byte - 1 : 0, file_), parseMessage(e.what()));
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("1e999"): nlohmann names the literal but not its position.
    std::string literal = e.what();
    const auto q = literal.find('\'');
    literal = q == std::string::npos ? "" : literal.substr(q + 1, literal.rfind('\'') - q - 1);
    const auto at = literal.empty() ? std::nullopt : numberAt(text_, literal);
    const SourceLocation where = at ? locateOffset(text_, *at, file_) : SourceLocation{file_, 0, 0, {}};
    throw UserError(where, fmt::format("invalid JSON: number {} is out of range", literal));
  }
  Walker(text_, file_).check();
}

JsonDocument JsonDocument::load(const std::string& path) { return JsonDocument(readTextFile(path), path); }

std::string JsonDocument::join(const std::string& field, std::string_view key) {
  std::string out = field;
  if (!out.empty()) out += '.';
  return out.append(key);
}

std::string JsonDocument::index(const std::string& field, std::size_t i) { return fmt::format("{}[{}]", field, i); }

SourceLocation JsonDocument::locate(const std::string& field) const {
  // A missing field has no start of its own: the deepest part of its path that is there stands in.
  const auto [offset, found] = Walker(text_, file_).find(steps(field), false);
  (void)found;
  SourceLocation where = locateOffset(text_, offset, file_);
  where.field = field.empty() ? "(top level)" : field;
  return where;
}

void JsonDocument::fail(const std::string& field, const std::string& message) const { throw UserError(locate(field), message); }

void JsonDocument::failAtKey(const std::string& field, const std::string& message) const {
  const std::vector<Step> path = steps(field);
  const auto [offset, found] = Walker(text_, file_).find(path, true);
  SourceLocation where = found == path.size() ? locateOffset(text_, offset, file_) : locate(field);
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
