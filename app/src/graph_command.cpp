#include "thicket/app/graph_command.hpp"

#include <charconv>
#include <ostream>
#include <sstream>

#include <boost/program_options.hpp>
#include <yaml-cpp/yaml.h>

#include "thicket/app/command_line.hpp"
#include "thicket/app/option_parsing.hpp"
#include "thicket/app/output_files.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/graphs/graph_export.hpp"
#include "thicket/graphs/network_statistics.hpp"
#include "thicket/observers/contact_archive.hpp"

namespace thicket::app {
namespace po = boost::program_options;
namespace {

std::int64_t parse_snapshot(const std::string& text) {
  if (text == "last") return -1;
  std::int64_t k = 0;
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), k);
  if (text.empty() || status != std::errc() || end != text.data() + text.size() || k < 0) {
    throw po::error("--snapshot expects a snapshot number (0, 1, ...) or 'last', got '" + text + "'");
  }
  return k;
}

std::string statistics_yaml(const graphs::NetworkStatistics& s, const observers::ArchivedSnapshot& snapshot,
                            const std::string& subnetwork) {
  YAML::Emitter yaml;
  yaml.SetDoublePrecision(12);
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "snapshot" << YAML::Value << snapshot.index();
  yaml << YAML::Key << "strain" << YAML::Value << snapshot.view().clock.strain;
  yaml << YAML::Key << "subnetwork" << YAML::Value << subnetwork;
  yaml << YAML::Key << "edges" << YAML::Value << s.edges;
  yaml << YAML::Key << "vertices_in_contact" << YAML::Value << s.vertices_in_contact;
  yaml << YAML::Key << "components" << YAML::Value << s.components;
  yaml << YAML::Key << "largest_cluster_fraction" << YAML::Value << s.largest_cluster_fraction;
  yaml << YAML::Key << "triangles" << YAML::Value << s.triangles;
  yaml << YAML::Key << "clustering" << YAML::Value << s.clustering;
  yaml << YAML::Key << "cycle_rank" << YAML::Value << s.cycle_rank;
  yaml << YAML::Key << "max_core" << YAML::Value << s.max_core;
  yaml << YAML::Key << "percolates" << YAML::Value << YAML::Flow << YAML::BeginMap;
  yaml << YAML::Key << "x" << YAML::Value << s.percolates[0];
  yaml << YAML::Key << "y" << YAML::Value << s.percolates[1];
  yaml << YAML::Key << "z" << YAML::Value << s.percolates[2];
  yaml << YAML::EndMap << YAML::EndMap;
  return yaml.c_str();
}

}  // namespace

int graph_command(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  po::options_description options("thicket graph OUT.h5 options");
  std::string file;
  std::string snapshot_text = "last";
  std::string format;
  std::string output;
  std::string subnetwork = "all";
  std::string observer = "force_network";
  options.add_options()("help,h", "show this help")(
      "snapshot", po::value(&snapshot_text), "which stored snapshot: a number from 0, or last (default)")(
      "format", po::value(&format), "export format: graphml (NetworkX, Gephi) or dot (Graphviz)")(
      "output,o", po::value(&output), "file to write the export to")(
      "overwrite", "replace an existing export file")(
      "stats", "print the analyses of the snapshot as YAML instead of exporting")(
      "subnetwork", po::value(&subnetwork), "all (default), strong, weak, frictional or sliding")(
      "observer", po::value(&observer), "name of the force_network observer in the run (default force_network)");
  const po::variables_map vm = parse_with_positional(arguments, options, file);
  if (vm.count("help") != 0u) {
    out << options << "\n";
    return exit_ok;
  }
  const bool stats = vm.count("stats") != 0u;
  if (file.empty()) throw po::error("missing OUT.h5");
  if (!stats && (format.empty() || output.empty())) {
    throw po::error("give --format graphml|dot and -o FILE, or --stats");
  }
  if (!stats && format != "graphml" && format != "dot") {
    throw po::error("--format expects graphml or dot, got '" + format + "'");
  }

  if (!stats) check_writable_output(output, "export", vm.count("overwrite") != 0u, {{file, "the run file"}});
  const Hdf5Input input(file);
  const auto snapshot = observers::ArchivedSnapshot::read(input, "/observers/" + observer, parse_snapshot(snapshot_text));
  const graphs::ForceNetwork network = graphs::build_force_network(snapshot.view());
  const graphs::ForceSubnetwork view = graphs::named_subnetwork(network, subnetwork);
  if (stats) {
    out << statistics_yaml(graphs::network_statistics(view), snapshot, subnetwork) << "\n";
    return exit_ok;
  }
  std::ostringstream stream;
  if (format == "graphml") {
    graphs::write_force_network_graphml(stream, view);
  } else {
    graphs::write_force_network_dot(stream, view);
  }
  try {
    write_file_whole(output, stream.str());
  } catch (const std::exception& error) {
    err << "thicket: " << error.what() << "\n";
    return exit_bad_input;
  }
  out << "thicket: snapshot " << snapshot.index() << " (strain " << snapshot.view().clock.strain << ", subnetwork "
      << subnetwork << ", " << graphs::contact_count(view) << " contacts) written to " << output << "\n";
  return exit_ok;
}

}  // namespace thicket::app
