// The walking pattern: footsteps (right first, the first half a step, the last alongside), the
// ZMP reference (continuous, on the stance sole in single support), the swing path's ends.
#include "hydroleg/motion/walking_pattern.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

using namespace hydroleg;
using Eigen::Vector2d;

namespace {
FootstepPlan nominal() {
    GroundWalkingParams p;
    return planFootsteps(p, Vector2d(0, 0.089), Vector2d(0, -0.089), 0.05);
}
}  // namespace

TEST_CASE("footsteps: right first, alternating, half a step to start, alongside to stop") {
    const FootstepPlan plan = nominal();
    REQUIRE(plan.steps.size() == 10);
    CHECK_FALSE(plan.steps[0].left);
    for (std::size_t i = 1; i < plan.steps.size(); ++i) CHECK(plan.steps[i].left != plan.steps[i - 1].left);
    CHECK(plan.steps[0].to.x() == doctest::Approx(0.125));          // half of 0.25
    CHECK(plan.steps[1].to.x() == doctest::Approx(0.375));          // a full step past the other foot
    CHECK(plan.steps[9].to.x() == doctest::Approx(plan.steps[8].to.x()));  // the last comes alongside
    CHECK(plan.steps[8].to.x() == doctest::Approx(0.125 + 8 * 0.25));
    for (const Footstep& s : plan.steps) {
        CHECK(s.to.y() == doctest::Approx(s.left ? 0.089 : -0.089));
        CHECK(s.touchdown_s - s.lift_s == doctest::Approx(0.8));  // (1 − 0.2) · 1.0 s
    }
    CHECK(plan.steps[0].lift_s == doctest::Approx(1.0));
    CHECK(plan.end_s == doctest::Approx(1.0 + 10 + 1.5));
    GroundWalkingParams wide;
    wide.step_width_m = 0.3;
    const FootstepPlan w = planFootsteps(wide, Vector2d(0, 0.089), Vector2d(0, -0.089), 0.05);
    CHECK(w.steps[1].to.y() == doctest::Approx(0.15));
    GroundWalkingParams bad;
    bad.double_support_fraction = 1.0;
    CHECK_THROWS_AS(planFootsteps(bad, Vector2d(0, 0.1), Vector2d(0, -0.1), 0), std::invalid_argument);
}

TEST_CASE("the ZMP reference is continuous and sits on the stance sole's centre in single support") {
    const FootstepPlan plan = nominal();
    Vector2d prev = zmpReference(plan, 0);
    double worst_jump = 0;
    for (int k = 1; k <= int(plan.end_s * 1000); ++k) {
        const double t = k * 1e-3;
        const Vector2d r = zmpReference(plan, t);
        worst_jump = std::max(worst_jump, (r - prev).norm());
        prev = r;
    }
    // no step in the reference: at most the smoothstep's peak rate, 1.875 × the longest transfer
    // (a step's diagonal, √(0.25² + 0.178²)) per 0.2 s double support, over 1 ms
    const double peak = 1.875 * std::hypot(0.25, 0.178) / 0.2 * 1e-3;
    CHECK(worst_jump <= 1.001 * peak);
    CHECK(worst_jump > 0.9 * peak);
    for (const Footstep& s : plan.steps) {
        const double mid = 0.5 * (s.lift_s + s.touchdown_s);
        const Vector2d stance = footAt(plan, !s.left, mid, 0.04).head<2>() + Vector2d(0.05, 0);
        CHECK((zmpReference(plan, mid) - stance).norm() < 1e-12);
    }
    // it starts at zmp_start and ends between the final feet
    CHECK((zmpReference(plan, 0) - plan.zmp_start).norm() < 1e-12);
    const Vector2d end_mid = 0.5 * (footAt(plan, true, plan.end_s, 0).head<2>() +
                                    footAt(plan, false, plan.end_s, 0).head<2>()) + Vector2d(0.05, 0);
    CHECK((zmpReference(plan, plan.end_s) - end_mid).norm() < 1e-12);
}

