// The adaptive walk (motion.footsteps: adaptive) on hand-made feedback, without a simulator:
// undisturbed it plans the fixed walk's targets (GroundWalkingMotion, computed apart); a sensed
// DCM error moves the landing toward it, within the step box; the sole sensors' readings end a
// swing early, ignore a bounce, and hold the plan for a late foot while it is lowered on.
#include "hydroleg/motion/adaptive_walking.h"

#include "hydroleg/motion/ground_walking.h"
#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/motion/walk_plan.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace hydroleg;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kG = 9.81, kTick = 1e-3;

LegGeometry adaptiveLeg(double y) {
    LegGeometry g;
    g.hip_in_pelvis = Vector3d(0, y, 0);
    return g;
}

/// A mass centre that moves with the legs (so the pelvis's fixed point has work to do).
Vector3d massCentre(const JointTargets& q, const Vector3d& pelvis, double /*yaw: these walks go straight*/) {
    return pelvis + Vector3d(0.02 * (q.q[2] + q.q[9]), 0.02 * (q.q[1] + q.q[8]), 0.1);
}

const Vector3d kPelvis(0, 0, 0.80);

GroundWalkingParams params(FootstepMode mode) {
    GroundWalkingParams p;
    p.steps = 4;
    p.footsteps = mode;
    return p;
}

AdaptiveWalkingMotion adaptive(const GroundWalkingParams& p = params(FootstepMode::Adaptive)) {
    return AdaptiveWalkingMotion(p, adaptiveLeg(0.0889), adaptiveLeg(-0.0889), 0.05, kPelvis, kG, massCentre);
}

/// What the sensors would say of a robot on its plan: the plan's mass centre, each planned
/// stance sole loaded; `edit` changes it before the motion sees it.
using Edit = std::function<void(double t, MotionFeedback&)>;

void walk(const AdaptiveWalkingMotion& m, double until, const Edit& edit = nullptr) {
    for (double t = -0.05; t <= until + 1e-9; t += kTick) {
        MotionFeedback in;
        in.com_world = m.comPlan(std::max(t, 0.0));
        for (int f = 0; f < 2; ++f) {
            in.contact[f] = plannedContact(m.plan(), f == 0, std::max(t, 0.0));
            in.sole_load_N[f] = in.contact[f] ? 400 : 0;
        }
        if (edit) edit(t, in);
        MotionAnnotation out;
        m.observe(t, in, out);
        m.targets(t);
    }
}
}  // namespace

TEST_CASE("undisturbed, the adaptive walk plans the fixed walk's joint targets") {
    const AdaptiveWalkingMotion a = adaptive();
    const GroundWalkingMotion fixed(params(FootstepMode::Fixed), adaptiveLeg(0.0889), adaptiveLeg(-0.0889), 0.05, kPelvis, kG, massCentre);
    double worst = 0;
    for (double t = -0.05; t <= a.plan().end_s; t += kTick) {
        MotionFeedback in;
        in.com_world = a.comPlan(std::max(t, 0.0));
        for (int f = 0; f < 2; ++f) {
            in.contact[f] = plannedContact(a.plan(), f == 0, std::max(t, 0.0));
            in.sole_load_N[f] = in.contact[f] ? 400 : 0;
        }
        MotionAnnotation out;
        a.observe(t, in, out);
        const JointTargets qa = a.targets(t), qf = fixed.targets(t);
        for (int i = 0; i < kNumJoints; ++i) worst = std::max(worst, std::abs(qa.q[i] - qf.q[i]));
    }
    CHECK_ABS(worst, 0.0, 1e-12);  // rad; observed 2e-15 (the preview sums in another order)
    const FootstepStats s = *a.footstepStats();
    CHECK(s.adjustments == 0);
    CHECK(s.early_touchdowns == 0);
    CHECK(s.late_touchdowns == 0);
    CHECK(s.qp_solves > 100);  // it looked every 10 ms of single support and left the plan alone
}

