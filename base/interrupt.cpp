#include "base/interrupt.h"

#include <atomic>
#include <csignal>

namespace hds {
namespace {

std::atomic<int> gSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

extern "C" void RecordSignal(int signal) { gSignal.store(signal, std::memory_order_relaxed); }

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = RecordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a read or write in progress goes on; the loops notice
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int InterruptSignal() { return gSignal.load(std::memory_order_relaxed); }

void ThrowIfInterrupted() {
  if (const int signal = InterruptSignal()) throw Interrupted{signal};
}

}  // namespace hds
