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

}  // namespace thicket::observers
