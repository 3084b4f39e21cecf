// Valve faults: a stuck spool holds where it was (or its given command), an offset shifts every
// command, each only over its window and only on its joint.
#include "hydroleg/disturbance/valve_fault.h"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace hydroleg;

TEST_CASE("a stuck valve holds the last command before the fault, then lets go") {
    ValveFault f;
    f.joint = 3;
    f.mode = ValveFaultMode::Stuck;
    f.start_s = 0.002;
    f.duration_s = 0.002;
    ValveFaults faults({f});
    CHECK(faults.apply(3, 0.000, 100) == 100);
    CHECK(faults.apply(3, 0.001, 250) == 250);
    CHECK(faults.apply(3, 0.002, 900) == 250);  // stuck where it was
    CHECK(faults.apply(3, 0.003, -700) == 250);
    CHECK(faults.apply(2, 0.003, -700) == -700);  // another joint is untouched
    CHECK(faults.apply(3, 0.004, -700) == -700);  // the window is over
}

TEST_CASE("a stuck valve at a given command, and an offset one") {
    ValveFault stuck;
    stuck.joint = 0;
    stuck.start_s = 1.0;
    stuck.command = 5000;
    ValveFault offset;
    offset.joint = 1;
    offset.mode = ValveFaultMode::Offset;
    offset.start_s = 1.0;
    offset.offset = -1200;
    ValveFaults faults({stuck, offset});
    CHECK(faults.apply(0, 0.5, 10) == 10);
    CHECK(faults.apply(0, 1.5, 10) == 5000);
    CHECK(faults.apply(1, 0.5, 10) == 10);
    CHECK(faults.apply(1, 1.5, 10) == -1190);
    CHECK(faults.apply(1, 1e6, 10) == -1190);  // no duration: for the rest of the run
}

TEST_CASE("a fault on a joint that does not exist is refused") {
    ValveFault f;
    f.joint = 99;
    CHECK_THROWS_WITH_AS(ValveFaults({f}), "valve_fault joint = 99: must name an actuated joint",
                         std::invalid_argument);
}