TEST_CASE("a sensed DCM error moves the landing toward it, within the step box") {
    // the left foot swings over [2.0, 2.8] s (step 1) with the right foot standing at y = −0.0889;
    // from 2.2 s the believed mass centre drifts sideways at ±0.3 m/s, as after a push
    for (double dir : {1.0, -1.0}) {
        const AdaptiveWalkingMotion m = adaptive();
        const Footstep planned = m.plan().steps[1];
        REQUIRE(planned.left);
        walk(m, 2.5, [&](double t, MotionFeedback& in) {
            if (t > 2.2) in.com_world.y() += dir * 0.3 * (t - 2.2);
        });
        const Footstep& now = m.plan().steps[1];
        const double moved = now.to.y() - planned.to.y();
        const FootstepStats s = *m.footstepStats();
        CHECK(s.adjustments >= 1);
        CHECK(s.qp_failures == 0);
        const double stance_y = -0.0889;
        if (dir > 0) {
            CHECK(moved > 0.02);  // outward, by centimetres
            CHECK(now.to.y() <= stance_y + params(FootstepMode::Adaptive).adaptive.max_width_m + 1e-9);
        } else {
            CHECK(moved < -0.01);  // inward, but never across
            CHECK_ABS(now.to.y(), stance_y + params(FootstepMode::Adaptive).adaptive.min_width_m, 1e-9);
        }
        // every later footstep moved with it
        CHECK_ABS(m.plan().steps[2].to.y() - m.initialPlan().steps[2].to.y(), moved, 1e-9);
    }
}

TEST_CASE("an adapted plan stays whole: each step lifts where its foot landed, and the targets never jump") {
    // Six steps; the believed mass centre is thrown 9 cm sideways over the left swing of step 1
    // (2.2-2.5 s) and stays there, so the plan is moved several times. Every later step must start
    // where its foot's step before it lands (or where the foot stands, for its first): the other
    // foot's second step and on included, whose start a move once left behind (the swing foot then
    // jumped by the move at lift-off: 13 cm, 0.27 rad of hip pitch in a tick, in the 20 N·s
    // stance-side trial).
    GroundWalkingParams p = params(FootstepMode::Adaptive);
    p.steps = 6;
    for (double dir : {1.0, -1.0}) {
        CAPTURE(dir);
        const AdaptiveWalkingMotion m = adaptive(p);
        double worst_step = 0;  // the largest change of any joint target in a tick [rad]
        JointTargets before = m.targets(0.0);
        const double end = m.plan().end_s;
        walk(m, end, [&](double t, MotionFeedback& in) {
            in.com_world.y() += dir * 0.3 * (std::clamp(t, 2.2, 2.5) - 2.2);
            if (t <= 0) return;
            // the targets of the tick before, against this tick's (the motion has seen the tick before)
            const JointTargets now = m.targets(t - kTick);
            for (int j = 0; j < kNumJoints; ++j) worst_step = std::max(worst_step, std::abs(now.q[j] - before.q[j]));
            before = now;
        });
        const FootstepStats s = *m.footstepStats();
        REQUIRE(s.adjustments >= 2);
        const FootstepPlan& plan = m.plan();
        REQUIRE(plan.steps.size() >= 5);
        int checked = 0;
        for (std::size_t j = 0; j < plan.steps.size(); ++j) {
            const Footstep& step = plan.steps[j];
            Vector2d start = step.left ? plan.left_start : plan.right_start;
            for (std::size_t k = 0; k < j; ++k)
                if (plan.steps[k].left == step.left) start = plan.steps[k].to;
            CAPTURE(j);
            CHECK_ABS((step.from - start).norm(), 0.0, 1e-12);  // m; exactly the same sums
            ++checked;
        }
        CHECK(checked == int(plan.steps.size()));
        // measured: at most 4.3 mrad a tick (2.4 mrad thrown inward); a lift-off from a stale
        // start moved them by 0.054 and 0.56 rad in one
        CHECK(worst_step < 0.01);
    }
}

