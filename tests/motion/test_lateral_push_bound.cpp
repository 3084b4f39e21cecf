// The stance-side push bound's closed forms against the linear inverted pendulum integrated step
// by step (the mass centre, not the DCM: c̈ = ω²(c − p) + F/M, RK4 at 0.1 ms), its push
// bisected to survive or fall. And the figures docs/robustness.md quotes for the shipped walk.
#include "hydroleg/motion/lateral_push_bound.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace hydroleg;

namespace {

/// The shipped adaptive walk pushed at mid right stance (5.94 s): ω from its plan's mass-centre
/// height 0.7908 m (AdaptiveWalkingMotion::omega()), M the URDF's 80.0 kg, the sole 0.10 m wide
/// (summary.json's sole_width_m), and the undisturbed walk's true DCM at 5.94 s, 0.0286 m inside
/// the right sole's centre (trajectory.csv's com_y and its rate, `hydroleg run
/// scenarios/walking_adaptive.yaml`).
LateralPushCase shippedWalk() {
    LateralPushCase c;
    c.omega = std::sqrt(9.81 / 0.7908);
    c.mass_kg = 80.0;
    c.push_s = 0.1;
    c.half_width_m = 0.05;
    c.dcm_at_push_m = -0.0286;
    return c;
}

/// The walk's own keys: the swing foot lands 0.12 s after the push at the earliest
/// (motion.adaptive.min_remaining_s) with no double support, at min_width_m 0.14 from the
/// stance foot; the step out goes at most max_width_m 0.45 from it.
CrossStep shippedCrossStep(double swing_s) {
    return CrossStep{0.12, swing_s, 0.14, 0.45};
}

struct State {
    double c, v;
};

/// RK4 of c̈ = ω²(c − p(t)) + F(t)/M from t0 to t1, p and F constant over it.
State integrate(const LateralPushCase& k, State s, double span_s, double p, double force_N) {
    const double h = 1e-4;
    const int n = int(std::ceil(span_s / h - 1e-9));
    const double dt = span_s / n, w2 = k.omega * k.omega;
    auto acc = [&](double c) { return w2 * (c - p) + force_N / k.mass_kg; };
    for (int i = 0; i < n; ++i) {
        const double k1c = s.v, k1v = acc(s.c);
        const double k2c = s.v + 0.5 * dt * k1v, k2v = acc(s.c + 0.5 * dt * k1c);
        const double k3c = s.v + 0.5 * dt * k2v, k3v = acc(s.c + 0.5 * dt * k2c);
        const double k4c = s.v + dt * k3v, k4v = acc(s.c + dt * k3c);
        s.c += dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c);
        s.v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    return s;
}

/// A pendulum at rest at ξ0 (c = ξ0, ċ = 0) pushed by J over d with p at the outer edge h.
State pushed(const LateralPushCase& k, double J) {
    return integrate(k, State{k.dcm_at_push_m, 0.0}, k.push_s, k.half_width_m, J / k.push_s);
}

/// The ankle alone: p held at the edge for 3 s more; survived if the mass centre is back inside.
bool ankleSurvives(const LateralPushCase& k, double J) {
    return integrate(k, pushed(k, J), 3.0, k.half_width_m, 0).c < k.half_width_m;
}

/// The cross step: p at the edge until the stance foot lifts, then at the landed foot's inner
/// edge for the swing; caught if the mass centre's DCM is inside the new sole's outer edge.
bool crossStepCatches(const LateralPushCase& k, const CrossStep& s, double J) {
    State st = integrate(k, pushed(k, J), s.lift_after_push_s, k.half_width_m, 0);
    st = integrate(k, st, s.swing_s, -s.min_width_m + k.half_width_m, 0);
    const double landed_edge = -s.min_width_m + s.max_width_m + k.half_width_m;
    return st.c + st.v / k.omega <= landed_edge;
}

/// A step toward the push: p at the stance sole's edge until the landing; caught if the DCM is
/// then inside the landed sole's far edge.
bool stepCatches(const LateralPushCase& k, double landing_after_push_s, double reach_m, double J) {
    const State st = integrate(k, pushed(k, J), landing_after_push_s, k.half_width_m, 0);
    return st.c + st.v / k.omega <= reach_m + k.half_width_m;
}

double bisect(const std::function<bool(double)>& survives) {
    double lo = -200, hi = 200;  // [N·s]
    REQUIRE(survives(lo));
    REQUIRE(!survives(hi));
    for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        (survives(m) ? lo : hi) = m;
    }
    return lo;
}

}  // namespace

TEST_CASE("lateral push bound: the ankle's closed form is where the integrated pendulum stops coming back") {
    for (const double xi0 : {-0.0286, 0.0, 0.03}) {
        for (const double d : {0.02, 0.1, 0.3}) {
            LateralPushCase k = shippedWalk();
            k.dcm_at_push_m = xi0;
            k.push_s = d;
            CAPTURE(xi0);
            CAPTURE(d);
            CHECK_REL(ankleImpulseBound(k), bisect([&](double J) { return ankleSurvives(k, J); }), 1e-8);
        }
    }
    // an impulse: the velocity change that puts the DCM on the edge, M·ω·(h − ξ0)
    LateralPushCase k = shippedWalk();
    k.push_s = 1e-6;
    CHECK_REL(ankleImpulseBound(k), k.mass_kg * k.omega * (k.half_width_m - k.dcm_at_push_m), 2e-5);
}

