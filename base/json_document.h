#pragma once
// The one way hashire reads a JSON file a user gave it (scenes, models, clip lists, resolved
// settings). Three things nlohmann does not do on its own:
//  - every complaint names the file, line and column: syntax errors where the parser stopped, a wrong
//    value where the value starts, a missing field at the object that lacks it;
//  - a key given twice in one object is refused ({"radius": -1, "radius": 0.1} would keep the last
//    silently and hide a value);
//  - an object's fields are read by name and the rest refused as unknown, listing the known ones, so
//    that a typo ("radus") is an error instead of a silent default.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/user_error.h"

namespace hashire {

using Json = nlohmann::json;

class JsonDocument {
 public:
  // Parses `text`; `file` names it in errors. Throws UserError.
  JsonDocument(const std::string& text, std::string file);
  static JsonDocument load(const std::string& path);

  const Json& root() const { return root_; }
  const std::string& file() const { return file_; }

  // Where the value at `field` ("capsules[3].radius") starts; for a field that is not in the file
  // (a missing one), where the nearest enclosing value starts.
  SourceLocation locate(const std::string& field) const;
  [[noreturn]] void fail(const std::string& field, const std::string& message) const;
  // The same at the field's key, for a field that should not be there.
  [[noreturn]] void failAtKey(const std::string& field, const std::string& message) const;

  // Typed reads of one value; each fails naming `field` when the value has another type.
  double number(const Json& v, const std::string& field) const;  // finite
  std::int64_t integer(const Json& v, const std::string& field, std::int64_t min, std::int64_t max) const;
  std::uint64_t unsignedInteger(const Json& v, const std::string& field) const;  // all 64 bits
  std::string string(const Json& v, const std::string& field) const;
  bool boolean(const Json& v, const std::string& field) const;
  // An array, of exactly `size` elements unless size is nullopt.
  const Json& array(const Json& v, const std::string& field, std::optional<std::size_t> size = std::nullopt) const;

  static std::string join(const std::string& field, std::string_view key);
  static std::string index(const std::string& field, std::size_t i);

 private:
  std::string file_;
  std::string text_;
  Json root_;
};

// One object's fields. Each field asked for (or allowed) is known; finish() refuses the others.
class JsonObject {
 public:
  // Fails "expected an object" unless `value` is one.
  JsonObject(const JsonDocument& doc, const Json& value, std::string field);

  const Json* optional(std::string_view key);
  const Json& required(std::string_view key);  // fails "missing required field"
  // Fields that are known but carry nothing to read (descriptions, provenance).
  void allow(std::initializer_list<std::string_view> keys);
  void finish() const;

  std::string field(std::string_view key) const { return JsonDocument::join(field_, key); }
  const std::string& field() const { return field_; }
  const JsonDocument& document() const { return doc_; }
  [[noreturn]] void fail(std::string_view key, const std::string& message) const { doc_.fail(field(key), message); }

  // Required typed fields.
  double number(std::string_view key) { return doc_.number(required(key), field(key)); }
  std::string string(std::string_view key) { return doc_.string(required(key), field(key)); }
  bool boolean(std::string_view key) { return doc_.boolean(required(key), field(key)); }
  std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max) { return doc_.integer(required(key), field(key), min, max); }

  // Optional typed fields: `out` keeps its default when the key is absent.
  void read(std::string_view key, double& out) {
    if (const Json* v = optional(key)) out = doc_.number(*v, field(key));
  }
  void read(std::string_view key, std::string& out) {
    if (const Json* v = optional(key)) out = doc_.string(*v, field(key));
  }
  void read(std::string_view key, bool& out) {
    if (const Json* v = optional(key)) out = doc_.boolean(*v, field(key));
  }

 private:
  const JsonDocument& doc_;
  const Json& value_;
  std::string field_;
  std::vector<std::string> known_;  // in the order asked, which is the order the docs list them
};

}  // namespace hashire
