#include "thicket/framework/config_error.hpp"

#include <sstream>
#include <utility>

namespace thicket {

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
namespace {

// "FILE:LINE:COLUMN: key.path: expected EXPECTED, got GOT"; an unknown line or column and an
// empty key path are left out rather than printed as zeros or an empty field.
std::string format_message(const SourceLocation& where, const std::string& key_path,
                           const std::string& expected, const std::string& got) {
  std::string message = where.file;
  if (where.line > 0) {
    message += ':' + std::to_string(where.line);
    if (where.column > 0) message += ':' + std::to_string(where.column);
  }
  message += ": ";
  if (!key_path.empty()) message += key_path + ": ";
  message += "expected " + expected + ", got " + got;
  return message;
}

}  // namespace

ConfigError::ConfigError(SourceLocation where, std::string key_path, std::string expected,
                         std::string got)
    : std::runtime_error(format_message(where, key_path, expected, got)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      expected_(std::move(expected)),
      got_(std::move(got)) {}

}  // namespace thicket
