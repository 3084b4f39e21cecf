// The re-aimable swing path: as planned it is the fixed walk's footAt (walking_pattern.h, an
// independent implementation); re-aimed or re-timed mid-swing it stays continuous in position and
// velocity, lands where it was last aimed at the last time given, and lands with zero velocity.
#include "hydroleg/motion/swing_path.h"

#include "hydroleg/motion/walking_pattern.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

using namespace hydroleg;
using Eigen::Vector2d;

namespace {
constexpr double kLift = 0.04;

/// The foot's plan position (x, y) and height at t.
Eigen::Vector3d at(const SwingPath& p, double t) {
    const double s = p.phase(t);
    const Vector2d xy = p.xy(s);
    return {xy.x(), xy.y(), SwingPath::height(s, kLift)};
}

/// Central-difference velocity over ±h.
Eigen::Vector3d velocity(const SwingPath& p, double t, double h = 1e-6) { return (at(p, t + h) - at(p, t - h)) / (2 * h); }
}  // namespace

TEST_CASE("as planned, the swing path is the fixed walk's foot path") {
    GroundWalkingParams params;
    const FootstepPlan plan = planFootsteps(params, Vector2d(0, 0.089), Vector2d(0, -0.089), 0.05);
    const Footstep& s = plan.steps[3];  // a full step of the left foot
    const SwingPath path(s.from, s.to, s.lift_s, s.touchdown_s);
    double worst = 0;
    for (double t = s.lift_s - 0.1; t <= s.touchdown_s + 0.1; t += 0.003)
        worst = std::max(worst, (at(path, t) - footAt(plan, true, t, kLift)).norm());
    CHECK_ABS(worst, 0.0, 1e-12);  // observed 1e-16
    CHECK(path.lift() == s.lift_s);
    CHECK(path.touchdown() == s.touchdown_s);
}

TEST_CASE("a re-aim mid-swing keeps the foot's position and velocity, and lands it where aimed at rest") {
    const Vector2d from(0, 0.09), to(0.25, 0.09), delta(0.03, 0.12);
    SwingPath path(from, to, 1.0, 1.8);
    const double tr = 1.3;
    const Eigen::Vector3d p_before = at(path, tr), v_before = velocity(path, tr - 1e-4);
    path.reaim(tr, delta);
    CHECK_ABS((at(path, tr) - p_before).norm(), 0.0, 1e-12);  // observed 0
    // velocity across the re-aim: the term added starts with zero slope in s
    CHECK_ABS((velocity(path, tr + 1e-4) - v_before).norm(), 0.0, 2e-3);  // m/s; observed ~3e-4 (the path's own change over 0.2 ms)
    CHECK_ABS((path.landing() - (to + delta)).norm(), 0.0, 1e-15);
    CHECK_ABS((at(path, 1.8).head<2>() - (to + delta)).norm(), 0.0, 1e-12);
    CHECK_ABS(at(path, 1.8).z(), 0.0, 1e-15);
    // at rest on landing: the speed over the last millisecond is second order in the time left
    CHECK(velocity(path, 1.8 - 1e-3, 1e-4).norm() < 1e-3);
    // and it moved the whole way: halfway between the re-aim and the touchdown it has gone part of it
    const double share = (at(path, 1.55).head<2>() - p_before.head<2>()).dot(delta) / delta.squaredNorm();
    CHECK(share > 0.1);
    CHECK(share < 0.9);
    CHECK_THROWS_AS(path.reaim(1.9, delta), std::logic_error);
}

TEST_CASE("a re-timing continues the phase from its value and rate, and ends the swing when told") {
    SwingPath path(Vector2d(0, 0), Vector2d(0.25, 0), 1.0, 1.8);
    const double tr = 1.4, rate = 1.0 / 0.8;
    CHECK_REL(path.phase(tr), 0.5, 1e-12);
    path.retime(tr, 0.2);  // from 0.4 s left to 0.2 s: the phase must speed up
    CHECK_REL(path.touchdown(), 1.6, 1e-12);
    CHECK_REL(path.phase(tr), 0.5, 1e-12);
    const double h = 1e-7;
    CHECK_REL((path.phase(tr + h) - path.phase(tr)) / h, rate, 1e-5);  // the rate carried over
    CHECK(path.phase(1.6 - 1e-3) < 1.0);
    CHECK(path.phase(1.6) == 1.0);
    // the cubic's closed form at the middle: s0 + (v0·R + (1 − s0)) / 2 ... h00 = h01 = 1/2, h10 = −h11 = 1/8
    const double s0 = 0.5, R = 0.2, v1 = (1 - s0) / R;
    CHECK_REL(path.phase(tr + R / 2), 0.5 * s0 + 0.125 * R * rate + 0.5 - 0.125 * R * v1, 1e-12);
    // a longer swing: the phase slows down, and is monotone
    SwingPath slow(Vector2d(0, 0), Vector2d(0.25, 0), 1.0, 1.8);
    slow.retime(1.4, 0.6);
    double last = slow.phase(1.4);
    for (double t = 1.401; t <= 2.0; t += 0.001) {
        CHECK(slow.phase(t) >= last);
        last = slow.phase(t);
    }
    CHECK_REL(slow.touchdown(), 2.0, 1e-12);
    CHECK_THROWS_AS(slow.retime(1.5, 0.0), std::invalid_argument);
}

TEST_CASE("before its lift-off a swing's end and duration change in place") {
    SwingPath path(Vector2d(0, 0), Vector2d(0.25, 0), 1.0, 1.8);
    path.reaim(0.5, Vector2d(0, 0.1));
    path.retime(0.5, 1.1);  // lands at 1.6: a 0.6 s swing from the same lift-off
    CHECK(path.lift() == 1.0);
    CHECK_REL(path.touchdown(), 1.6, 1e-12);
    CHECK_REL(path.phase(1.3), 0.5, 1e-12);  // linear again, over the new duration
    CHECK_ABS((path.xy(1.0) - Vector2d(0.25, 0.1)).norm(), 0.0, 1e-15);
}
