#include "thicket/observers/force_network_observer.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "thicket/graphs/betweenness.hpp"
#include "thicket/graphs/force_chains.hpp"
#include "thicket/graphs/graph_export.hpp"
#include "thicket/graphs/network_statistics.hpp"

namespace thicket::observers {
namespace {

ParameterSpec flag(const std::string& name, const std::string& doc, const std::string& default_value) {
  return declare(name, ParameterType::boolean, doc).defaults_to(default_value);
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
  schema->add(declare("export", ParameterType::choice,
                      "also store each snapshot's whole graph as text: graphml (NetworkX, Gephi) or dot (Graphviz)")
                  .one_of({"none", "graphml", "dot"})
                  .defaults_to("none"));
  schema->add(declare("chain_angle", ParameterType::real,
                      "force chains (Peters et al. 2005): largest angle, in degrees, between a link and both "
                      "grains' major principal stress directions")
                  .defaults_to("45")
                  .greater_than(0.0)
                  .at_most(90.0));
  schema->add(declare("chain_stress_factor", ParameterType::real,
                      "force chains: a grain is highly stressed when |sigma_1| exceeds this times the mean |sigma_1|")
                  .defaults_to("1")
                  .at_least(0.0));
  schema->add(declare("chain_min_length", ParameterType::integer, "force chains: the fewest grains a chain has")
                  .defaults_to("3")
                  .at_least(2.0));
  return {"force_network", schema->doc(), schema};
}

ForceNetworkObserver::ForceNetworkObserver(const Settings& params)
    : keep_contacts_(params.boolean("keep_contacts")),
      export_format_(params.text("export")),
      betweenness_(params.boolean("betweenness")) {
  chains_.angle_degrees = params.real("chain_angle");
  chains_.stress_factor = params.real("chain_stress_factor");
  chains_.min_length = static_cast<std::size_t>(params.integer("chain_min_length"));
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
  {
    const graphs::ForceChains chains = graphs::find_force_chains(network, chains_);
    Sink& group = sink.group("chains");
    SeriesStatistics& statistics = statistics_["chains"];
    const auto grains = static_cast<double>(boost::num_vertices(network));
    statistics.record(group, "count", static_cast<double>(chains.chains.size()));
    statistics.record(group, "grain_fraction", grains > 0 ? static_cast<double>(chains.grains_in_chains) / grains : 0.0);
    statistics.record(group, "mean_length", chains.mean_length);
    statistics.record(group, "longest", static_cast<double>(chains.longest));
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

void ForceNetworkObserver::write_checkpoint(Sink& state) const {
  write_value(state, "observed", observed_);
  write_value(state, "kept", archive_.kept());
  std::vector<std::string> names;
  Sink& statistics = state.group("statistics");
  for (const auto& [name, series] : statistics_) {
    series.write_checkpoint(statistics.group(std::to_string(names.size())));
    names.push_back(name);
  }
  write_names(state, "statistics_names", names);
}

void ForceNetworkObserver::read_checkpoint(const StateReader& state) {
  observed_ = state.integer("observed");
  archive_.continue_after(state.integer("kept"));
  statistics_.clear();
  const StateReader statistics = state.group("statistics");
  const std::vector<std::string> names = state.names("statistics_names");
  for (std::size_t k = 0; k < names.size(); ++k) statistics_[names[k]].read_checkpoint(statistics.group(std::to_string(k)));
}

}  // namespace thicket::observers
