#include "thicket/physics/stiffness_rule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace thicket::physics {
namespace {

// An emergency close needs this many steps in the window: right after a change the overlaps
// are still those of the old k_n (they relax within a contact time, tens of steps), and an
// immediate second close would stiffen again on the same overlaps.
constexpr std::int64_t steps_before_emergency = 100;
// Below this response exponent the overlaps do not follow k_n: hard spheres give 1, collisions
// 1/2. Over a factor 100 in k_n, a flow whose stress grew 3x meanwhile still shows 0.76 for hard
// spheres (1 - ln 3/ln 100), and 0.26 for collisions.
constexpr double jammed_exponent = 0.2;
constexpr double smallest_measured_rise = 100.0;
// Within this factor of the target the windows' loads are averaged (the noise of one window
// near jamming is about a factor 2; beyond 3 the window is taken as the start of a new level).
constexpr double settling_band = 3.0;

}  // namespace

std::string to_string(OverlapStatistic statistic) { return statistic == OverlapStatistic::mean ? "mean" : "max"; }

StiffnessRule::StiffnessRule(StiffnessRuleSettings settings, double smallest_diameter)
    : settings_(settings), smallest_diameter_(smallest_diameter), stiffness_(settings.initial_stiffness) {
  const auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  if (!positive(settings_.target_overlap) || !positive(settings_.initial_stiffness) ||
      !positive(settings_.window_strain) || !positive(smallest_diameter_) || !(settings_.until_strain >= 0.0) ||
      !(settings_.tolerance >= 0.0) || !(settings_.max_factor > 1.0) || !positive(settings_.emergency_overlap)) {
    throw std::invalid_argument("StiffnessRule: target, initial k_n, window, d_s and emergency bound must be "
                                "positive, until and tolerance >= 0, max_factor > 1");
  }
  if (!(settings_.smallest_stiffness > 0.0) || !(settings_.smallest_stiffness <= settings_.largest_stiffness) ||
      settings_.initial_stiffness < settings_.smallest_stiffness ||
      settings_.initial_stiffness > settings_.largest_stiffness) {
    throw std::invalid_argument("StiffnessRule: 0 < smallest <= initial <= largest stiffness");
  }
}

