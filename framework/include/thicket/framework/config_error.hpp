#pragma once
#include <stdexcept>
#include <string>

namespace thicket {

// Where a value came from: a scene file, or a `--set` argument (file "--set", line 1).
struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

// A mistake in the scene. what() is the one-line message
//   FILE:LINE:COLUMN: key.path: expected EXPECTED, got GOT
// that the command line prints before exiting non-zero.
// A number as the messages and facts write it: six significant digits, the stream's default.
[[nodiscard]] std::string number_text(double value);

class ConfigError : public std::runtime_error {
 public:
  ConfigError(SourceLocation where, std::string key_path, std::string expected, std::string got);

  [[nodiscard]] const SourceLocation& where() const { return where_; }
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  [[nodiscard]] const std::string& expected() const { return expected_; }
  [[nodiscard]] const std::string& got() const { return got_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string expected_;
  std::string got_;
};

}  // namespace thicket
