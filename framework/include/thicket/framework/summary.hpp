#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <variant>

namespace thicket {

// The run's figures for `--summary`: run facts and each observer's steady-state means.
// Keys are dotted paths (`rheology.eta_s`); a mean is written as {mean, stderr, samples}.
class Summary {
 public:
  struct Mean {
    double mean;
    double stderr_;
    std::int64_t samples;
  };
  using Value = std::variant<double, std::int64_t, std::string, Mean>;

  void set(const std::string& key, Value value) { entries_[key] = std::move(value); }
  [[nodiscard]] const std::map<std::string, Value>& entries() const { return entries_; }
  // Nested YAML, one map level per dot in the key.
  [[nodiscard]] std::string to_yaml() const;

 private:
  std::map<std::string, Value> entries_;
};

}  // namespace thicket
