// Pushes: when each is on, its impulse, and the shapes refused.
#include "hydroleg/disturbance/push.h"

#include "approx.h"

#include <cmath>
#include <stdexcept>

using namespace hydroleg;

TEST_CASE("a single push is on from its start for its duration, and only then") {
    Push p;
    p.start_s = 2.0;
    p.duration_s = 0.1;
    CHECK_FALSE(pushActive(p, 1.999));
    CHECK(pushActive(p, 2.0));
    CHECK(pushActive(p, 2.0999));
    CHECK_FALSE(pushActive(p, 2.1));
    CHECK_FALSE(pushActive(p, 4.05));  // no period: never again
}

TEST_CASE("repeated pushes: every period, count times, or until the end with count 0") {
    Push p;
    p.start_s = 1.0;
    p.duration_s = 0.2;
    p.period_s = 1.0;
    p.count = 3;
    CHECK(pushActive(p, 2.1));
    CHECK_FALSE(pushActive(p, 2.25));
    CHECK(pushActive(p, 3.1));
    CHECK_FALSE(pushActive(p, 4.1));  // the fourth is past the count
    p.count = 0;
    CHECK(pushActive(p, 101.1));
}

TEST_CASE("impulse and the horizontal push of push-recovery") {
    const Push p = horizontalPush(30.0, M_PI / 2, 5.0, 0.1);  // 30 N·s to +y over 0.1 s
    CHECK_ABS(p.force_N.x(), 0.0, 1e-12);
    CHECK_REL(p.force_N.y(), 300.0, 1e-15);
    CHECK_REL(pushImpulse(p).norm(), 30.0, 1e-15);
    CHECK(p.body == "pelvis");
}

TEST_CASE("malformed pushes are refused with the field") {
    Push p;
    p.duration_s = 0;
    CHECK_THROWS_WITH_AS(validate(p), "push duration_s = 0: must be > 0", std::invalid_argument);
    p.duration_s = 0.5;
    p.period_s = 0.2;
    p.count = 0;
    CHECK_THROWS_WITH_AS(validate(p), "push period_s = 0.2: must be at least duration_s (pushes do not overlap)",
                         std::invalid_argument);
    p.period_s = 0;
    p.count = 3;
    CHECK_THROWS_WITH_AS(validate(p), "push count = 3: needs period_s (a single push is count 1)",
                         std::invalid_argument);
}