std::optional<double> StiffnessRule::update(const OverlapSample& sample, const Clock& clock, double step_strain) {
  if (settled_) return std::nullopt;
  ++window_steps_;
  if (sample.contacts > 0) {
    const double overlap = settings_.statistic == OverlapStatistic::mean
                               ? sample.overlap_sum / static_cast<double>(sample.contacts)
                               : sample.largest_overlap;
    statistic_sum_ += overlap / smallest_diameter_;
    ++steps_in_window_;
  }
  // The last window closes on the step before `until`: its change then applies from the first
  // step at or after `until` (1e-9 of a step's strain of slack for the round-off of the clock).
  const bool last = clock.strain + step_strain * (1.0 + 1e-9) >= settings_.until_strain;
  const bool full = clock.strain - window_start_strain_ >= settings_.window_strain;
  const bool emergency = window_steps_ >= steps_before_emergency &&
                         sample.largest_overlap / smallest_diameter_ > settings_.emergency_overlap;
  if (!(last || full || emergency)) return std::nullopt;

  const double covered = clock.strain - window_start_strain_;
  const std::int64_t measured_steps = steps_in_window_;
  const double sum = statistic_sum_;
  window_start_strain_ = clock.strain;
  statistic_sum_ = 0.0;
  steps_in_window_ = 0;
  window_steps_ = 0;
  ++windows_;
  if (last) settled_ = true;
  // A window without any contact says nothing about k_n.
  if (measured_steps == 0) return std::nullopt;
  const double measured = sum / static_cast<double>(measured_steps);
  last_measured_ = measured;
  // The reference is the second window with contacts: the first holds the start (from rest,
  // or a packing's overlaps), whose overlaps say little about the flow's.
  ++measured_windows_;
  if (measured_windows_ == 2) {
    reference_measured_ = measured;
    reference_stiffness_ = stiffness_;
  } else if (reference_measured_ && stiffness_ >= smallest_measured_rise * reference_stiffness_) {
    response_exponent_ = std::log(*reference_measured_ / measured) / std::log(stiffness_ / reference_stiffness_);
    if (*response_exponent_ < jammed_exponent) jammed_ = true;
  }
  // For hard spheres measured x k_n is the same whatever k_n (the load the overlaps carry), so
  // once the overlaps are near the target the windows' loads are averaged, and k_n follows the
  // mean load rather than the last window alone: near jamming the stress of one window of
  // strain 0.1 is off by a factor 2 or more from the next. Far from the target (the start,
  // a k_n far off) the last window decides, and the average starts again.
  const double ratio = measured / settings_.target_overlap;
  if (ratio > settling_band || ratio < 1.0 / settling_band) loads_.clear();
  loads_.push_back({measured * stiffness_, stiffness_});
  // Only loads measured at about this k_n (within 2x): where the scaling is not exactly hard
  // spheres' (collisions, soft states), a load depends on k_n too.
  double load_sum = 0.0;
  std::size_t counted = 0;
  for (const auto& [window_load, window_stiffness] : loads_) {
    if (window_stiffness > 2.0 * stiffness_ || 2.0 * window_stiffness < stiffness_) continue;
    load_sum += window_load;
    ++counted;
  }
  const double wanted_ratio = (load_sum / static_cast<double>(counted)) / (stiffness_ * settings_.target_overlap);
  // A jammed state's overlaps do not fall with k_n: raising it further would only shrink the
  // step without bound.
  if (jammed_ && wanted_ratio > 1.0) return std::nullopt;
  if (std::abs(wanted_ratio - 1.0) <= settings_.tolerance) return std::nullopt;
  const double factor = std::clamp(wanted_ratio, 1.0 / settings_.max_factor, settings_.max_factor);
  const double wanted = stiffness_ * factor;
  const double next = std::clamp(wanted, settings_.smallest_stiffness, settings_.largest_stiffness);
  bounded_ = next != wanted;
  bounded_wanted_ = wanted;
  if (next == stiffness_) return std::nullopt;
  changes_.push_back(StiffnessChange{clock, stiffness_, next, measured, covered});
  stiffness_ = next;
  return next;
}

std::optional<std::string> StiffnessRule::off_target_at_end() const {
  if (!settled_ || !last_measured_) return std::nullopt;
  const double ratio = *last_measured_ / settings_.target_overlap;
  if (std::abs(ratio - 1.0) <= settings_.tolerance) return std::nullopt;
  std::ostringstream out;
  if (bounded_) {
    out << "k_n is at its bound " << stiffness_ << " and the last window's " << to_string(settings_.statistic)
        << " overlap is " << ratio << " x the target " << settings_.target_overlap
        << " d_s (the windows' mean load asked for k_n " << bounded_wanted_ << "): "
        << (bounded_wanted_ > stiffness_ ? "raise forces.contact.auto_stiffness.largest, or lower volume_fraction"
                                         : "lower forces.contact.auto_stiffness.smallest");
  } else if (jammed_) {
    out << "the state is jammed (overlap ~ k_n^-" << response_exponent_.value_or(0.0)
        << "; hard spheres give k_n^-1) and the last window's " << to_string(settings_.statistic) << " overlap is "
        << ratio << " x the target " << settings_.target_overlap << " d_s at k_n " << stiffness_
        << ": lower volume_fraction (this one has no hard-sphere flow)";
  } else {
    return std::nullopt;
  }
  return out.str();
}

