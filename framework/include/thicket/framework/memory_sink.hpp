#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "thicket/framework/sink.hpp"

namespace thicket {

// A Sink that keeps everything in memory: for unit tests of observers (yours too) and for
// callers that want an observer's numbers without a file.
class MemorySink final : public Sink {
 public:
  struct Dataset {
    std::vector<double> values;
    std::vector<std::size_t> shape;
  };
  using Attribute = std::variant<double, std::int64_t, std::string>;

  void append(std::string_view series, double value) override;
  void append_row(std::string_view series, std::span<const double> row) override;
  void write(std::string_view dataset, std::span<const double> values, std::vector<std::size_t> shape) override;
  void write(std::string_view dataset, std::span<const std::int64_t> values, std::vector<std::size_t> shape) override;
  void write_text(std::string_view dataset, std::string_view text) override;
  void set_attribute(std::string_view name, double value) override;
  void set_attribute(std::string_view name, std::int64_t value) override;
  void set_attribute(std::string_view name, std::string_view value) override;
  Sink& group(std::string_view name) override;
  void flush() override { ++flushes_; }

  [[nodiscard]] const Dataset& dataset(const std::string& name) const;  // throws std::out_of_range
  [[nodiscard]] bool has_dataset(const std::string& name) const { return datasets_.count(name) != 0; }
  [[nodiscard]] const std::string& text(const std::string& name) const { return texts_.at(name); }
  [[nodiscard]] const Attribute& attribute(const std::string& name) const { return attributes_.at(name); }
  [[nodiscard]] const MemorySink& child(const std::string& name) const { return *children_.at(name); }
  [[nodiscard]] bool has_child(const std::string& name) const { return children_.count(name) != 0; }
  [[nodiscard]] int flushes() const { return flushes_; }

 private:
  std::map<std::string, Dataset, std::less<>> datasets_;
  std::map<std::string, std::string, std::less<>> texts_;
  std::map<std::string, Attribute, std::less<>> attributes_;
  std::map<std::string, std::unique_ptr<MemorySink>, std::less<>> children_;
  int flushes_ = 0;
};

}  // namespace thicket
