#pragma once
// A process-wide request that running simulations stop at their next step, cleanly: what
// they wrote stays valid and their result says they were interrupted. A signal handler may
// make it (SIGINT, SIGTERM in the command line): the flag is a lock-free atomic.
namespace odyn {

/// Asks every running integration to stop; async-signal-safe.
void requestStop(int signalNumber = 0) noexcept;
/// Whether a stop was asked for since the last clearStopRequest().
bool stopRequested() noexcept;
/// The signal given to requestStop() (0 if none or not from a signal).
int stopSignal() noexcept;
void clearStopRequest() noexcept;

}  // namespace odyn
