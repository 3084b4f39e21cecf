// Worker threads hand every exception back to the caller; interrupts are recorded, not fatal.
#include "hydroleg/util/interrupt.h"
#include "hydroleg/util/parallel.h"

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <csignal>
#include <stdexcept>

using namespace hydroleg;

TEST_CASE("parallelFor rethrows a worker's exception to the caller and stops handing out jobs") {
    std::atomic<int> ran{0};
    auto job = [&](std::size_t j) {
        ++ran;
        if (j == 3) throw std::runtime_error("job 3 failed");
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a job takes a while
    };
    CHECK_THROWS_WITH_AS(parallelFor(1000, 2, job), "job 3 failed", std::runtime_error);
    CHECK(ran < 1000);  // the pool stopped early
    std::atomic<int> all{0};
    parallelFor(50, 3, [&](std::size_t) { ++all; });
    CHECK(all == 50);
}

TEST_CASE("SIGINT and SIGTERM are recorded by the handler, not fatal") {
    installInterruptHandlers();
    clearInterrupt();
    CHECK(interruptSignal() == 0);
    std::raise(SIGTERM);
    CHECK(interruptSignal() == SIGTERM);
    clearInterrupt();
    std::raise(SIGINT);
    CHECK(interruptSignal() == SIGINT);
    clearInterrupt();
}
