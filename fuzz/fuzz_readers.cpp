// libFuzzer target: the readers of files a user hands to thicket, on any bytes.
//
// Every input is given to each reader whose format it could be:
//   - HDF5, in two forms: bytes carrying the HDF5 signature at offset 0, 512, 1024, ... (a
//     damaged file: written to a scratch file as they are), or a text starting with the line
//     `#--hdf5` that lists the file's objects (fuzz/hdf5_spec.hpp: written with libhdf5 into a
//     well-formed file, so that what the file holds varies rather than its bytes). Either is
//     read through Hdf5Input as the commands read a run's output: the
//     status attribute and /scene that sweep's point_status reads (structured inputs only), read_final_state (a restart from
//     particles.from, physics/src/final_state.cpp), and the last force_network snapshot with
//     the analyses `thicket graph --stats` prints (observers/src/contact_archive.cpp);
//   - CSV: analysis::CsvTable::parse, then every column (up to 16) as numbers and as positive
//     numbers, as the fits read it (`thicket fit KIND DATA.csv`);
//   - a sweep index.yaml: app::sweep_table, then every column of that table, as
//     `thicket fit KIND SWEEP/index.yaml` reads it. The text after a line `#--summary` (if
//     any) is the point summary `point-0000.summary.yaml` beside the index; without one, a
//     fixed valid summary is there.
// Inputs are capped at 64 KiB; the scratch files live in a private folder under TMPDIR.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_input.hpp"
#include "hdf5_spec.hpp"
#include "thicket/analysis/csv_table.hpp"
#include "thicket/app/sweep_table.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/graphs/force_network.hpp"
#include "thicket/graphs/network_statistics.hpp"
#include "thicket/observers/contact_archive.hpp"
#include "thicket/physics/final_state.hpp"

namespace {

constexpr std::size_t max_input_bytes = 64 * 1024;
constexpr std::size_t max_columns_read = 16;
constexpr std::string_view hdf5_signature("\x89HDF\r\n\x1a\n", 8);
constexpr std::string_view summary_marker = "\n#--summary\n";
constexpr std::string_view hdf5_spec_marker = "#--hdf5\n";
constexpr std::string_view fixed_summary =
    "run:\n  status: complete\n  steps: 100\n  wall_seconds: 0.5\n"
    "rheology:\n  eta_s: {mean: 2.5, stderr: 0.1, samples: 10}\n  stress_contact: {xy: {mean: 1.0, stderr: 0.1}}\n";

const thicket::fuzz::ScratchFolder& scratch() {
  static const thicket::fuzz::ScratchFolder folder;
  return folder;
}

// HDF5 looks for its superblock at 0, 512, 1024, 2048, ...
bool has_hdf5_signature(std::string_view bytes) {
  for (std::size_t at = 0; at + hdf5_signature.size() <= bytes.size(); at = at == 0 ? 512 : 2 * at) {
    if (bytes.substr(at, hdf5_signature.size()) == hdf5_signature) return true;
  }
  return false;
}

const std::uint8_t* bytes_of(std::string_view text) { return reinterpret_cast<const std::uint8_t*>(text.data()); }

// `damaged_bytes`: the file is the input's bytes. Its variable-length texts (the status
// attribute, /scene) are then not read: on a damaged length or global heap libhdf5 allocates
// and fills up to 4 GiB, or loops in its heap cache for minutes, before thicket could check
// (docs/fuzzing.md); the structured inputs read them.
void read_as_run_output(const std::string& path, bool damaged_bytes) {
  if (!damaged_bytes) {
    thicket::fuzz::expect_refusal_at_most([&] {
      const thicket::Hdf5Input input(path);
      (void)input.attribute_text("/", "status");
    });
    thicket::fuzz::expect_refusal_at_most([&] {
      const thicket::Hdf5Input input(path);
      (void)input.read_text("scene");
    });
  }
  thicket::fuzz::expect_refusal_at_most([&] { (void)thicket::physics::read_final_state(path); });
  thicket::fuzz::expect_refusal_at_most([&] {
    const thicket::Hdf5Input input(path);
    const auto snapshot = thicket::observers::ArchivedSnapshot::read(input, "/observers/force_network", -1);
    const thicket::graphs::ForceNetwork network = thicket::graphs::build_force_network(snapshot.view());
    (void)thicket::graphs::network_statistics(thicket::graphs::named_subnetwork(network, "all"));
  });
}

void read_as_table(const thicket::analysis::CsvTable& table) {
  const auto& names = table.column_names();
  for (std::size_t k = 0; k < std::min(names.size(), max_columns_read); ++k) {
    thicket::fuzz::expect_refusal_at_most([&] { (void)table.numbers(names[k]); });
    thicket::fuzz::expect_refusal_at_most([&] { (void)table.positive_numbers(names[k]); });
  }
}

void read_as_csv(std::string_view text) {
  thicket::fuzz::expect_refusal_at_most([&] {
    std::istringstream input{std::string(text)};
    read_as_table(thicket::analysis::CsvTable::parse(input, "input.csv"));
  });
}

void read_as_sweep_index(std::string_view text) {
  std::string_view index = text;
  std::string_view summary = fixed_summary;
  if (const std::size_t marker = text.find(summary_marker); marker != std::string_view::npos) {
    index = text.substr(0, marker + 1);
    summary = text.substr(marker + summary_marker.size());
  }
  (void)scratch().write("point-0000.summary.yaml", bytes_of(summary), summary.size());
  const std::string path = scratch().write("index.yaml", bytes_of(index), index.size());
  thicket::fuzz::expect_refusal_at_most([&] { read_as_table(thicket::app::sweep_table(path)); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > max_input_bytes) return -1;  // not added to the corpus
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.starts_with(hdf5_spec_marker)) {
    const std::string path = (scratch().path() / "spec.h5").string();
    if (thicket::fuzz::Hdf5Spec::write(std::string(bytes.substr(hdf5_spec_marker.size())), path)) {
      read_as_run_output(path, false);
    }
    return 0;
  }
  if (has_hdf5_signature(bytes)) {
    read_as_run_output(scratch().write("input.h5", data, size), true);
    return 0;
  }
  read_as_csv(bytes);
  read_as_sweep_index(bytes);
  return 0;
}