TEST_CASE("the swing foot leaves and lands flat with zero velocity, at the planned places") {
    const FootstepPlan plan = nominal();
    const Footstep& s = plan.steps[3];
    const double lift = 0.04, h = 1e-5;
    const auto at = [&](double t) { return footAt(plan, s.left, t, lift); };
    CHECK((at(s.lift_s).head<2>() - s.from).norm() < 1e-12);
    CHECK((at(s.touchdown_s).head<2>() - s.to).norm() < 1e-12);
    CHECK(at(s.lift_s).z() == 0);
    CHECK(at(s.touchdown_s).z() == 0);
    for (double t : {s.lift_s + h, s.touchdown_s - h}) {  // just inside: velocity ~ 0
        const Eigen::Vector3d v = (at(t + h) - at(t - h)) / (2 * h);
        CHECK(v.norm() < 1e-6);
    }
    CHECK(at(0.5 * (s.lift_s + s.touchdown_s)).z() == doctest::Approx(lift));
    CHECK(plannedContact(plan, s.left, s.lift_s - 0.01));
    CHECK_FALSE(plannedContact(plan, s.left, s.lift_s + 0.01));
}

TEST_CASE("the support shares: all on the stance foot in single support, the ZMP reference's split in double, continuous") {
    const FootstepPlan plan = nominal();
    double worst_jump = 0, worst_cop = 0;
    std::array<double, 2> prev = supportShares(plan, 0.0);
    for (double t = 0; t <= plan.end_s; t += 1e-3) {
        const std::array<double, 2> s = supportShares(plan, t);
        CHECK_REL(s[0] + s[1], 1.0, 1e-15);
        CHECK(s[0] >= 0.0);
        CHECK(s[1] >= 0.0);
        for (bool left : {true, false})
            if (!plannedContact(plan, left, t)) CHECK(s[left ? 0 : 1] == 0.0);
        if (plannedContact(plan, true, t) && plannedContact(plan, false, t)) {
            // the two sole centres' combined centre of pressure is the ZMP reference (on their line)
            const Eigen::Vector3d l = footAt(plan, true, t, 0), r = footAt(plan, false, t, 0);
            const Vector2d cop = s[0] * (l.head<2>() + Vector2d(0.05, 0)) + s[1] * (r.head<2>() + Vector2d(0.05, 0));
            worst_cop = std::max(worst_cop, (cop - zmpReference(plan, t)).norm());
        }
        worst_jump = std::max(worst_jump, std::abs(s[0] - prev[0]));
        prev = s;
    }
    CHECK(worst_cop < 1e-12);
    // a 0.2 s double support along the quintic smoothstep: peak slope 1.875 / 0.2 s, 9.4e-3 a ms
    CHECK(worst_jump < 0.0095);
    CHECK(worst_jump > 0.009);
}

