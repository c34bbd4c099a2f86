#include "thicket/app/stop_signals.hpp"

#include <sys/prctl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace thicket::app {
namespace {

constexpr std::array<int, 3> stop_signals{SIGINT, SIGTERM, SIGHUP};

// The one piece of process-wide state: a signal handler has no other way to reach the run. It
// is set and cleared only by StopOnSignals, and a handler reads it through a lock-free atomic.
std::atomic<StopRequest*> signal_target{nullptr};
std::array<struct sigaction, stop_signals.size()> previous_actions{};

extern "C" void request_stop(int signal_number) {
  StopRequest* request = signal_target.load();
  if (request == nullptr) return;
  if (request->requested()) {
    // A second signal: the user insists. Die of it, as without the handler.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  request->request(signal_number);
}

}  // namespace

StopOnSignals::StopOnSignals(StopRequest& request) {
  StopRequest* expected = nullptr;
  if (!signal_target.compare_exchange_strong(expected, &request)) {
    throw std::logic_error("StopOnSignals: another scope already handles the stop signals");
  }
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a sweep's waitpid returns at the signal
  for (std::size_t k = 0; k < stop_signals.size(); ++k) sigaction(stop_signals[k], &action, &previous_actions[k]);
}

StopOnSignals::~StopOnSignals() {
  for (std::size_t k = 0; k < stop_signals.size(); ++k) sigaction(stop_signals[k], &previous_actions[k], nullptr);
  signal_target.store(nullptr);
}

void stop_with_parent(StopRequest& request) {
  const char* parent = std::getenv(stop_with_parent_variable);
  if (parent == nullptr) return;
  const long parent_pid = std::strtol(parent, nullptr, 10);
  if (parent_pid <= 1) return;
  (void)prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The parent may have died before the prctl: then no signal comes, and the run stops itself.
  if (static_cast<long>(getppid()) != parent_pid) request.request(SIGTERM);
}

}  // namespace thicket::app