std::string StiffnessRule::explanation() const {
  std::ostringstream out;
  out << "auto: k_n " << stiffness_ << " holds the " << to_string(settings_.statistic) << " overlap at "
      << settings_.target_overlap << " d_s (within " << settings_.tolerance * 100.0 << "%), set from "
      << settings_.initial_stiffness << " in " << changes_.size() << " changes over " << windows_
      << " windows of strain " << settings_.window_strain;
  if (std::isfinite(settings_.until_strain)) out << " until strain " << settings_.until_strain;
  if (last_measured_) {
    const double ratio = *last_measured_ / settings_.target_overlap;
    out << "; the last window measured " << *last_measured_ << " d_s";
    if (std::abs(ratio - 1.0) > settings_.tolerance) {
      out << " (" << ratio << " x the target";
      // The decision follows the mean load of the windows near the target, which may ask for
      // more (or less) than this last window alone: say what it asked for.
      if (bounded_) {
        out << ", k_n at its bound; the windows' mean load asked for k_n " << bounded_wanted_
            << ": widen forces.contact.auto_stiffness.smallest/largest";
      }
      out << (bounded_ ? ")" : "; k_n was rescaled from it for the rest of the run)");
    }
  } else {
    out << "; no window had a contact, so k_n stayed at its initial value";
  }
  if (jammed_) {
    out << "; JAMMED: the overlaps did not fall as k_n rose (overlap ~ k_n^-" << *response_exponent_
        << ", hard spheres give k_n^-1), so this volume fraction has no hard-sphere flow at this friction, and "
           "k_n was not raised further";
  } else if (response_exponent_) {
    out << "; overlap ~ k_n^-" << *response_exponent_ << " since the first window (hard spheres: k_n^-1)";
  }
  if (!std::isfinite(settings_.until_strain)) {
    out << "; adapting for the whole run (no observer averages)";
  } else if (!settled_) {
    out << "; still adjusting (the run ended before strain " << settings_.until_strain << ")";
  }
  return out.str();
}

void write_stiffness_history(Sink& group, const StiffnessRule& rule) {
  const StiffnessRuleSettings& settings = rule.settings();
  group.set_attribute("stiffness", rule.stiffness());
  group.set_attribute("rule", std::string_view("auto"));
  group.set_attribute("statistic", std::string_view(to_string(settings.statistic)));
  group.set_attribute("target_overlap", settings.target_overlap);
  group.set_attribute("initial_stiffness", settings.initial_stiffness);
  group.set_attribute("until_strain", settings.until_strain);
  group.set_attribute("window_strain", settings.window_strain);
  group.set_attribute("tolerance", settings.tolerance);
  group.set_attribute("settled", static_cast<std::int64_t>(rule.settled() ? 1 : 0));
  group.set_attribute("jammed", static_cast<std::int64_t>(rule.jammed() ? 1 : 0));
  if (rule.response_exponent()) group.set_attribute("response_exponent", *rule.response_exponent());
  group.set_attribute("windows", rule.windows());
  if (rule.last_measured()) group.set_attribute("last_measured", *rule.last_measured());
  group.set_attribute("explanation", std::string_view(rule.explanation()));
  const auto& changes = rule.changes();
  const std::size_t n = changes.size();
  group.set_attribute("count", static_cast<std::int64_t>(n));
  if (n == 0) return;
  std::vector<std::int64_t> steps(n);
  std::vector<double> time(n), strain(n), from(n), to(n), measured(n), covered(n);
  for (std::size_t c = 0; c < n; ++c) {
    steps[c] = changes[c].clock.step;
    time[c] = changes[c].clock.time;
    strain[c] = changes[c].clock.strain;
    from[c] = changes[c].from;
    to[c] = changes[c].to;
    measured[c] = changes[c].measured;
    covered[c] = changes[c].window_strain;
  }
  group.write("step", std::span<const std::int64_t>(steps), {n});
  group.write("time", std::span<const double>(time), {n});
  group.write("strain", std::span<const double>(strain), {n});
  group.write("from", std::span<const double>(from), {n});
  group.write("to", std::span<const double>(to), {n});
  group.write("measured", std::span<const double>(measured), {n});
  group.write("window_strain", std::span<const double>(covered), {n});
}


