#include "thicket/app/progress_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>

namespace thicket::app {
namespace {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const auto s = static_cast<long long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%02lld:%02lld", s / 60, s % 60);
  }
  return buffer;
}

class TimedProgress : public ProgressReporter {
 public:
  TimedProgress(std::ostream& stream, double end_strain, std::size_t particles)
      : stream_(stream), end_strain_(end_strain), particles_(particles), start_(std::chrono::steady_clock::now()) {}

 protected:
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  [[nodiscard]] std::string describe(const Clock& clock, double fraction) const {
    const double seconds = elapsed();
    const double rate = seconds > 0 ? static_cast<double>(clock.step) * static_cast<double>(particles_) / seconds : 0.0;
    const double eta = fraction > 0 ? seconds * (1.0 - fraction) / fraction : std::numeric_limits<double>::quiet_NaN();
    std::ostringstream text;
    text << std::fixed << std::setprecision(3) << "strain " << clock.strain;
    if (end_strain_ > 0) text << "/" << end_strain_;
    text << "  step " << clock.step << std::scientific << std::setprecision(2) << "  " << rate
         << " particle-steps/s  elapsed " << format_duration(seconds) << "  ETA " << format_duration(eta);
    return text.str();
  }

  std::ostream& stream_;
  double end_strain_;
  std::size_t particles_;
  std::chrono::steady_clock::time_point start_;
};

class ProgressBar final : public TimedProgress {
 public:
  using TimedProgress::TimedProgress;
  void update(const Clock& clock, double fraction) override {
    const double now = elapsed();
    if (now - last_draw_ < 0.2 && fraction < 1.0) return;
    last_draw_ = now;
    last_fraction_ = fraction;
    constexpr int width = 30;
    const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
    stream_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << std::setw(3)
            << static_cast<int>(fraction * 100) << "%  " << describe(clock, fraction) << "\x1b[K" << std::flush;
  }
  void finish(const Clock& clock) override {
    if (last_fraction_ < 1.0) update(clock, 1.0);
    stream_ << "\n";
  }

 private:
  double last_draw_ = -1.0;
  double last_fraction_ = 0.0;
};

class ProgressLines final : public TimedProgress {
 public:
  using TimedProgress::TimedProgress;
  void update(const Clock& clock, double fraction) override {
    if (fraction + 1e-12 < next_) return;
    while (next_ <= fraction + 1e-12) next_ += 0.1;
    stream_ << "thicket: " << static_cast<int>(std::lround(fraction * 100)) << "%  " << describe(clock, fraction)
            << "\n" << std::flush;
  }
  void finish(const Clock&) override {}

 private:
  double next_ = 0.1;
};

class NoProgress final : public ProgressReporter {
 public:
  void update(const Clock&, double) override {}
  void finish(const Clock&) override {}
};

}  // namespace

std::unique_ptr<ProgressReporter> make_progress(ProgressStyle style, std::ostream& stream, double end_strain,
                                                std::size_t particles) {
  switch (style) {
    case ProgressStyle::bar: return std::make_unique<ProgressBar>(stream, end_strain, particles);
    case ProgressStyle::lines: return std::make_unique<ProgressLines>(stream, end_strain, particles);
    case ProgressStyle::none: break;
  }
  return std::make_unique<NoProgress>();
}

}  // namespace thicket::app
