#include "thicket/app/sweep_table.hpp"

#include <gtest/gtest.h>

#include "thicket/analysis/errors.hpp"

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
  const analysis::CsvTable table = sweep_table((folder / "index.yaml").string());
  std::filesystem::remove_all(folder);
  EXPECT_EQ(table.row_count(), 2u);  // the failed point is left out
  // The text grid value (model) and the text summary entry (run.status) are not columns.
  const std::vector<std::string> header{"point", "volume_fraction", "rheology.eta_s", "rheology.eta_s.stderr",
                                        "run.wall_seconds"};
  EXPECT_EQ(table.column_names(), header);
  EXPECT_EQ(table.numbers("volume_fraction"), (std::vector<double>{0.5, 0.55}));
  EXPECT_EQ(table.numbers("rheology.eta_s"), (std::vector<double>{12.5, 20}));
  EXPECT_EQ(table.numbers("rheology.eta_s.stderr"), (std::vector<double>{0.5, 1}));
  // A figure the point lacks is refused naming the point, at its entry in the index.
  try {
    (void)table.numbers("run.wall_seconds");
    ADD_FAILURE() << "a missing figure was read";
  } catch (const analysis::DataError& error) {
    EXPECT_EQ(std::string(error.what()), (folder / "index.yaml").string() +
                                             ":5:12: column 'run.wall_seconds' of point-0002: expected a finite "
                                             "number, got no value");
  }
}

}  // namespace
}  // namespace thicket::app
