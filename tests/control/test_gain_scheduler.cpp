// The scheduler at and between its boundaries, its continuity, and the gains it implies.
#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/control/joint_controller.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

using namespace hydroleg;

TEST_CASE("boundaries: ZMP at the origin → both middle, at ±0.8 D → high under, low opposite") {
    const double D = 0.0889;
    CHECK(scheduleGains(0.0, D).left == 0.0);
    CHECK(scheduleGains(0.0, D).right == 0.0);
    CHECK(scheduleGains(0.8 * D, D).left == doctest::Approx(1.0));   // under the left foot
    CHECK(scheduleGains(0.8 * D, D).right == doctest::Approx(-1.0));  // right leg swings free
    CHECK(scheduleGains(-0.8 * D, D).left == doctest::Approx(-1.0));
    CHECK(scheduleGains(-0.8 * D, D).right == doctest::Approx(1.0));
}

TEST_CASE("linear between the boundaries, saturated beyond them") {
    const double D = 0.1;
    CHECK(scheduleGains(0.02, D).left == doctest::Approx(0.25));
    CHECK(scheduleGains(-0.06, D).right == doctest::Approx(0.75));
    CHECK(scheduleGains(0.5, D).left == 1.0);
    CHECK(scheduleGains(-0.5, D).right == 1.0);
}

TEST_CASE("the blend is continuous: no jump anywhere across ±2 D") {
    const double D = 0.0889, h = 1e-6;
    double worst = 0;
    for (double y = -2 * D; y <= 2 * D; y += 1e-4)
        worst = std::max(worst, std::abs(scheduleGains(y + h, D).left - scheduleGains(y, D).left));
    CHECK(worst <= h / (0.8 * D) * (1 + 1e-9));  // Lipschitz with slope 1/(0.8 D)
}

TEST_CASE("scheduled gains: left high and right low with the ZMP under the left foot") {
    GainTable t;
    t.low = {1, 10, 100, 1000};
    t.middle = {2, 20, 200, 2000};
    t.high = {4, 40, 400, 4000};
    const LegBlends b = scheduleGains(0.04, 0.1);  // s = 0.5
    CHECK(blendGains(t, b.left).k1 == doctest::Approx(3.0));   // halfway middle → high
    CHECK(blendGains(t, b.right).k3 == doctest::Approx(150));  // halfway middle → low
}

TEST_CASE("scheduler rejects a degenerate frame") {
    CHECK_THROWS_WITH_AS(scheduleGains(0.0, 0.0), "gain scheduler D = 0: must be > 0",
                         std::invalid_argument);
}

TEST_CASE("blend crossings: one per switch between the low and high sides, the band between is hysteresis") {
    BlendCrossings slow;
    for (int i = 0; i <= 3000; ++i) slow.add(std::sin(2 * M_PI * i / 1000.0));  // 3 cycles
    CHECK(slow.count() == 5);  // six half cycles: the first side reached is no crossing
    BlendCrossings jitter;
    for (int i = 0; i < 1000; ++i) jitter.add(0.5 + 0.01 * ((i % 2) ? 1 : -1));  // chatter at +0.5
    for (int i = 0; i < 1000; ++i) jitter.add(0.4 * std::sin(i * 0.3));         // inside the band
    CHECK(jitter.count() == 0);
    BlendCrossings ringing;  // a sway with a ringing on top that reaches across twice more
    for (double b : {-1.0, 0.0, 0.6, -0.6, 0.7, 0.2, 1.0, 0.4, -0.2, -1.0}) ringing.add(b);
    CHECK(ringing.count() == 4);
}

TEST_CASE("BlendSchedule: the fixed mode without switching, with it, the ZMP's exact first-order step, held without a ZMP") {
    BlendSchedule fixed({GainMode::High, false, 0.8, 0.0}, 1e-3);
    CHECK(fixed.update(true, 0.05, 0.1).left == 1.0);
    CHECK(fixed.update(true, 0.05, 0.1).right == 1.0);
    // a 20 ms filter: a step of the ZMP to 0.04 m (s = 0.04 / 0.08 = 0.5 unfiltered) reaches
    // 0.04·(1 − e^(−k·1ms/20ms)) after k ticks
    BlendSchedule sw({GainMode::Middle, true, 0.8, 0.02}, 1e-3);
    CHECK(sw.update(false, 0.04, 0.1).left == 0.0);  // no ZMP yet: the fixed mode's blend
    LegBlends b;
    for (int k = 1; k <= 20; ++k) b = sw.update(true, 0.04, 0.1);
    const double y = 0.04 * (1 - std::exp(-20 * 1e-3 / 0.02));
    CHECK_REL(b.left, y / 0.08, 1e-12);
    CHECK_REL(b.right, -y / 0.08, 1e-12);
    const LegBlends held = sw.update(false, -0.1, 0.1);  // the robot in the air: held
    CHECK(held.left == b.left);
    CHECK(held.right == b.right);
    // unfiltered: the blend is the scheduler's at once
    BlendSchedule raw({GainMode::Low, true, 0.8, 0.0}, 1e-3);
    CHECK_REL(raw.update(true, -0.02, 0.1).left, -0.25, 1e-12);
}
