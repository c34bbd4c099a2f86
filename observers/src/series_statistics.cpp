#include "thicket/observers/series_statistics.hpp"

#include <stdexcept>

namespace thicket::observers {

void SeriesStatistics::record(Sink& sink, const std::string& name, double value) {
  sink.append(name, value);
  means_[name].add(value);
}

void SeriesStatistics::record_row(Sink& sink, const std::string& name, std::span<const double> row,
                                  std::span<const std::string_view> column_names) {
  if (!column_names.empty() && column_names.size() != row.size()) {
    throw std::invalid_argument("SeriesStatistics: row '" + name + "' has " + std::to_string(row.size()) +
                                " values but " + std::to_string(column_names.size()) + " column names");
  }
  RowSeries& series = rows_[name];
  if (series.columns.empty()) {
    series.columns.resize(row.size());
    series.column_names.assign(column_names.begin(), column_names.end());
  } else if (series.columns.size() != row.size()) {
    throw std::invalid_argument("SeriesStatistics: row '" + name + "' changed width from " +
                                std::to_string(series.columns.size()) + " to " + std::to_string(row.size()));
  }
  sink.append_row(name, row);
  for (std::size_t k = 0; k < row.size(); ++k) series.columns[k].add(row[k]);
}

void SeriesStatistics::write(Sink& sink, Summary& summary, const std::string& prefix) const {
  for (const auto& [name, accumulator] : means_) {
    const double mean = accumulator.mean();
    const double error = accumulator.standard_error();
    sink.set_attribute(name + ".mean", mean);
    sink.set_attribute(name + ".stderr", error);
    summary.set(prefix + "." + name, Summary::Mean{mean, error, accumulator.count()});
  }
  for (const auto& [name, series] : rows_) {
    std::vector<double> means;
    std::vector<double> errors;
    for (const BlockedMean& column : series.columns) {
      means.push_back(column.mean());
      errors.push_back(column.standard_error());
    }
    sink.write(name + "_mean", means, {means.size()});
    sink.write(name + "_stderr", errors, {errors.size()});
    for (std::size_t k = 0; k < series.column_names.size(); ++k) {
      summary.set(prefix + "." + name + "." + series.column_names[k],
                  Summary::Mean{means[k], errors[k], series.columns[k].count()});
    }
  }
}

void SeriesStatistics::write_checkpoint(Sink& state) const {
  std::vector<std::string> scalar_names;
  Sink& means = state.group("means");
  for (const auto& [name, accumulator] : means_) {
    scalar_names.push_back(name);
    accumulator.write_checkpoint(means, std::to_string(scalar_names.size() - 1));
  }
  write_names(state, "mean_names", scalar_names);
  std::vector<std::string> row_names;
  Sink& rows = state.group("rows");
  for (const auto& [name, series] : rows_) {
    Sink& row = rows.group(std::to_string(row_names.size()));
    row_names.push_back(name);
    write_names(row, "column_names", series.column_names);
    for (std::size_t k = 0; k < series.columns.size(); ++k) series.columns[k].write_checkpoint(row, std::to_string(k));
    write_value(row, "width", static_cast<std::int64_t>(series.columns.size()));
  }
  write_names(state, "row_names", row_names);
}

void SeriesStatistics::read_checkpoint(const StateReader& state) {
  means_.clear();
  rows_.clear();
  const std::vector<std::string> scalar_names = state.names("mean_names");
  const StateReader means = state.group("means");
  for (std::size_t k = 0; k < scalar_names.size(); ++k) means_[scalar_names[k]].read_checkpoint(means, std::to_string(k));
  const std::vector<std::string> row_names = state.names("row_names");
  const StateReader rows = state.group("rows");
  for (std::size_t r = 0; r < row_names.size(); ++r) {
    const StateReader row = rows.group(std::to_string(r));
    RowSeries& series = rows_[row_names[r]];
    series.column_names = row.names("column_names");
    series.columns.resize(static_cast<std::size_t>(row.integer("width")));
    for (std::size_t k = 0; k < series.columns.size(); ++k) series.columns[k].read_checkpoint(row, std::to_string(k));
  }
}

}  // namespace thicket::observers