TEST_CASE("walking commands: forward ones are the step list's walk, sideways ones lead with that side's foot") {
    const Vector2d l0(0, 0.089), r0(0, -0.089);
    GroundWalkingParams list;  // 10 steps of 0.25 m: the shipped walk
    GroundWalkingParams commanded;
    commanded.commands = {WalkCommand{9, 0.25, 0.0}};
    commanded.steps = 10;
    const FootstepPlan a = planFootsteps(list, l0, r0, 0.05), b = planFootsteps(commanded, l0, r0, 0.05);
    REQUIRE(a.steps.size() == b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
        CHECK(a.steps[i].left == b.steps[i].left);
        CHECK_ABS((a.steps[i].to - b.steps[i].to).norm(), 0.0, 1e-12);
        CHECK_ABS((a.steps[i].from - b.steps[i].from).norm(), 0.0, 1e-12);
        CHECK_ABS(a.steps[i].lift_s - b.steps[i].lift_s, 0.0, 1e-12);
    }
    CHECK_ABS(a.end_s - b.end_s, 0.0, 1e-12);

    // 0.5 m to the left: 0.025 + 9 × 0.05 + 0.025; the left foot first, then alternating
    GroundWalkingParams side;
    side.commands = {WalkCommand{10, 0.0, 0.05}, WalkCommand{1, 0.0, 0.025}};
    side.steps = 12;
    const FootstepPlan s = planFootsteps(side, l0, r0, 0.05);
    REQUIRE(s.steps.size() == 12);
    CHECK(s.steps[0].left);
    CHECK_ABS(s.steps[0].to.y(), 0.025 + 0.089, 1e-12);
    CHECK_ABS(s.steps[1].to.y(), 0.075 - 0.089, 1e-12);  // the right foot closes in: 0.128 m apart
    CHECK_ABS(s.steps[2].to.y(), 0.125 + 0.089, 1e-12);  // and the left opens out: 0.228 m
    const Footstep& last = s.steps.back();
    const Footstep& before = s.steps[s.steps.size() - 2];
    CHECK(last.left != before.left);
    CHECK_ABS(0.5 * (last.to.y() + before.to.y()), 0.5, 1e-12);  // the feet side by side about y = 0.5
    CHECK_ABS(std::abs(last.to.y() - before.to.y()), 0.178, 1e-12);
    for (const Footstep& f : s.steps) CHECK_ABS(f.to.x(), 0.0, 1e-15);
    CHECK_ABS(s.end_s, 1.0 + 12 * 1.0 + 1.5, 1e-12);

    // a side step wider than the feet's distance allows would cross them
    GroundWalkingParams crossing;
    crossing.commands = {WalkCommand{4, 0.0, 0.15}};
    crossing.steps = 5;
    CHECK_THROWS_AS(planFootsteps(crossing, l0, r0, 0.05), std::invalid_argument);
    // to the right the right foot leads
    GroundWalkingParams right;
    right.commands = {WalkCommand{2, 0.1, -0.04}};
    right.steps = 3;
    const FootstepPlan rr = planFootsteps(right, l0, r0, 0.05);
    CHECK_FALSE(rr.steps[0].left);
    CHECK_ABS((rr.steps[0].to - Vector2d(0.05, -0.02 - 0.089)).norm(), 0.0, 1e-12);
    CHECK_ABS((rr.steps[1].to - Vector2d(0.15, -0.06 + 0.089)).norm(), 0.0, 1e-12);
}

namespace {
constexpr double kDeg = M_PI / 180;
Vector2d heading(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
Vector2d leftOf(double yaw) { return {-std::sin(yaw), std::cos(yaw)}; }
}  // namespace

TEST_CASE("walking commands that turn: each foot lands at the midline's heading, a turn in place about the soles' midpoint") {
    const Vector2d l0(0, 0.089), r0(0, -0.089);
    const double sole = 0.05;
    GroundWalkingParams turn;  // 90° to the left: 5 + 8 × 10 + 5, then alongside
    turn.commands = {WalkCommand{9, 0.0, 0.0, 10.0}, WalkCommand{1, 0.0, 0.0, 5.0}};
    turn.steps = 11;
    const FootstepPlan plan = planFootsteps(turn, l0, r0, sole);
    REQUIRE(plan.steps.size() == 11);
    CHECK(plan.steps[0].left);  // the side turned to leads
    const Vector2d s0(sole, 0);  // the soles' midpoint standing
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
        const Footstep& s = plan.steps[k];
        const double want = k == 0 ? 5.0 : std::min(5.0 + 10.0 * double(k), 90.0);
        CHECK_ABS(s.to_yaw / kDeg, want, 1e-12);
        CHECK(s.left == (k % 2 == 0));
        // its sole centre a half width to its side of the fixed midpoint, across the heading
        const Vector2d sole_centre = s.to + sole * heading(s.to_yaw);
        const Vector2d expected = s0 + (s.left ? 0.089 : -0.089) * leftOf(s.to_yaw);
        CHECK_ABS((sole_centre - expected).norm(), 0.0, 1e-12);
        if (k > 0) CHECK_ABS(s.from_yaw, plan.steps[k - 1].left == s.left ? plan.steps[k - 1].to_yaw : (k >= 2 ? plan.steps[k - 2].to_yaw : 0.0), 1e-15);
    }
    // along a swing the foot turns by the same smoothstep as it moves: half way at mid swing;
    // the pelvis keeps the feet's mean heading
    const Footstep& s3 = plan.steps[3];
    const double mid = 0.5 * (s3.lift_s + s3.touchdown_s);
    CHECK_ABS(footYawAt(plan, s3.left, mid), 0.5 * (s3.from_yaw + s3.to_yaw), 1e-12);
    CHECK_ABS(pelvisYawAt(plan, mid), 0.5 * (footYawAt(plan, true, mid) + footYawAt(plan, false, mid)), 1e-15);
    CHECK_ABS(footYawAt(plan, s3.left, s3.touchdown_s + 0.01), s3.to_yaw, 1e-15);
    CHECK_ABS(pelvisYawAt(plan, plan.end_s), 90 * kDeg, 1e-12);
    // the ZMP reference sits on the turned stance sole's centre in single support
    for (const Footstep& s : plan.steps) {
        const double t = 0.5 * (s.lift_s + s.touchdown_s);
        const Vector2d stance = footAt(plan, !s.left, t, 0).head<2>() + sole * heading(footYawAt(plan, !s.left, t));
        CHECK_ABS((zmpReference(plan, t) - stance).norm(), 0.0, 1e-12);
    }
    // and ends between the two turned soles
    const Vector2d end = zmpReference(plan, plan.end_s);
    CHECK_ABS((end - s0).norm(), 0.0, 1e-12);
}

