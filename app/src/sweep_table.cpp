#include "thicket/app/sweep_table.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace thicket::app {
namespace {

bool is_number(const YAML::Node& node) {
  double value = 0.0;
  return node.IsScalar() && YAML::convert<double>::decode(node, value);
}

// The summary's numbers, flattened to column names.
void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& row) {
  if (!node.IsMap()) return;
  if (node["mean"] && is_number(node["mean"])) {
    row[prefix] = node["mean"].Scalar();
    if (node["stderr"] && is_number(node["stderr"])) row[prefix + ".stderr"] = node["stderr"].Scalar();
    return;
  }
  for (const auto& entry : node) {
    const std::string name = prefix.empty() ? entry.first.as<std::string>() : prefix + "." + entry.first.as<std::string>();
    if (is_number(entry.second)) {
      row[name] = entry.second.Scalar();
    } else {
      flatten(entry.second, name, row);
    }
  }
}

}  // namespace

std::string sweep_table_csv(const std::string& index_path) {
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
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> columns{"point"};
  const auto add_column = [&](const std::string& name) {
    if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
  };
  for (const auto& point : index["points"]) {
    if (point["status"].as<std::string>("") != "complete") continue;
    std::map<std::string, std::string> row;
    row["point"] = point["name"].as<std::string>();
    for (const auto& entry : point["set"]) {
      if (!is_number(entry.second)) continue;
      row[entry.first.as<std::string>()] = entry.second.Scalar();
      add_column(entry.first.as<std::string>());
    }
    const std::string summary = (folder / point["summary"].as<std::string>()).string();
    try {
      flatten(YAML::LoadFile(summary), "", row);
    } catch (const YAML::Exception& error) {
      throw std::runtime_error(summary + ": not a readable summary (" + error.msg + ")");
    }
    for (const auto& [name, value] : row) add_column(name);
    rows.push_back(std::move(row));
  }
  std::ostringstream csv;
  for (std::size_t k = 0; k < columns.size(); ++k) csv << (k ? "," : "") << columns[k];
  csv << "\n";
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const auto found = row.find(columns[k]);
      csv << (k ? "," : "") << (found == row.end() ? "nan" : found->second);
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace thicket::app
