#include "thicket/observers/force_distribution_observer.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "thicket/observers/undefined_value.hpp"

namespace thicket::observers {
namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
const std::array<std::string, 3> state_names{"frictionless", "sticking", "sliding"};

std::size_t state_index(ContactState state) { return static_cast<std::size_t>(state); }

// One binning for every histogram of the observer: linear on [0, theta_max), or logarithmic on
// [theta_min, theta_max). Validates the combinations the schema cannot see alone.
Histogram make_histogram(const Settings& params) {
  const auto bins = static_cast<std::size_t>(params.integer("bins"));
  const double theta_max = params.real("theta_max");
  if (!params.boolean("log_bins")) {
    if (params.given("theta_min")) {
      params.fail("theta_min", "no theta_min with linear bins (they start at 0; set log_bins: true)",
                  std::to_string(params.real("theta_min")));
    }
    return Histogram::linear(0.0, theta_max, bins);
  }
  const double theta_min = params.real("theta_min");
  if (!(theta_min < theta_max)) {
    params.fail("theta_min", "theta_min < theta_max = " + std::to_string(theta_max), std::to_string(theta_min));
  }
  return Histogram::logarithmic(theta_min, theta_max, bins);
}

double outside_fraction(const Histogram& histogram) {
  return (histogram.underflow() + histogram.overflow()) / histogram.total();
}

std::vector<double> not_a_number_row(const Histogram& histogram) {
  return std::vector<double>(histogram.counts().size(), not_a_number);
}

// The k-th raw moment of theta carried by a density on the given edges, by the midpoint rule
// (the arithmetic bin centre, for log bins too). Out-of-range contacts are not in it.
double histogram_moment(const std::vector<double>& edges, const std::vector<double>& density, int k) {
  double moment = 0.0;
  for (std::size_t b = 0; b < density.size(); ++b) {
    const double centre = 0.5 * (edges[b] + edges[b + 1]);
    moment += std::pow(centre, k) * density[b] * (edges[b + 1] - edges[b]);
  }
  return moment;
}

void write_density_statistics(Sink& sink, const std::string& mean_name, const std::string& std_name,
                              const DensityEnsemble& ensemble) {
  const std::vector<double>& mean = ensemble.mean();
  const std::vector<double> deviation = ensemble.standard_deviation();
  sink.write(mean_name, mean, {mean.size()});
  sink.write(std_name, deviation, {deviation.size()});
}

}  // namespace

ComponentInfo ForceDistributionObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "force_distribution",
      "Contact force distributions: P(theta), theta = F_n/<F_n> per snapshot, averaged over snapshots "
      "with the standard deviation as error bar; P(|F_t|/<|F_t|>); P(theta) by contact state.");
  schema->add(declare("normal_force", ParameterType::choice,
                      "F_n in theta: total = contact + lubrication normal force (the paper), "
                      "contact = the contact force F^C_n alone")
                  .one_of({"total", "contact"})
                  .defaults_to("total"));
  schema->add(declare("bins", ParameterType::integer, "number of histogram bins").defaults_to("40").at_least(1.0));
  schema->add(declare("theta_max", ParameterType::real, "upper edge of the last bin; larger theta count as overflow")
                  .defaults_to("6")
                  .greater_than(0.0));
  schema->add(declare("log_bins", ParameterType::boolean,
                      "logarithmic bins on [theta_min, theta_max) instead of linear bins on [0, theta_max)")
                  .defaults_to("false"));
  schema->add(declare("theta_min", ParameterType::real,
                      "lower edge of the first bin with log_bins: true (smaller theta, and theta <= 0, "
                      "count as underflow); not allowed with linear bins")
                  .defaults_to("0.01")
                  .greater_than(0.0));
  schema->add(declare("pairs", ParameterType::choice,
                      "which pairs: contacts = the touching pairs (h < 0); within_gap_min = those and the "
                      "pairs closer than the lubrication's h_min (0 <= h < h_min, only their lubrication force)")
                  .one_of({"contacts", "within_gap_min"})
                  .defaults_to("contacts"));
  schema->add(declare("run_normalised", ParameterType::boolean,
                      "also P(theta) with theta = F_n / <F_n> over every contact of every observed snapshot "
                      "(pdf_run_mean, pdf_run_std), not per snapshot; keeps every observed normal force in "
                      "memory until the end of the run")
                  .defaults_to("false"));
  return {"force_distribution", schema->doc(), schema};
}

ForceDistributionObserver::ForceDistributionObserver(const Settings& params)
    : contact_force_only_(params.text("normal_force") == "contact"),
      run_normalised_(params.boolean("run_normalised")),
      with_near_contacts_(params.text("pairs") == "within_gap_min"),
      normal_(make_histogram(params)),
      tangential_(normal_),
      by_state_{normal_, normal_, normal_} {}