TEST_CASE("touchdown from the sole sensors: early, a bounce, and late") {
    const AdaptiveStepSettings a = params(FootstepMode::Adaptive).adaptive;
    SUBCASE("a contact with the foot still high ends the swing there, once it has lasted") {
        const AdaptiveWalkingMotion m = adaptive();
        const Footstep planned = m.plan().steps[1];  // left, [2.0, 2.8]
        walk(m, 2.7, [&](double t, MotionFeedback& in) {
            if (t >= 2.6) in.contact[0] = true, in.sole_load_N[0] = 300;  // at phase 0.75, 17 mm up
        });
        const double landed = 2.6 + a.early_confirm_s;
        CHECK_ABS(m.plan().steps[1].touchdown_s, landed, 1.5 * kTick);  // to the tick
        CHECK(m.footstepStats()->early_touchdowns == 1);
        CHECK_ABS(m.plan().steps[2].lift_s, planned.touchdown_s + 0.2, 1e-12);  // the next lift-off as planned
        // the foot stays where it touched, and settles onto the floor it left
        const Vector3d foot = m.footAt(true, 2.7);
        CHECK_ABS(foot.z(), 0.0, 1e-12);
        CHECK_ABS((foot.head<2>() - m.plan().steps[1].to).norm(), 0.0, 1e-12);
        CHECK(foot.x() < planned.to.x() - 0.005);  // short of the planned landing
    }
    SUBCASE("an early foot is pressed onto its floor no faster than settle_mps") {
        const AdaptiveWalkingMotion m = adaptive();
        walk(m, 2.8, [&](double t, MotionFeedback& in) {
            if (t >= 2.6) in.contact[0] = true, in.sole_load_N[0] = 300;
        });
        const double landed = m.plan().steps[1].touchdown_s;
        const double dz = m.footAt(true, landed).z();  // where it touched, above the floor it left
        REQUIRE(dz > 0.01);
        const double settle = std::max(a.settle_s, dz / a.settle_mps);
        REQUIRE(settle > 1.5 * a.settle_s);  // this one is rate-limited
        double peak = 0;
        for (double t = landed; t < landed + settle + 0.01; t += 1e-4)
            peak = std::max(peak, (m.footAt(true, t).z() - m.footAt(true, t + 1e-4).z()) / 1e-4);
        CHECK_REL(peak, 15.0 / 8.0 * a.settle_mps, 1e-3);  // the quintic smoothstep's steepest slope
        CHECK_ABS(m.footAt(true, landed + 0.5 * settle).z(), 0.5 * dz, 1e-9);
        CHECK_ABS(m.footAt(true, landed + settle).z(), 0.0, 1e-12);
    }
    SUBCASE("a contact shorter than early_confirm_s is a bounce: the swing goes on") {
        const AdaptiveWalkingMotion m = adaptive();
        const Footstep planned = m.plan().steps[1];
        walk(m, 2.7, [&](double t, MotionFeedback& in) {
            if (t >= 2.6 && t < 2.6 + a.early_confirm_s - 2 * kTick) in.contact[0] = true, in.sole_load_N[0] = 300;
        });
        CHECK(m.plan().steps[1].touchdown_s == planned.touchdown_s);
        CHECK(m.footstepStats()->early_touchdowns == 0);
        CHECK(m.footAt(true, 2.7).z() > 0.001);  // still in the air
    }
    SUBCASE("a foot not loaded past late_after_s is lowered on, and the plan waits for it") {
        const AdaptiveWalkingMotion m = adaptive();
        const Footstep planned = m.plan().steps[1];
        const double touch = 2.8 + a.late_after_s + 0.1;  // the floor is found 0.1 s into the reach
        walk(m, 3.3, [&](double t, MotionFeedback& in) {
            if (t >= 2.8 && t < touch) in.contact[0] = false, in.sole_load_N[0] = 0;
        });
        CHECK(m.footstepStats()->late_touchdowns == 1);
        CHECK(m.footstepStats()->reach_limits == 0);
        // lowered at reach_down_mps from late_after_s past the planned touchdown
        const double reach_from = 2.8 + a.late_after_s + kTick;
        CHECK_ABS(m.footAt(true, touch - kTick).z(), -a.reach_down_mps * (touch - kTick - reach_from), 2 * kTick * a.reach_down_mps);
        // the next lift-off waited as long as the foot was late, to a control cycle
        const double waited = m.plan().steps[2].lift_s - (planned.touchdown_s + 0.2);
        CHECK_ABS(waited, touch - (2.8 + a.late_after_s), a.cycle_s + kTick);
        // once it has landed the pelvis is planned for it standing, not for it still lowered on:
        // past the blend onto the replanned path the pelvis puts the mass centre on the plan (a
        // landing that left the plan's samples as they were left it 5.0 mm off)
        double worst = 0;
        for (double t = touch + a.blend_s + 0.02; t < touch + a.blend_s + 0.15; t += kTick) {
            const Vector3d c = massCentre(m.targets(t), m.pelvisPlan(t), 0.0);
            worst = std::max(worst, (c.head<2>() - m.comPlan(t)).norm());
        }
        CHECK_ABS(worst, 0.0, 1e-6);  // m; measured 1.1e-7 (three fixed-point steps per sample)
    }
}

