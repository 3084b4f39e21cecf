#include "hydroleg/util/interrupt.h"

#include <csignal>

namespace hydroleg {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void recordSignal(int sig) { g_signal = sig; }
}  // namespace

void installInterruptHandlers() {
    struct sigaction sa {};
    sa.sa_handler = recordSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a blocked write returns, the run then stops at its tick
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

int interruptSignal() { return g_signal; }
void requestInterrupt(int signal) { g_signal = signal; }
void clearInterrupt() { g_signal = 0; }

}  // namespace hydroleg
