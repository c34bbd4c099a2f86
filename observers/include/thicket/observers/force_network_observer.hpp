#pragma once
#include <map>
#include <string>
#include <vector>

#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/graphs/force_chains.hpp"
#include "thicket/observers/contact_archive.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// The contact network of each snapshot as a graph (graphs/): the default analyses for the whole
// network and the chosen subnetworks as time series with steady means, the contact lists kept
// for `thicket graph`, and optionally each snapshot's graph as GraphML or DOT text.
class ForceNetworkObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit ForceNetworkObserver(const Settings& params);

  [[nodiscard]] Needs needs() const override { return Need::positions | Need::contacts; }
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state) const override;
  void read_checkpoint(const StateReader& state) override;

 private:
  std::vector<std::string> subnetworks_;
  bool keep_contacts_;
  std::string export_format_;
  bool betweenness_;
  graphs::ForceChainParameters chains_;
  ContactArchiveWriter archive_;
  std::int64_t observed_ = 0;
  std::map<std::string, SeriesStatistics> statistics_;
};

}  // namespace thicket::observers
