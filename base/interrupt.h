#pragma once
// SIGINT and SIGTERM. The handlers (installed first thing in main) only record the signal; the
// long loops (parsing, composition, mesh sync, texture reads, frames) poll it and stop by
// throwing Interrupted, which the tool catches at the top (exit 130, one message). Nothing is
// written on the way out: outputs only ever appear whole (base/temporary_file.h).

namespace hds {

// Not a std::exception, so no `catch (const std::exception&)` on the way up can turn it into
// an ordinary error.
struct Interrupted {
  int signal;
};

void InstallInterruptHandlers();
// The signal received (SIGINT, SIGTERM), or 0.
int InterruptSignal();
// Throws Interrupted once a signal has come in; cheap enough for inner loops.
void ThrowIfInterrupted();
// For callbacks that must return rather than throw (OpenImageIO's progress callback).
inline bool InterruptRequested() { return InterruptSignal() != 0; }

}  // namespace hds