TEST_CASE("walking commands that turn and advance: the midline runs along a circle's chords") {
    const Vector2d l0(0, 0.089), r0(0, -0.089);
    GroundWalkingParams arc;  // 8 steps of 0.15 m turning 10° each, the first half of both
    arc.commands = {WalkCommand{8, 0.15, 0.0, 10.0}};
    arc.steps = 9;
    const FootstepPlan plan = planFootsteps(arc, l0, r0, 0.0);
    REQUIRE(plan.steps.size() == 9);
    // the first step's half: 0.075 m along 2.5°, to heading 5°; then seven chords of a circle of
    // radius 0.15 / (2 sin 5°) whose tangent turns from 5° to 75°
    const Vector2d s1 = Vector2d(0.075 * std::cos(2.5 * kDeg), 0.075 * std::sin(2.5 * kDeg));
    const double r = 0.15 / (2 * std::sin(5 * kDeg));
    const Vector2d centre = s1 + r * leftOf(5 * kDeg);
    const Vector2d s8 = centre - r * leftOf(75 * kDeg);
    const Footstep& a = plan.steps[7];
    const Footstep& b = plan.steps[8];  // alongside
    CHECK_ABS(b.to_yaw / kDeg, 75.0, 1e-12);
    CHECK_ABS((0.5 * (a.to + b.to) - s8).norm(), 0.0, 1e-12);
    CHECK_ABS((a.to - b.to).norm(), 0.178, 1e-12);
    // every landing lies a half width to its side of the circle's midline
    for (std::size_t k = 1; k + 1 < plan.steps.size(); ++k) {
        const Footstep& s = plan.steps[k];
        CHECK_ABS((s.to - centre).norm(), s.left ? r - 0.089 : r + 0.089, 1e-12);
    }
    // the crossing is judged across the new foot's heading: turned 90°, the feet stand apart
    // along x, and a side step to the (turned) left is one, a wide one a crossing
    GroundWalkingParams turned;
    turned.commands = {WalkCommand{9, 0.0, 0.0, 10.0}, WalkCommand{1, 0.0, 0.0, 5.0}, WalkCommand{3, 0.0, 0.05, 0.0}};
    turned.steps = 14;
    const FootstepPlan t = planFootsteps(turned, l0, r0, 0.0);
    CHECK_ABS(t.steps.back().to.x() + t.steps[t.steps.size() - 2].to.x(), -2 * 0.15, 1e-12);  // 0.15 m to −x
    turned.commands.back().sideways_m = 0.15;
    CHECK_THROWS_WITH_AS(planFootsteps(turned, l0, r0, 0.0), doctest::Contains("a crossing"), std::invalid_argument);
}
