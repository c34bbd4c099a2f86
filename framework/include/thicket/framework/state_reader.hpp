#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/sink.hpp"

namespace thicket {

class Hdf5Input;

// Reads back one group of a checkpoint (docs/output-format.md, "Checkpoints"), as the Sink that
// wrote it laid it out: datasets by name, child groups by name. Every number comes back with
// the bits it was written with (doubles are stored as IEEE binary64), which is what makes a
// resumed run bitwise the uninterrupted one. A missing or malformed entry is a
// std::runtime_error naming the file and the object.
class StateReader {
 public:
  StateReader(const Hdf5Input& input, std::string group);

  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::vector<double> reals(const std::string& name) const;
  [[nodiscard]] std::vector<std::int64_t> integers(const std::string& name) const;
  [[nodiscard]] std::vector<Vec3> vectors(const std::string& name) const;
  [[nodiscard]] double real(const std::string& name) const;          // a dataset of one value
  [[nodiscard]] std::int64_t integer(const std::string& name) const;  // a dataset of one value
  [[nodiscard]] std::string text(const std::string& name) const;
  // A list of names write_names wrote (one per line of a text dataset).
  [[nodiscard]] std::vector<std::string> names(const std::string& name) const;
  [[nodiscard]] StateReader group(const std::string& name) const;
  // The clock write_clock wrote into this group (step, time, strain).
  [[nodiscard]] Clock clock() const;
  // The names of the child groups, sorted.
  [[nodiscard]] std::vector<std::string> groups() const;
  [[nodiscard]] const std::string& path() const { return group_; }

 private:
  [[nodiscard]] std::string child(const std::string& name) const;
  const Hdf5Input* input_;
  std::string group_;
};

// The writing side of single values, as StateReader::real / integer read them back (vectors:
// write_vectors of vector_datasets.hpp).
void write_value(Sink& sink, std::string_view name, double value);
void write_value(Sink& sink, std::string_view name, std::int64_t value);
// A clock as three values of `sink`: step, time, strain (StateReader::clock reads them).
void write_clock(Sink& sink, const Clock& clock);
// Names without line breaks (series, groups, dataset paths), as one text dataset.
void write_names(Sink& sink, std::string_view name, const std::vector<std::string>& names);

}  // namespace thicket
