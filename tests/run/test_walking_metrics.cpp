// The walking metrics on hand-made tick sequences (1 ms ticks), each answer counted by hand: a
// bounce, a slide before and after the settling window, a ZMP just outside a corner, a stance
// whose first tick has no ZMP, a yawed foot, and a walk's landings.
#include "hydroleg/run/walking_metrics.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace hydroleg;

namespace {

constexpr double kLength = 0.20, kWidth = 0.10, kDebounce = 0.05, kTick = 1e-3;

/// Both feet down at x = 0, y = ±0.1, the ZMP between them.
WalkingTick standing(long k) {
    WalkingTick t;
    t.time = k * kTick;
    t.contact = {true, true};
    t.sole_centre = {Eigen::Vector2d(0, 0.1), Eigen::Vector2d(0, -0.1)};
    t.fz = {400, 400};
    t.zmp_valid = true;
    t.zmp = Eigen::Vector2d(0, 0);
    return t;
}

/// Runs `ticks` through fresh metrics.
WalkingStats run(const std::vector<WalkingTick>& ticks) {
    WalkingMetrics m(kLength, kWidth, kDebounce);
    for (const WalkingTick& t : ticks) m.add(t);
    return m.stats();
}

/// Standing to 0.2 s; the left foot lifts over [0.2, lift_end) and stands again after, with the
/// ZMP on the right sole's centre while the left is up and after, unless changed.
std::vector<WalkingTick> leftStep(double lift_end_s, double end_s = 1.0) {
    std::vector<WalkingTick> ticks;
    for (long k = 0; k * kTick < end_s - 1e-12; ++k) {
        WalkingTick t = standing(k);
        if (t.time >= 0.2 - 1e-12 && t.time < lift_end_s - 1e-12) t.contact[0] = false, t.fz[0] = 0;
        if (t.time >= 0.2 - 1e-12) t.zmp = t.sole_centre[1];
        ticks.push_back(t);
    }
    return ticks;
}

}  // namespace

TEST_CASE("soleMargin: inside, on the edge, past an edge, past a corner, and in a yawed sole") {
    const Eigen::Vector2d c(1.0, 2.0);
    CHECK_REL(soleMargin(c, c, 0, 0.1, 0.05), 0.05, 1e-12);
    CHECK_REL(soleMargin(c + Eigen::Vector2d(0.095, 0.0), c, 0, 0.1, 0.05), 0.005, 1e-12);
    CHECK_REL(soleMargin(c + Eigen::Vector2d(0.103, 0.01), c, 0, 0.1, 0.05), -0.003, 1e-9);
    // 1 mm out from the corner (0.1, 0.05) along the diagonal: 1 mm, not the 0.71 mm of one axis
    const double e = 1e-3 / std::sqrt(2.0);
    CHECK_REL(soleMargin(c + Eigen::Vector2d(0.1 + e, -0.05 - e), c, 0, 0.1, 0.05), -1e-3, 1e-9);
    // a sole turned 90°: its length lies along y, so 0.09 m along x is 0.04 m past its side
    CHECK_REL(soleMargin(c + Eigen::Vector2d(0.09, 0.0), c, M_PI / 2, 0.1, 0.05), -0.04, 1e-9);
    CHECK_REL(soleMargin(c + Eigen::Vector2d(0.0, 0.09), c, M_PI / 2, 0.1, 0.05), 0.01, 1e-9);
}

TEST_CASE("a step lands once, an 8 ms bounce after the landing is a bounce, not a second touchdown") {
    std::vector<WalkingTick> ticks = leftStep(0.6);
    WalkingStats w = run(ticks);
    CHECK(w.touchdowns == 1);
    CHECK(w.bounces == 0);
    // the landing at 0.6 s lifts again at 0.610 for 8 ms (ticks 610..617 off), landing at 0.618
    for (WalkingTick& t : ticks)
        if (t.time >= 0.610 - 1e-12 && t.time < 0.618 - 1e-12) t.contact[0] = false;
    w = run(ticks);
    CHECK(w.touchdowns == 1);
    CHECK(w.bounces == 1);
    // a lift longer than the debounce (60 ms) is a step
    for (WalkingTick& t : ticks) t.contact[0] = !(t.time >= 0.610 - 1e-12 && t.time < 0.670 - 1e-12) && t.contact[0];
    w = run(ticks);
    CHECK(w.touchdowns == 2);
    CHECK(w.bounces == 0);
}

TEST_CASE("single support: the ticks 50 ms past the lift, the stance and swing legs' errors apart") {
    std::vector<WalkingTick> ticks = leftStep(0.6);
    for (WalkingTick& t : ticks) {
        t.abs_error.fill(0.001);
        if (std::abs(t.time - 0.3) < 1e-9) t.abs_error[0] = 0.02, t.abs_error[kJointsPerLeg] = 0.01;  // one tick
    }
    const WalkingStats w = run(ticks);
    CHECK(w.single_support_ticks == 350);  // 0.250 … 0.599 s: the left up, 50 ms past its lift
    CHECK_REL(w.swing_max[0], 0.02, 1e-12);              // left up: swing
    CHECK_REL(w.stance_max[kJointsPerLeg], 0.01, 1e-12); // right down: stance
    CHECK(w.stance_max[0] == 0);
    CHECK_REL(w.stanceMean(kJointsPerLeg), (349 * 0.001 + 0.01) / 350, 1e-12);
    CHECK_REL(w.zmp_inside_share, 1.0, 1e-12);
    CHECK_REL(w.min_zmp_margin_m, 0.05, 1e-12);  // on the centre: half the width
}

