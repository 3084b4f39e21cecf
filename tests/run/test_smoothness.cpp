// The smoothness figures of summary.json (run/smoothness.h) against closed forms: the largest
// target step of a ramp with a jump in it, and the valve roughness of sines (whose second
// difference is −4·sin²(ωΔt/2) times the sample between) and of lines (none).
#include "hydroleg/run/smoothness.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {
constexpr double kTick = 1e-3, kPi = 3.14159265358979323846;
}

TEST_CASE("smoothness: the largest target step is the jump, with its joint and time") {
    Smoothness s;
    Smoothness::Values u{};
    for (int k = 0; k < 100; ++k) {
        Smoothness::Values q{};
        q[3] = 0.002 * k;                  // a ramp: 2 mrad a tick
        q[5] = k >= 50 ? 0.1 : 0.0;        // one jump, at tick 50
        q[9] = 0.01 * std::sin(0.05 * k);  // at most 0.5 mrad a tick
        s.add(k * kTick, q, u);
    }
    CHECK(s.ticks() == 100);
    CHECK(s.maxTargetStepJoint() == 5);
    CHECK_ABS(s.maxTargetStep(), 0.1, 1e-15);
    CHECK_ABS(s.maxTargetStepTime(), 50 * kTick, 1e-15);
    CHECK_ABS(s.valveSecondDifferenceRms(), 0.0, 1e-15);  // the valves held still
}

TEST_CASE("smoothness: a sine's valve roughness is 4·sin²(ωΔt/2)·A/√2, a line's none") {
    // 5 Hz at 1 kHz: 200 ticks a period. The second differences at ticks 2 … N+1 take the sine
    // at ticks 1 … N, ten whole periods, whose mean square is A²/2 exactly.
    const double A = 100, w = 2 * kPi * 5;
    const int N = 2000;
    Smoothness s;
    for (int k = 0; k <= N + 1; ++k) {
        Smoothness::Values u{}, q{};
        for (int j = 0; j < kNumJoints; ++j) u[j] = A * std::sin(w * k * kTick + 0.3 * j);
        s.add(k * kTick, q, u);
    }
    const double factor = 4 * std::pow(std::sin(w * kTick / 2), 2);
    CHECK_REL(s.valveSecondDifferenceRms(), factor * A / std::sqrt(2.0), 1e-9);
    CHECK(s.maxTargetStep() == 0.0);
    Smoothness line;
    for (int k = 0; k < 50; ++k) {
        Smoothness::Values u{}, q{};
        for (int j = 0; j < kNumJoints; ++j) u[j] = 300 * j - 7.5 * k;  // D/A units a tick
        line.add(k * kTick, q, u);
    }
    CHECK_ABS(line.valveSecondDifferenceRms(), 0.0, 1e-9);
}

TEST_CASE("smoothness: too few ticks give no figure") {
    Smoothness s;
    CHECK(s.maxTargetStepJoint() == -1);
    CHECK(std::isnan(s.valveSecondDifferenceRms()));
    Smoothness::Values v{};
    s.add(0.0, v, v);
    s.add(kTick, v, v);
    CHECK(s.maxTargetStepJoint() == 0);  // two ticks: a step of 0
    CHECK(std::isnan(s.valveSecondDifferenceRms()));
    s.add(2 * kTick, v, v);
    CHECK_ABS(s.valveSecondDifferenceRms(), 0.0, 1e-15);
}
