// The walking stabilizer's two filtered terms against their closed forms.
#include "hydroleg/control/walking_stabilizer.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace hydroleg;

TEST_CASE("walking stabilizer: held errors give each term's first-order step response, exactly") {
    StabilizerGains g;
    g.zmp_gain = -0.4, g.zmp_time_s = 0.2;
    g.com_gain = 0.1, g.com_time_s = 0.5;
    WalkingStabilizer s(g);
    const Eigen::Vector2d ez(0.02, -0.01), ec(-0.03, 0.05);
    const double dt = 1e-3;
    for (int k = 1; k <= 700; ++k) {
        s.update(dt, ez, ec);
        if (k % 100 != 0) continue;
        const double t = k * dt;
        const Eigen::Vector2d expect = g.zmp_gain * (1 - std::exp(-t / g.zmp_time_s)) * ez +
                                       g.com_gain * (1 - std::exp(-t / g.com_time_s)) * ec;
        CHECK((s.shift() - expect).norm() < 1e-14);  // observed residual ≈ 1e-17 m
    }
}

TEST_CASE("walking stabilizer: the filters are exact discretizations, two half ticks are one tick") {
    StabilizerGains g;
    g.zmp_gain = 1.0, g.com_gain = 1.0;
    WalkingStabilizer whole(g), halves(g);
    const Eigen::Vector2d ez(0.01, 0.02), ec(0.03, -0.04);
    whole.update(0.002, ez, ec);
    halves.update(0.001, ez, ec);
    halves.update(0.001, ez, ec);
    CHECK((whole.shift() - halves.shift()).norm() < 1e-15);
    CHECK(whole.shift().norm() > 1e-4);  // (and something moved)
}

TEST_CASE("walking stabilizer: without the mass-centre gain its error is not read at all") {
    StabilizerGains g;
    g.zmp_gain = -0.4;
    WalkingStabilizer s(g);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.update(0.001, Eigen::Vector2d(0.05, 0), Eigen::Vector2d(nan, nan));
    CHECK_REL(s.shift().x(), -0.4 * (1 - std::exp(-0.001 / 0.2)) * 0.05, 1e-15);
    CHECK(s.shift().y() == 0.0);
    CHECK(s.active());
    CHECK_FALSE(WalkingStabilizer().active());
}

TEST_CASE("walking stabilizer: no time step, no change, a filter time must be positive") {
    StabilizerGains g;
    g.zmp_gain = 1.0;
    WalkingStabilizer s(g);
    s.update(0.0, Eigen::Vector2d(1, 1), Eigen::Vector2d::Zero());
    s.update(-0.001, Eigen::Vector2d(1, 1), Eigen::Vector2d::Zero());
    CHECK(s.shift().norm() == 0.0);
    g.com_time_s = 0;
    CHECK_THROWS_AS(WalkingStabilizer{g}, std::invalid_argument);
}
