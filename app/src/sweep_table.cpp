#include "thicket/app/sweep_table.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace thicket::app {
namespace {

bool is_number(const YAML::Node& node) {
  double value = 0.0;
  return node.IsScalar() && YAML::convert<double>::decode(node, value);
}

using Cell = analysis::CsvTable::SourcedCell;

Cell cell_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  return {node.Scalar(), file, mark.is_null() ? 0u : static_cast<std::size_t>(mark.line + 1),
          mark.is_null() ? 0u : static_cast<std::size_t>(mark.column + 1)};
}

// The summary's numbers, flattened to column names, each with where it is in the summary file.
void flatten(const YAML::Node& node, const std::string& prefix, const std::string& file,
             std::map<std::string, Cell>& row) {
  if (!node.IsMap()) return;
  if (node["mean"] && is_number(node["mean"])) {
    row[prefix] = cell_of(node["mean"], file);
    if (node["stderr"] && is_number(node["stderr"])) row[prefix + ".stderr"] = cell_of(node["stderr"], file);
    return;
  }
  for (const auto& entry : node) {
    const std::string name = prefix.empty() ? entry.first.as<std::string>() : prefix + "." + entry.first.as<std::string>();
    if (is_number(entry.second)) {
      row[name] = cell_of(entry.second, file);
    } else {
      flatten(entry.second, name, file, row);
    }
  }
}

}  // namespace

analysis::CsvTable sweep_table(const std::string& index_path) {
  YAML::Node index;
  try {
    index = YAML::LoadFile(index_path);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(index_path + ": not a readable sweep index (" + error.msg + ")");
  }
  if (!index["points"] || !index["points"].IsSequence()) {
    throw std::runtime_error(index_path + ": not a sweep index (no list of points)");
  }
  const std::filesystem::path folder = std::filesystem::path(index_path).parent_path();
  struct PointRow {
    Cell place;  // the point's entry in the index
    std::map<std::string, Cell> values;
  };
  std::vector<PointRow> rows;
  std::vector<std::string> columns{"point"};
  const auto add_column = [&](const std::string& name) {
    if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
  };
  for (const auto& point : index["points"]) {
    if (point["status"].as<std::string>("") != "complete") continue;
    PointRow row;
    row.place = cell_of(point["name"], index_path);
    row.values["point"] = row.place;
    for (const auto& entry : point["set"]) {
      if (!is_number(entry.second)) continue;
      row.values[entry.first.as<std::string>()] = cell_of(entry.second, index_path);
      add_column(entry.first.as<std::string>());
    }
    const std::string summary = (folder / point["summary"].as<std::string>()).string();
    try {
      flatten(YAML::LoadFile(summary), "", summary, row.values);
    } catch (const YAML::Exception& error) {
      throw std::runtime_error(summary + ": not a readable summary (" + error.msg + ")");
    }
    for (const auto& [name, value] : row.values) add_column(name);
    rows.push_back(std::move(row));
  }
  std::vector<analysis::CsvTable::SourcedRow> table_rows;
  for (PointRow& row : rows) {
    analysis::CsvTable::SourcedRow sourced{row.place.text, index_path, row.place.line, row.place.column, {}};
    for (const std::string& column : columns) {
      const auto found = row.values.find(column);
      sourced.cells.push_back(found == row.values.end() ? Cell{} : found->second);
    }
    table_rows.push_back(std::move(sourced));
  }
  return analysis::CsvTable::from_rows(index_path, columns, std::move(table_rows));
}

}  // namespace thicket::app