void ForceDistributionObserver::begin_run(const RunInfo& run, Sink& sink) {
  // Tangential forces need friction; without it every |F_t| is 0 and P(|F_t|/<|F_t|>) does not
  // exist, so a frictionless scene writes no tangential datasets at all.
  tangential_enabled_ = run.model.friction && run.model.friction->frictional();
  sink.set_attribute("normal_force", std::string_view(contact_force_only_ ? "contact" : "total"));
  sink.set_attribute("pairs", std::string_view(with_near_contacts_ ? "within_gap_min" : "contacts"));
  sink.set_attribute("std_ddof", std::int64_t{1});
  sink.write_text("pdf_description",
                  "pdf[k, b]: density of theta = F_n/<F_n> in bin [bin_edges[b], bin_edges[b+1]) at snapshot k; "
                  "sums to 1 - outside_fraction[k] when multiplied by the bin widths");
}

double ForceDistributionObserver::normal_force(const ContactRecord& contact) const {
  return contact_force_only_ ? contact.normal_contact : contact.normal_total();
}

void ForceDistributionObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  std::span<const ContactRecord> contacts = snapshot.contacts();
  if (with_near_contacts_) {
    const std::span<const ContactRecord> near = snapshot.near_contacts();
    pairs_.assign(contacts.begin(), contacts.end());
    pairs_.insert(pairs_.end(), near.begin(), near.end());
    contacts = pairs_;
  }
  const auto count = static_cast<double>(contacts.size());
  statistics_.record(sink, "contacts", count);

  // Means over no contacts are undefined: NaN in the series (left out of the steady means),
  // NaN rows in the per-snapshot densities, and the snapshot is not averaged.
  double normal_sum = 0.0;
  double tangential_sum = 0.0;
  std::array<double, state_count> in_state{};
  for (const ContactRecord& c : contacts) {
    normal_sum += normal_force(c);
    tangential_sum += c.tangential.norm();
    in_state[state_index(c.state)] += 1.0;
  }
  const double mean_normal = contacts.empty() ? not_a_number : normal_sum / count;
  if (run_normalised_ && !contacts.empty()) {
    snapshot_starts_.push_back(observed_forces_.size());
    for (const ContactRecord& c : contacts) observed_forces_.push_back(normal_force(c));
  }
  const double mean_tangential = contacts.empty() ? not_a_number : tangential_sum / count;
  record_if_defined(statistics_, sink, "mean_normal_force", mean_normal);
  record_if_defined(statistics_, sink, "mean_tangential_force", mean_tangential);
  for (std::size_t s = 0; s < state_count; ++s) {
    record_if_defined(statistics_, sink, "fraction_" + state_names[s],
                      contacts.empty() ? not_a_number : in_state[s] / count);
  }

  // theta = F_n/<F_n> needs a positive mean (the total force could in principle average to
  // an attraction); otherwise the snapshot has no P(theta).
  if (mean_normal > 0.0) {
    observe_normal(contacts, mean_normal, sink);
  } else {
    mark_normal_undefined(sink);
  }
  if (tangential_enabled_) observe_tangential(contacts, mean_tangential, sink);
}

void ForceDistributionObserver::observe_normal(std::span<const ContactRecord> contacts, double mean_force,
                                               Sink& sink) {
  normal_.clear();
  for (Histogram& h : by_state_) h.clear();
  double theta_squared_sum = 0.0;
  for (const ContactRecord& c : contacts) {
    const double theta = normal_force(c) / mean_force;
    theta_squared_sum += theta * theta;
    normal_.add(theta);
    by_state_[state_index(c.state)].add(theta);
  }
  statistics_.record(sink, "theta_second_moment", theta_squared_sum / static_cast<double>(contacts.size()));
  statistics_.record(sink, "outside_fraction", outside_fraction(normal_));
  statistics_.record(sink, "underflow_fraction", normal_.underflow() / normal_.total());

  const std::vector<double> density = normal_.density();
  sink.append_row("pdf", density);
  normal_densities_.add(density);
  // A state's density is over that state's contacts only; theta keeps the normalisation by
  // the mean over all contacts, so the states' densities weighted by fraction_<state> add up
  // to pdf. A state absent from this snapshot has no density here and is not averaged.
  for (std::size_t s = 0; s < state_count; ++s) {
    if (by_state_[s].total() > 0.0) state_densities_[s].add(by_state_[s].density());
  }
}

void ForceDistributionObserver::mark_normal_undefined(Sink& sink) {
  for (const char* name : {"theta_second_moment", "outside_fraction", "underflow_fraction"}) {
    record_if_defined(statistics_, sink, name, not_a_number);
  }
  sink.append_row("pdf", not_a_number_row(normal_));
}

void ForceDistributionObserver::observe_tangential(std::span<const ContactRecord> contacts, double mean_force,
                                                   Sink& sink) {
  // <|F_t|> = 0: no contact of this snapshot has friction (e.g. all below the critical load).
  if (!(mean_force > 0.0)) {
    record_if_defined(statistics_, sink, "tangential_outside_fraction", not_a_number);
    sink.append_row("tangential_pdf", not_a_number_row(tangential_));
    return;
  }
  tangential_.clear();
  for (const ContactRecord& c : contacts) tangential_.add(c.tangential.norm() / mean_force);
  statistics_.record(sink, "tangential_outside_fraction", outside_fraction(tangential_));
  const std::vector<double> density = tangential_.density();
  sink.append_row("tangential_pdf", density);
  tangential_densities_.add(density);
}

