#include "odyn/core/StopRequest.h"

#include <atomic>

namespace odyn {

namespace {
std::atomic<bool> requested{false};
std::atomic<int> signalNumber{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");
}  // namespace

void requestStop(int sig) noexcept {
  signalNumber.store(sig, std::memory_order_relaxed);
  requested.store(true, std::memory_order_release);
}
bool stopRequested() noexcept { return requested.load(std::memory_order_acquire); }
int stopSignal() noexcept { return signalNumber.load(std::memory_order_relaxed); }
void clearStopRequest() noexcept {
  requested.store(false, std::memory_order_release);
  signalNumber.store(0, std::memory_order_relaxed);
}

}  // namespace odyn
