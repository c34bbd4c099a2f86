#include "thicket/app/sweep_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace thicket::app {
namespace {

TEST(SweepTable, OneRowPerCompletePointWithGridKeysAndSummaryFigures) {
  const auto folder = std::filesystem::temp_directory_path() / ("thicket_sweep_table_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "index.yaml")
      << "keys: [volume_fraction, forces.lubrication.model]\npoints:\n"
      << "  - {name: point-0000, summary: point-0000.summary.yaml, status: complete,"
         " set: {volume_fraction: 0.5, forces.lubrication.model: full}}\n"
      << "  - {name: point-0001, summary: point-0001.summary.yaml, status: \"failed: blew up\","
         " set: {volume_fraction: 0.6, forces.lubrication.model: full}}\n"
      << "  - {name: point-0002, summary: point-0002.summary.yaml, status: complete,"
         " set: {volume_fraction: 0.55, forces.lubrication.model: full}}\n";
  std::ofstream(folder / "point-0000.summary.yaml")
      << "rheology:\n  eta_s: {mean: 12.5, stderr: 0.5, samples: 100}\nrun: {wall_seconds: 3, status: complete}\n";
  std::ofstream(folder / "point-0002.summary.yaml") << "rheology:\n  eta_s: {mean: 20, stderr: 1, samples: 90}\n";
  const std::string csv = sweep_table_csv((folder / "index.yaml").string());
  std::filesystem::remove_all(folder);
  std::istringstream lines(csv);
  std::string header, first, second, extra;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_FALSE(std::getline(lines, extra)) << csv;  // the failed point is left out
  // The text grid value (model) and the text summary entry (run.status) are not columns.
  EXPECT_EQ(header, "point,volume_fraction,rheology.eta_s,rheology.eta_s.stderr,run.wall_seconds") << csv;
  EXPECT_EQ(first, "point-0000,0.5,12.5,0.5,3");
  EXPECT_EQ(second, "point-0002,0.55,20,1,nan");  // a figure the point lacks is nan
}

}  // namespace
}  // namespace thicket::app
