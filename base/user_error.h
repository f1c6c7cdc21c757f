#pragma once
// A mistake in something the user gave us (a file, a field, an option), as opposed to a bug in hashire.
// tools/ turns it into exactly one line on stderr and exit code 2; bugs stay assertions.

#include <stdexcept>
#include <string>

namespace hashire {

// Where in the user's input the mistake is. Every part is optional; what() joins those present as
// "file:line:column: field: message", the form compilers use so that editors can jump to it.
struct SourceLocation {
  std::string file;
  int line = 0;       // 1-based; 0 = unknown
  int column = 0;     // 1-based; 0 = unknown
  std::string field;  // e.g. "capsules[3].radius" when the error is about a value, not a position
};

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message), message_(message) {}
  UserError(SourceLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the location prefix

 private:
  static std::string format(const SourceLocation& where, const std::string& message) {
    // Appends only: GCC 12 warns falsely (-Wrestrict, PR105329) on chains of std::string operator+.
    std::string out;
    if (!where.file.empty()) {
      out.append(where.file);
      if (where.line > 0) {
        out.append(":").append(std::to_string(where.line));
        if (where.column > 0) out.append(":").append(std::to_string(where.column));
      }
      out.append(": ");
    }
    if (!where.field.empty()) out.append(where.field).append(": ");
    return out.append(message);
  }

  SourceLocation where_;
  std::string message_;
};

}  // namespace hashire