void ForceDistributionObserver::write_run_normalised(Sink& sink, Summary& summary, const std::string& prefix) {
  sink.set_attribute("run_snapshots", static_cast<std::int64_t>(snapshot_starts_.size()));
  if (observed_forces_.empty()) return;
  double sum = 0.0;
  for (const double force : observed_forces_) sum += force;
  const double mean = sum / static_cast<double>(observed_forces_.size());
  sink.set_attribute("mean_normal_force_run", mean);
  if (!(mean > 0.0)) return;
  // Each snapshot's density of theta = F_n/<F_n>_run, averaged over the snapshots with equal
  // weights (as pdf_mean is), and the second moment over every contact pooled.
  DensityEnsemble densities;
  Histogram histogram = normal_;
  double theta_squared_sum = 0.0;
  for (std::size_t k = 0; k < snapshot_starts_.size(); ++k) {
    const std::size_t end = k + 1 < snapshot_starts_.size() ? snapshot_starts_[k + 1] : observed_forces_.size();
    histogram.clear();
    for (std::size_t c = snapshot_starts_[k]; c < end; ++c) {
      const double theta = observed_forces_[c] / mean;
      theta_squared_sum += theta * theta;
      histogram.add(theta);
    }
    densities.add(histogram.density());
  }
  write_density_statistics(sink, "pdf_run_mean", "pdf_run_std", densities);
  const double second_moment = theta_squared_sum / static_cast<double>(observed_forces_.size());
  sink.set_attribute("theta_second_moment_run", second_moment);
  summary.set(prefix + ".theta_second_moment_run", second_moment);
}

void ForceDistributionObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  statistics_.write(sink, summary, prefix);
  if (run_normalised_) write_run_normalised(sink, summary, prefix);
  const std::vector<double>& edges = normal_.edges();
  sink.write("bin_edges", edges, {edges.size()});
  sink.set_attribute("snapshots", normal_densities_.count());
  if (normal_densities_.count() > 0) {
    write_density_statistics(sink, "pdf_mean", "pdf_std", normal_densities_);
    const std::vector<double>& mean = normal_densities_.mean();
    sink.set_attribute("pdf_mean_integral", histogram_moment(edges, mean, 0));
    sink.set_attribute("theta_mean_from_histogram", histogram_moment(edges, mean, 1));
    sink.set_attribute("theta_second_moment_from_histogram", histogram_moment(edges, mean, 2));
  }
  for (std::size_t s = 0; s < state_count; ++s) {
    sink.set_attribute("snapshots_" + state_names[s], state_densities_[s].count());
    if (state_densities_[s].count() > 0) {
      write_density_statistics(sink, "pdf_mean_" + state_names[s], "pdf_std_" + state_names[s],
                               state_densities_[s]);
    }
  }
  if (tangential_enabled_) {
    sink.set_attribute("tangential_snapshots", tangential_densities_.count());
    if (tangential_densities_.count() > 0) {
      const std::vector<double>& tangential_edges = tangential_.edges();
      sink.write("tangential_bin_edges", tangential_edges, {tangential_edges.size()});
      write_density_statistics(sink, "tangential_pdf_mean", "tangential_pdf_std", tangential_densities_);
    }
  }
}

void ForceDistributionObserver::write_checkpoint(Sink& state) const {
  state.write("observed_forces", std::span<const double>(observed_forces_), {observed_forces_.size()});
  const std::vector<std::int64_t> starts(snapshot_starts_.begin(), snapshot_starts_.end());
  state.write("snapshot_starts", std::span<const std::int64_t>(starts), {starts.size()});
  normal_densities_.write_checkpoint(state.group("normal_densities"));
  tangential_densities_.write_checkpoint(state.group("tangential_densities"));
  for (std::size_t s = 0; s < state_count; ++s) {
    state_densities_[s].write_checkpoint(state.group("state_densities_" + std::to_string(s)));
  }
  statistics_.write_checkpoint(state.group("statistics"));
}

void ForceDistributionObserver::read_checkpoint(const StateReader& state) {
  observed_forces_ = state.reals("observed_forces");
  snapshot_starts_.clear();
  for (const std::int64_t start : state.integers("snapshot_starts")) snapshot_starts_.push_back(static_cast<std::size_t>(start));
  normal_densities_.read_checkpoint(state.group("normal_densities"));
  tangential_densities_.read_checkpoint(state.group("tangential_densities"));
  for (std::size_t s = 0; s < state_count; ++s) {
    state_densities_[s].read_checkpoint(state.group("state_densities_" + std::to_string(s)));
  }
  statistics_.read_checkpoint(state.group("statistics"));
}

}  // namespace thicket::observers
