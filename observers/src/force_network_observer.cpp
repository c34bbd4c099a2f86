#include "thicket/observers/force_network_observer.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "thicket/graphs/betweenness.hpp"
#include "thicket/graphs/graph_export.hpp"
#include "thicket/graphs/network_statistics.hpp"

namespace thicket::observers {
namespace {

ParameterSpec flag(const std::string& name, const std::string& doc, const std::string& default_value) {
  ParameterSpec spec;
  spec.name = name;
  spec.type = ParameterType::boolean;
  spec.doc = doc;
  spec.default_value = default_value;
  return spec;
}

}  // namespace

ComponentInfo ForceNetworkObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "force_network",
      "Graph analyses of the contact network (clusters, percolation, triangles, cycles, k-cores) per snapshot.");
  schema->add(flag("strong", "also analyse the strong subnetwork, theta > 1 (Radjai et al. 1998)", "true"));
  schema->add(flag("weak", "also analyse the weak subnetwork, theta <= 1", "false"));
  schema->add(flag("frictional", "also analyse the contacts with friction active (sticking or sliding)", "false"));
  schema->add(flag("sliding", "also analyse the sliding (mobilized) contacts", "false"));
  schema->add(flag("keep_contacts", "store each snapshot's contact list, for `thicket graph` after the run", "true"));
  schema->add(flag("betweenness", "record the betweenness centrality of the whole network (O(V E): slow)", "false"));
  ParameterSpec format;
  format.name = "export";
  format.type = ParameterType::choice;
  format.doc = "also store each snapshot's whole graph as text: graphml (NetworkX, Gephi) or dot (Graphviz)";
  format.default_value = "none";
  format.choices = {"none", "graphml", "dot"};
  schema->add(std::move(format));
  return {"force_network", schema->doc(), schema};
}

ForceNetworkObserver::ForceNetworkObserver(const Settings& params)
    : keep_contacts_(params.boolean("keep_contacts")),
      export_format_(params.text("export")),
      betweenness_(params.boolean("betweenness")) {
  subnetworks_.push_back("all");
  for (const std::string name : {"strong", "weak", "frictional", "sliding"}) {
    if (params.boolean(name)) subnetworks_.push_back(name);
  }
}

void ForceNetworkObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  const graphs::ForceNetwork network = graphs::build_force_network(snapshot);
  for (const std::string& name : subnetworks_) {
    const graphs::NetworkStatistics s = graphs::network_statistics(graphs::named_subnetwork(network, name));
    Sink& group = sink.group(name);
    SeriesStatistics& statistics = statistics_[name];
    for (const auto& [quantity, value] : s.named_values()) statistics.record(group, quantity, value);
  }
  if (betweenness_) {
    const std::vector<double> b = graphs::betweenness_centrality(network);
    const double max = b.empty() ? 0.0 : *std::max_element(b.begin(), b.end());
    const double mean = b.empty() ? 0.0 : std::accumulate(b.begin(), b.end(), 0.0) / static_cast<double>(b.size());
    statistics_["all"].record(sink.group("all"), "max_betweenness", max);
    statistics_["all"].record(sink.group("all"), "mean_betweenness", mean);
  }
  if (keep_contacts_) archive_.write(snapshot, sink);
  if (export_format_ != "none") {
    std::ostringstream text;
    if (export_format_ == "graphml") {
      graphs::write_force_network_graphml(text, network);
    } else {
      graphs::write_force_network_dot(text, network);
    }
    sink.write_text(export_format_ + "_" + std::to_string(observed_), text.str());
  }
  ++observed_;
}

void ForceNetworkObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  for (const auto& [name, statistics] : statistics_) statistics.write(sink.group(name), summary, prefix + "." + name);
}

}  // namespace thicket::observers