TEST_CASE("swing_tilt_share: a swinging leg undoes the believed pelvis's tilt, the stance leg and the feed-forward do not") {
    GroundWalkingParams p = params(FootstepMode::Adaptive);
    const AdaptiveWalkingMotion level = adaptive(p);
    p.adaptive.swing_tilt_share = 1.0;
    const AdaptiveWalkingMotion undo = adaptive(p);
    const Eigen::Matrix3d rolled = rotZ(0.02) * rotY(0.03) * rotX(-0.05);  // the estimate: rolled right, pitched forward
    const Footstep step = level.plan().steps[1];  // a swing of the left foot, the right foot standing
    REQUIRE(step.left);
    double worst_stance = 0, worst_ends = 0, worst_step = 0, worst_fk = 0, worst_ff = 0, mid_change = 0;
    JointTargets last = undo.targets(0);
    for (double t = -0.05; t <= step.touchdown_s + 0.2; t += kTick) {
        MotionFeedback in;
        in.com_world = level.comPlan(std::max(t, 0.0));
        for (int f = 0; f < 2; ++f) {
            in.contact[f] = plannedContact(level.plan(), f == 0, std::max(t, 0.0));
            in.sole_load_N[f] = in.contact[f] ? 400 : 0;
        }
        in.pelvis_orientation = rolled;
        MotionAnnotation out;
        level.observe(t, in, out);
        undo.observe(t, in, out);
        const JointTargets a = level.targets(t), b = undo.targets(t);
        const double phase = (t - step.lift_s) / (step.touchdown_s - step.lift_s);
        if (phase >= 0 && phase <= 1)  // the right foot stands through this swing
            for (int i = kJointsPerLeg; i < kNumJoints; ++i) worst_stance = std::max(worst_stance, std::abs(a.q[i] - b.q[i]));
        if (t > 0) for (int i = 0; i < kNumJoints; ++i) worst_step = std::max(worst_step, std::abs(b.q[i] - last.q[i]));
        last = b;
        if (phase < 0.002 || phase > 0.998)
            for (int i = 0; i < kJointsPerLeg; ++i) worst_ends = std::max(worst_ends, std::abs(a.q[i] - b.q[i]));
        if (std::abs(phase - 0.5) < 0.01) {  // mid-swing, all of the share: the foot where the level leg puts it
            LegAngles qa{}, qb{};
            for (int i = 0; i < kJointsPerLeg; ++i) qa[i] = a.q[i], qb[i] = b.q[i];
            const Eigen::Matrix3d tilt = tiltOf(rolled, std::sin(M_PI * phase));
            const FootPose fa = legForwardKinematics(adaptiveLeg(0.0889), qa), fb = legForwardKinematics(adaptiveLeg(0.0889), qb);
            worst_fk = std::max(worst_fk, (tilt * fb.ankle - fa.ankle).norm());
            mid_change = std::max(mid_change, std::abs(b.q[1] - a.q[1]));
            const PlannedMotion pa = *level.planned(t, a), pb = *undo.planned(t, b);
            for (int i = 0; i < kNumJoints; ++i) worst_ff = std::max(worst_ff, std::abs(pa.accel[i] - pb.accel[i]));
        }
    }
    CHECK(worst_stance == 0.0);             // the standing leg is the level pelvis's, bit for bit (the other feet's swings undo it too)
    CHECK_ABS(worst_ends, 0.0, 1e-3);       // rad: at lift-off and touchdown the share is sin(π·phase) ≈ 0
    CHECK_ABS(worst_fk, 0.0, 1e-9);         // m: the swing foot where the plan has it in the world
    CHECK(mid_change > 0.03);               // rad: the hip roll takes the 0.05 rad roll (not a rounding)
    CHECK(worst_ff == 0.0);                 // the feed-forward is the plan's own
    CHECK(worst_step < 5e-3);               // rad a tick: the targets never jump
}

