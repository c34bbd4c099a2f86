#pragma once
#include <atomic>

namespace thicket {

// A request to stop a run at the next chunk boundary (docs/output-format.md, "Stopping"). It is
// set from a signal handler, where the only state that may be touched is a lock-free atomic, and
// read by the scheduler between chunks.
class StopRequest {
 public:
  void request(int signal_number) noexcept { signal_.store(signal_number, std::memory_order_relaxed); }
  // The signal that asked for the stop; 0 while none has.
  [[nodiscard]] int signal_number() const noexcept { return signal_.load(std::memory_order_relaxed); }
  [[nodiscard]] bool requested() const noexcept { return signal_number() != 0; }

 private:
  static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch a lock-free atomic");
  std::atomic<int> signal_{0};
};

}  // namespace thicket