TEST_CASE("slip: a 3 mm slide 30 ms after landing is settling, the same slide 100 ms after is slip") {
    for (const double after : {0.030, 0.100}) {
        std::vector<WalkingTick> ticks = leftStep(0.6);
        for (WalkingTick& t : ticks)
            if (t.time >= 0.6 + after - 1e-12) t.sole_centre[0] += Eigen::Vector2d(0.003, 0.0);
        const WalkingStats w = run(ticks);
        INFO("slide " << after << " s after landing");
        if (after < WalkingMetrics::kSettleS)
            CHECK_ABS(w.max_foot_slip_m, 0.0, 0);
        else
            CHECK_REL(w.max_foot_slip_m, 0.003, 1e-9);
    }
}

TEST_CASE("a ZMP 1 mm outside a corner of the stance sole: margin -1 mm, that tick outside") {
    std::vector<WalkingTick> ticks = leftStep(0.6);
    const double e = 1e-3 / std::sqrt(2.0);
    int outside = 0;
    for (WalkingTick& t : ticks)
        if (t.time >= 0.4 - 1e-12 && t.time < 0.41 - 1e-12)  // ten ticks in single support
            t.zmp = t.sole_centre[1] + Eigen::Vector2d(0.1 + e, 0.05 + e), ++outside;
    const WalkingStats w = run(ticks);
    CHECK(outside == 10);
    CHECK_REL(w.min_zmp_margin_m, -1e-3, 1e-6);
    CHECK_REL(w.zmp_inside_share, 340.0 / 350, 1e-12);
}

TEST_CASE("a stance whose first tick has no valid ZMP: the least margin is the ticks that have one") {
    std::vector<WalkingTick> ticks = leftStep(0.6);
    for (WalkingTick& t : ticks) {
        if (t.time >= 0.2 - 1e-12) t.zmp = t.sole_centre[1] + Eigen::Vector2d(0.08, 0.0);  // 20 mm inside
        if (std::abs(t.time - 0.25) < 1e-9) t.zmp_valid = false;  // the first single-support tick
    }
    const WalkingStats w = run(ticks);
    CHECK_REL(w.min_zmp_margin_m, 0.02, 1e-9);  // not 0
    CHECK_REL(w.zmp_inside_share, 349.0 / 350, 1e-12);
}

TEST_CASE("a yawed stance foot: the margin in the sole's own frame") {
    std::vector<WalkingTick> ticks = leftStep(0.6);
    for (WalkingTick& t : ticks) {
        t.sole_yaw[1] = M_PI / 2;  // the right sole turned to point along y
        if (t.time >= 0.2 - 1e-12) t.zmp = t.sole_centre[1] + Eigen::Vector2d(0.03, 0.0);
    }
    const WalkingStats w = run(ticks);
    CHECK_REL(w.min_zmp_margin_m, 0.02, 1e-9);  // 0.05 − 0.03 across, not 0.07
}

TEST_CASE("distance and peak force, a foot that starts in the air lands once") {
    std::vector<WalkingTick> ticks;
    for (long k = 0; k < 500; ++k) {
        WalkingTick t = standing(k);
        t.pelvis_x = 0.25 + 0.001 * k;
        if (k < 100) t.contact[0] = false;
        if (k == 300) t.fz[1] = 950;
        ticks.push_back(t);
    }
    const WalkingStats w = run(ticks);
    CHECK(w.touchdowns == 1);
    CHECK(w.bounces == 0);
    CHECK_REL(w.distance_m, 0.499, 1e-12);
    CHECK(w.peak_foot_fz_N == 950);
    CHECK_THROWS_AS(WalkingMetrics(0, 0.1, 0.05), std::invalid_argument);
    CHECK_THROWS_AS(WalkingMetrics(0.2, 0.1, -1), std::invalid_argument);
}

TEST_CASE("the walk's end: the soles' midpoint and mean heading at the last tick, across ±180°") {
    std::vector<WalkingTick> ticks;
    for (long k = 0; k < 10; ++k) ticks.push_back(standing(k));
    ticks.back().sole_centre = {Eigen::Vector2d(0.3, 0.5), Eigen::Vector2d(0.1, 0.2)};
    ticks.back().sole_yaw = {80 * M_PI / 180, 100 * M_PI / 180};
    WalkingStats w = run(ticks);
    CHECK_ABS((w.end_feet_midpoint_m - Eigen::Vector2d(0.2, 0.35)).norm(), 0.0, 1e-15);
    CHECK_ABS(w.end_heading_deg, 90.0, 1e-12);
    // turned past 180°: +170° and −170° mean 180°, not 0°
    ticks.back().sole_yaw = {170 * M_PI / 180, -170 * M_PI / 180};
    w = run(ticks);
    CHECK_ABS(std::abs(w.end_heading_deg), 180.0, 1e-12);
}