namespace {
// An optional number as {present, value}.
std::vector<double> optional_pair(const std::optional<double>& value) { return {value ? 1.0 : 0.0, value.value_or(0.0)}; }
std::optional<double> read_optional(const StateReader& state, const std::string& name) {
  const std::vector<double> pair = state.reals(name);
  if (pair.size() != 2) throw std::runtime_error(state.path() + "/" + name + ": not {present, value}");
  return pair[0] != 0.0 ? std::optional<double>(pair[1]) : std::nullopt;
}
void write_reals(Sink& state, std::string_view name, const std::vector<double>& values) {
  state.write(name, std::span<const double>(values), {values.size()});
}
}  // namespace

void StiffnessRule::write_checkpoint(Sink& state) const {
  write_reals(state, "reals", {stiffness_, window_start_strain_, statistic_sum_, bounded_wanted_, reference_stiffness_});
  const std::vector<std::int64_t> integers{steps_in_window_, window_steps_, windows_, measured_windows_,
                                           settled_ ? 1 : 0, bounded_ ? 1 : 0, jammed_ ? 1 : 0};
  state.write("integers", std::span<const std::int64_t>(integers), {integers.size()});
  write_reals(state, "last_measured", optional_pair(last_measured_));
  write_reals(state, "response_exponent", optional_pair(response_exponent_));
  write_reals(state, "reference_measured", optional_pair(reference_measured_));
  std::vector<double> loads;
  for (const WindowLoad& load : loads_) loads.insert(loads.end(), {load.load, load.stiffness});
  state.write("loads", std::span<const double>(loads), {loads_.size(), 2});
  std::vector<double> changes;
  for (const StiffnessChange& change : changes_) {
    changes.insert(changes.end(), {static_cast<double>(change.clock.step), change.clock.time, change.clock.strain,
                                   change.from, change.to, change.measured, change.window_strain});
  }
  state.write("changes", std::span<const double>(changes), {changes_.size(), 7});
}

void StiffnessRule::read_checkpoint(const StateReader& state) {
  const std::vector<double> reals = state.reals("reals");
  const std::vector<std::int64_t> integers = state.integers("integers");
  const std::vector<double> loads = state.reals("loads");
  const std::vector<double> changes = state.reals("changes");
  if (reals.size() != 5 || integers.size() != 7 || loads.size() % 2 != 0 || changes.size() % 7 != 0) {
    throw std::runtime_error(state.path() + ": not the stiffness rule's checkpoint layout");
  }
  stiffness_ = reals[0];
  window_start_strain_ = reals[1];
  statistic_sum_ = reals[2];
  bounded_wanted_ = reals[3];
  reference_stiffness_ = reals[4];
  steps_in_window_ = integers[0];
  window_steps_ = integers[1];
  windows_ = integers[2];
  measured_windows_ = integers[3];
  settled_ = integers[4] != 0;
  bounded_ = integers[5] != 0;
  jammed_ = integers[6] != 0;
  last_measured_ = read_optional(state, "last_measured");
  response_exponent_ = read_optional(state, "response_exponent");
  reference_measured_ = read_optional(state, "reference_measured");
  loads_.clear();
  for (std::size_t r = 0; r < loads.size(); r += 2) loads_.push_back({loads[r], loads[r + 1]});
  changes_.clear();
  for (std::size_t r = 0; r < changes.size(); r += 7) {
    changes_.push_back({.clock = {.step = static_cast<std::int64_t>(changes[r]), .time = changes[r + 1],
                                  .strain = changes[r + 2]},
                        .from = changes[r + 3],
                        .to = changes[r + 4],
                        .measured = changes[r + 5],
                        .window_strain = changes[r + 6]});
  }
}

}  // namespace thicket::physics