TEST_CASE("lateral push bound: the cross step's closed form against the integrated pendulum") {
    const LateralPushCase k = shippedWalk();
    for (const CrossStep& s : {CrossStep{0.12, 0.45, 0.14, 0.45}, CrossStep{0.08, 0.30, 0.10, 0.45},
                               CrossStep{0.0, 0.2, 0.12, 0.40}, CrossStep{0.3, 0.25, 0.14, 0.45}}) {
        CAPTURE(s.lift_after_push_s);
        CAPTURE(s.swing_s);
        const double numeric = bisect([&](double J) { return crossStepCatches(k, s, J); });
        CHECK_REL(crossStepImpulseBound(k, s), numeric, 1e-8);
        CHECK(stanceSidePushBound(k, s) >= ankleImpulseBound(k));
    }
}

TEST_CASE("lateral push bound: a step out slower than ln(w_max / w_min) / ω adds nothing to the ankle") {
    const LateralPushCase k = shippedWalk();
    const double limit = crossStepSwingLimit(k.omega, 0.14, 0.45);
    CHECK_REL(crossStepImpulseBound(k, shippedCrossStep(limit)), ankleImpulseBound(k), 1e-12);
    CHECK(crossStepImpulseBound(k, shippedCrossStep(limit - 0.01)) > ankleImpulseBound(k));
    CHECK(crossStepImpulseBound(k, shippedCrossStep(limit + 0.01)) < ankleImpulseBound(k));
    CHECK(stanceSidePushBound(k, shippedCrossStep(0.45)) == ankleImpulseBound(k));
    CHECK_THROWS_AS(crossStepSwingLimit(0, 0.14, 0.45), std::invalid_argument);
    LateralPushCase outside = k;
    outside.dcm_at_push_m = 0.06;  // already past the edge
    CHECK_THROWS_AS(ankleImpulseBound(outside), std::invalid_argument);
}

TEST_CASE("lateral push bound: the figures docs/robustness.md quotes for the shipped walk") {
    // each against the integrated pendulum, not the closed form: 26.3 N·s for the ankle, the
    // swing limit 0.331 s (min_swing_s is 0.45, which catches 18.9 N·s), 35.0 N·s for a 0.30 s step out
    // at a 0.10 m least width, and the 32 N·s goal first reached by a 0.265 s step out at the
    // walk's own widths (0.283 s if the swing foot is down 0.02 s after the push)
    const LateralPushCase k = shippedWalk();
    CHECK_REL(bisect([&](double J) { return ankleSurvives(k, J); }), 26.27, 2e-3);
    CHECK_REL(crossStepSwingLimit(k.omega, 0.14, 0.45), 0.3314, 2e-3);
    const CrossStep fast{0.12, 0.30, 0.10, 0.45};
    CHECK_REL(bisect([&](double J) { return crossStepCatches(k, fast, J); }), 34.97, 2e-3);
    CHECK_REL(bisect([&](double J) { return crossStepCatches(k, shippedCrossStep(0.265), J); }), 32.0, 3e-3);
    // an answer during the push, the swing foot down 0.02 s after it: still a 0.283 s step out
    const CrossStep soonest{0.02, 0.283, 0.14, 0.45};
    CHECK_REL(bisect([&](double J) { return crossStepCatches(k, soonest, J); }), 32.0, 3e-3);
    CHECK_REL(bisect([&](double J) { return crossStepCatches(k, shippedCrossStep(0.45), J); }), 18.92, 2e-3);
}

TEST_CASE("lateral push bound: a step toward the push, its closed form against the integrated pendulum") {
    for (const double L : {0.0, 0.12, 0.3}) {
        for (const double reach : {0.25, 0.45}) {
            LateralPushCase k = shippedWalk();
            k.dcm_at_push_m = 0.0286;  // toward the swing foot, the DCM is 0.0286 m on the push's side
            CAPTURE(L);
            CAPTURE(reach);
            CHECK_REL(steppingImpulseBound(k, L, reach), bisect([&](double J) { return stepCatches(k, L, reach, J); }), 1e-8);
        }
    }
    CHECK_THROWS_AS(steppingImpulseBound(shippedWalk(), -0.1, 0.4), std::invalid_argument);
}

TEST_CASE("lateral push bound: the stepping figures docs/robustness.md quotes for the shipped walk") {
    // toward the swing foot (max_width_m 0.45 from the stance sole), landing at the earliest
    // (0.12 s) or at the plan's touchdown (6.34 s, 0.30 s after the push); forward and back with
    // the sole's half length 0.15 m, the DCM 3.7 mm ahead of the stance sole's centre at 5.94 s
    // (trajectory.csv's com_x and its rate), max_forward_m 0.40 and max_backward_m 0.25
    LateralPushCase side = shippedWalk();
    side.dcm_at_push_m = 0.0286;
    LateralPushCase fwd = shippedWalk(), back = shippedWalk();
    fwd.half_width_m = back.half_width_m = 0.15;
    fwd.dcm_at_push_m = 0.0037;
    back.dcm_at_push_m = -0.0037;
    const auto numeric = [](const LateralPushCase& k, double L, double reach) {
        return bisect([&](double J) { return stepCatches(k, L, reach, J); });
    };
    CHECK_REL(numeric(side, 0.12, 0.45), 76.5, 2e-3);
    CHECK_REL(numeric(side, 0.30, 0.45), 43.9, 2e-3);
    CHECK_REL(numeric(fwd, 0.12, 0.40), 110.5, 2e-3);
    CHECK_REL(numeric(fwd, 0.30, 0.40), 81.6, 2e-3);
    CHECK_REL(numeric(back, 0.12, 0.25), 89.9, 2e-3);
    CHECK_REL(numeric(back, 0.30, 0.25), 71.8, 2e-3);
}