TEST_CASE("swing_tilt_share after an early touchdown: the share the swing had is let go over swing_tilt_fade_s, not dropped") {
    GroundWalkingParams p = params(FootstepMode::Adaptive);
    const AdaptiveWalkingMotion level = adaptive(p);
    p.adaptive.swing_tilt_share = 1.0;
    const AdaptiveWalkingMotion undo = adaptive(p);
    const Eigen::Matrix3d rolled = rotY(0.06) * rotX(-0.08);  // pitched forward, rolled right
    const double contact = 2.6;  // the left swing [2.0, 2.8] meets the floor at phase 0.75
    const double fade = p.adaptive.swing_tilt_fade_s;
    double worst_step = 0, held = 0, after_fade = 0, landed_at = -1;
    JointTargets last = undo.targets(0);
    for (double t = -0.05; t <= 3.1; t += kTick) {
        MotionFeedback in;
        in.com_world = level.comPlan(std::max(t, 0.0));
        for (int f = 0; f < 2; ++f) {
            in.contact[f] = plannedContact(level.plan(), f == 0, std::max(t, 0.0));
            in.sole_load_N[f] = in.contact[f] ? 400 : 0;
        }
        if (t >= contact) in.contact[0] = true, in.sole_load_N[0] = 300;
        in.pelvis_orientation = rolled;
        MotionAnnotation out;
        level.observe(t, in, out);
        undo.observe(t, in, out);
        if (landed_at < 0 && undo.footstepStats()->early_touchdowns == 1) landed_at = t;
        const JointTargets a = level.targets(t), b = undo.targets(t);
        if (t > 0) for (int i = 0; i < kNumJoints; ++i) worst_step = std::max(worst_step, std::abs(b.q[i] - last.q[i]));
        last = b;
        double d = 0;
        for (int i = 0; i < kJointsPerLeg; ++i) d = std::max(d, std::abs(a.q[i] - b.q[i]));
        if (landed_at > 0 && t < landed_at + 2 * kTick) held = std::max(held, d);
        if (landed_at > 0 && t > landed_at + fade + kTick && t < 3.0) after_fade = std::max(after_fade, d);
    }
    REQUIRE(landed_at > 0);
    REQUIRE(undo.plan().steps[1].touchdown_s < 2.7);  // the swing did end early
    CHECK(held > 0.03);              // rad: at the landing the leg still undoes most of the tilt (sin(0.75π)·0.08 ≈ 0.057 in roll)
    CHECK(after_fade == 0.0);        // once let go, the landed leg is the level walk's, bit for bit
    CHECK(worst_step < 5e-3);        // rad a tick: dropped at once, the old code stepped 0.05 rad here
}

TEST_CASE("follow_floor: a floor found above the sole on time rises with the pelvis, over the pelvis's rise, not in settle_s") {
    GroundWalkingParams p = params(FootstepMode::Adaptive);
    p.adaptive.follow_floor = true;
    const AdaptiveWalkingMotion m = adaptive(p);
    const double up = 0.02;  // the left ankle believed 2 cm higher than standing from its landing on (a 2 cm step)
    walk(m, 3.6, [&](double t, MotionFeedback& in) {
        if (t >= 2.8) in.ankle_z[0] = up;
    });
    const double ds = p.double_support_fraction * p.step_period_s, rise = ds + 0.5 * (p.step_period_s - ds);
    // landed at the first tick from the planned touchdown (2.8 s) on: the tolerances are 1.5 ticks
    // of the quintic smoothstep's steepest slope, 15/8 · 2 cm / rise
    const double land = m.plan().steps[1].touchdown_s, tol = 1.5 * kTick * 15.0 / 8.0 * up / rise;
    CHECK_ABS(m.footAt(true, land + 0.5 * rise).z(), 0.5 * up, tol);  // half way at half the rise
    CHECK_ABS(m.pelvisPlan(land + 0.5 * rise).z() - m.pelvisPlan(0).z(), 0.5 * up, tol);  // with the pelvis
    CHECK_ABS(m.footAt(true, land + rise + 2 * kTick).z(), up, 1e-12);
    // raised in settle_s (50 ms) as before, the sole would be all the way up by 0.1 s
    CHECK(m.footAt(true, land + 0.1).z() < 0.25 * up);
}
