#include "thicket/framework/memory_sink.hpp"

#include <stdexcept>

namespace thicket {

void MemorySink::append(std::string_view series, double value) {
  auto& d = datasets_[std::string(series)];
  if (d.shape.empty()) d.shape = {0};
  if (d.shape.size() != 1) throw std::invalid_argument("MemorySink: " + std::string(series) + " is not 1-D");
  d.values.push_back(value);
  ++d.shape[0];
}

void MemorySink::append_row(std::string_view series, std::span<const double> row) {
  auto& d = datasets_[std::string(series)];
  if (d.shape.empty()) d.shape = {0, row.size()};
  if (d.shape.size() != 2 || d.shape[1] != row.size()) {
    throw std::invalid_argument("MemorySink: row width of " + std::string(series) + " changed");
  }
  d.values.insert(d.values.end(), row.begin(), row.end());
  ++d.shape[0];
}

void MemorySink::write(std::string_view dataset, std::span<const double> values, std::vector<std::size_t> shape) {
  datasets_[std::string(dataset)] = Dataset{{values.begin(), values.end()}, std::move(shape)};
}

void MemorySink::write(std::string_view dataset, std::span<const std::int64_t> values, std::vector<std::size_t> shape) {
  Dataset d;
  d.shape = std::move(shape);
  for (std::int64_t v : values) d.values.push_back(static_cast<double>(v));
  datasets_[std::string(dataset)] = std::move(d);
}

void MemorySink::write_text(std::string_view dataset, std::string_view text) { texts_[std::string(dataset)] = text; }
void MemorySink::set_attribute(std::string_view name, double value) { attributes_[std::string(name)] = value; }
void MemorySink::set_attribute(std::string_view name, std::int64_t value) { attributes_[std::string(name)] = value; }
void MemorySink::set_attribute(std::string_view name, std::string_view value) {
  attributes_[std::string(name)] = std::string(value);
}

Sink& MemorySink::group(std::string_view name) {
  auto it = children_.find(name);
  if (it == children_.end()) it = children_.emplace(std::string(name), std::make_unique<MemorySink>()).first;
  return *it->second;
}

const MemorySink::Dataset& MemorySink::dataset(const std::string& name) const {
  const auto it = datasets_.find(name);
  if (it == datasets_.end()) throw std::out_of_range("MemorySink: no dataset " + name);
  return it->second;
}

}  // namespace thicket
