#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace thicket {

// Where observers (and the physics module's final state) write. A Sink is one group of the
// run's output; observers never open files themselves. Every write is durable at the next
// flush, which the scheduler calls after each event.
class Sink {
 public:
  virtual ~Sink() = default;

  // Append one value to a 1-D series, created on first use.
  virtual void append(std::string_view series, double value) = 0;
  // Append one row to a 2-D series (rows x row.size()), created on first use; the row width
  // is fixed by the first row.
  virtual void append_row(std::string_view series, std::span<const double> row) = 0;
  // Write (or replace) a whole dataset of the given shape, row-major.
  virtual void write(std::string_view dataset, std::span<const double> values,
                     std::vector<std::size_t> shape) = 0;
  virtual void write(std::string_view dataset, std::span<const std::int64_t> values,
                     std::vector<std::size_t> shape) = 0;
  virtual void write_text(std::string_view dataset, std::string_view text) = 0;
  virtual void set_attribute(std::string_view name, double value) = 0;
  virtual void set_attribute(std::string_view name, std::int64_t value) = 0;
  virtual void set_attribute(std::string_view name, std::string_view value) = 0;
  // A child group, created on first use; the reference stays valid as long as this sink.
  virtual Sink& group(std::string_view name) = 0;
  virtual void flush() = 0;
};

}  // namespace thicket
