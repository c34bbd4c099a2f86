#include "thicket/framework/state_reader.hpp"

#include <stdexcept>

#include "thicket/framework/hdf5_output.hpp"

namespace thicket {

StateReader::StateReader(const Hdf5Input& input, std::string group) : input_(&input), group_(std::move(group)) {
  if (!input_->exists(group_)) throw std::runtime_error(input_->path() + ": has no group " + group_);
}

std::string StateReader::child(const std::string& name) const {
  return group_ == "/" ? "/" + name : group_ + "/" + name;
}

bool StateReader::has(const std::string& name) const { return input_->exists(child(name)); }

std::vector<double> StateReader::reals(const std::string& name) const { return input_->read_reals(child(name)); }

std::vector<std::int64_t> StateReader::integers(const std::string& name) const {
  return input_->read_integers(child(name));
}

std::vector<Vec3> StateReader::vectors(const std::string& name) const { return input_->read_vectors(child(name)); }

double StateReader::real(const std::string& name) const {
  const std::vector<double> values = reals(name);
  if (values.size() != 1) throw std::runtime_error(input_->path() + ": " + child(name) + " does not hold one value");
  return values.front();
}

std::int64_t StateReader::integer(const std::string& name) const {
  const std::vector<std::int64_t> values = integers(name);
  if (values.size() != 1) throw std::runtime_error(input_->path() + ": " + child(name) + " does not hold one value");
  return values.front();
}

std::string StateReader::text(const std::string& name) const { return input_->read_text(child(name)); }

std::vector<std::string> StateReader::names(const std::string& name) const {
  const std::string text = this->text(name);
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    names.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return names;
}

Clock StateReader::clock() const { return {.step = integer("step"), .time = real("time"), .strain = real("strain")}; }

StateReader StateReader::group(const std::string& name) const { return StateReader(*input_, child(name)); }

std::vector<std::string> StateReader::groups() const { return input_->child_groups(group_); }

void write_value(Sink& sink, std::string_view name, double value) {
  sink.write(name, std::span<const double>(&value, 1), {1});
}

void write_value(Sink& sink, std::string_view name, std::int64_t value) {
  sink.write(name, std::span<const std::int64_t>(&value, 1), {1});
}

void write_clock(Sink& sink, const Clock& clock) {
  write_value(sink, "step", clock.step);
  write_value(sink, "time", clock.time);
  write_value(sink, "strain", clock.strain);
}

void write_names(Sink& sink, std::string_view name, const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& entry : names) {
    if (entry.find('\n') != std::string::npos) throw std::invalid_argument("write_names: a name with a line break");
    text += entry + "\n";
  }
  sink.write_text(name, text);
}

}  // namespace thicket
