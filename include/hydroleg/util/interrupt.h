// SIGINT and SIGTERM as a request to stop, not a death: the handler only records the signal, and
// a run polls it at every control tick, so it ends on a complete CSV row with its summary written
// (`"interrupted": true`) and the process exits 128 + the signal (130, 143).
#pragma once

namespace hydroleg {

/// Installs the recording handler for SIGINT and SIGTERM (idempotent).
void installInterruptHandlers();

/// The signal received since the start (or the last clearInterrupt), 0 if none.
int interruptSignal();

/// For tests: as if `signal` had arrived, and back to none.
void requestInterrupt(int signal);
void clearInterrupt();

}  // namespace hydroleg
