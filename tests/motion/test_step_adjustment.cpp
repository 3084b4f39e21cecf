// The step adjustment QP against the linear inverted pendulum's closed forms: a periodic gait's
// DCM offsets reproduce themselves step after step, a DCM on the plan gets the plan, an offset
// DCM with loose bounds gets the weighted least-squares answer of the Lagrange conditions, and
// with the reach bound active the QP's cost is a scan over the step time's best.
#include "hydroleg/motion/step_adjustment.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {
const double kOmega = std::sqrt(9.81 / 0.8);  // a 0.8 m pendulum [1/s]

/// The DCM T after a step began with the CoP at p and the DCM at ξ0: p + (ξ0 − p)·e^(ωT).
Eigen::Vector2d dcmAfter(const Eigen::Vector2d& xi0, const Eigen::Vector2d& p, double T) {
    return p + (xi0 - p) * std::exp(kOmega * T);
}

StepAdjustmentInput walkingRightStance() {
    // the right foot stands at (0, −0.09); the left is to land 0.25 m ahead at y = +0.09 in 0.6 s
    StepAdjustmentInput in;
    in.omega = kOmega;
    in.stance = Eigen::Vector2d(0, -0.09);
    in.step_nominal = Eigen::Vector2d(0.25, 0.09);
    in.remaining_nominal_s = 0.6;
    in.offset_nominal = nominalDcmOffset(0.25, 0.18, 0.6, kOmega, true);
    in.remaining_min_s = 0.2;
    in.remaining_max_s = 1.0;
    return in;
}
}  // namespace

TEST_CASE("a periodic gait's DCM offsets: each touchdown's offset, carried by the pendulum over one step, is the next's") {
    const double L = 0.25, W = 0.18, T = 0.6;
    Eigen::Vector2d p(0, -W / 2);                                  // right stance
    Eigen::Vector2d xi = p + nominalDcmOffset(L, W, T, kOmega, false);  // its touchdown offset
    for (int k = 0; k < 6; ++k) {
        const bool next_left = k % 2 == 0;
        const Eigen::Vector2d u = p + Eigen::Vector2d(L, next_left ? W : -W);
        xi = dcmAfter(xi, p, T);
        CHECK_ABS((xi - u - nominalDcmOffset(L, W, T, kOmega, next_left)).norm(), 0.0, 1e-12);
        p = u;
    }
}

TEST_CASE("adjustStep: a DCM on the plan gets the planned step, timing and offset") {
    StepAdjustmentInput in = walkingRightStance();
    // the DCM now that lands on u_nom + b_nom at T_nom
    in.dcm = in.stance + (in.step_nominal + in.offset_nominal - in.stance) * std::exp(-kOmega * in.remaining_nominal_s);
    const StepAdjustment s = adjustStep(in);
    REQUIRE(s.status == QpStatus::Solved);
    CHECK_ABS((s.step - in.step_nominal).norm(), 0.0, 1e-12);
    CHECK_ABS(s.remaining_s, 0.6, 1e-12);
    CHECK_ABS((s.offset - in.offset_nominal).norm(), 0.0, 1e-12);
    CHECK_ABS(s.cost, 0.0, 1e-12);
}

TEST_CASE("adjustStep: off the plan with loose bounds, the Lagrange conditions' weighted least squares") {
    StepAdjustmentInput in = walkingRightStance();
    in.dcm = Eigen::Vector2d(0.02, -0.03);  // pushed forward and to the left
    in.remaining_min_s = 0.0;
    in.remaining_max_s = 3.0;
    const StepAdjustment s = adjustStep(in);
    REQUIRE(s.status == QpStatus::Solved);
    // v = (u, τ, b), W = diag(α, α, β, γ, γ), M·v = p with M = [I, −(ξ − p), I]:
    // v = v0 + W⁻¹Mᵀ(M W⁻¹ Mᵀ)⁻¹(p − M·v0)
    const StepAdjustmentWeights& w = in.weights;
    Eigen::VectorXd v0(5), Winv(5);
    v0 << in.step_nominal, std::exp(kOmega * 0.6), in.offset_nominal;
    Winv << 1 / w.step, 1 / w.step, 1 / w.timing, 1 / w.offset, 1 / w.offset;
    const Eigen::Vector2d d = in.dcm - in.stance;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2, 5);
    M << 1, 0, -d.x(), 1, 0,  //
        0, 1, -d.y(), 0, 1;
    const Eigen::MatrixXd MW = M * Winv.asDiagonal();
    const Eigen::VectorXd v = v0 + MW.transpose() * (MW * M.transpose()).ldlt().solve(in.stance - M * v0);
    CHECK_ABS((s.step - v.head<2>()).norm(), 0.0, 1e-12);
    CHECK_ABS(s.remaining_s, std::log(v[2]) / kOmega, 1e-12);
    CHECK_ABS((s.offset - v.tail<2>()).norm(), 0.0, 1e-12);
    // and the pendulum lands where it said: ξ(T) = u + b
    CHECK_ABS((dcmAfter(in.dcm, in.stance, s.remaining_s) - s.step - s.offset).norm(), 0.0, 1e-12);
}

TEST_CASE("adjustStep: pushed forward past the reach, the step stops at it and the step comes sooner, as a scan over T finds") {
    StepAdjustmentInput in = walkingRightStance();
    in.dcm = Eigen::Vector2d(0.15, -0.06);  // a forward push
    in.step_hi = Eigen::Vector2d(0.40, 0.30);
    in.step_lo = Eigen::Vector2d(-0.2, 0.0);  // the left foot never crosses to the right
    const StepAdjustment s = adjustStep(in);
    REQUIRE(s.status == QpStatus::Solved);
    CHECK_ABS(s.step.x(), 0.40, 1e-12);  // at the reach
    CHECK(s.remaining_s < 0.6);           // sooner than planned
    CHECK_ABS((dcmAfter(in.dcm, in.stance, s.remaining_s) - s.step - s.offset).norm(), 0.0, 1e-12);
    // for a fixed τ the best u, b per axis: u = clamp((α·u0 + γ·(c − b0)) / (α + γ)), b = c − u, c = p + (ξ − p)·τ
    const StepAdjustmentWeights& w = in.weights;
    const double tau_nom = std::exp(kOmega * 0.6);
    auto costAt = [&](double tau) {
        double cost = w.timing * (tau - tau_nom) * (tau - tau_nom);
        for (int a = 0; a < 2; ++a) {
            const double c = in.stance[a] + (in.dcm[a] - in.stance[a]) * tau;
            const double u = std::clamp((w.step * in.step_nominal[a] + w.offset * (c - in.offset_nominal[a])) / (w.step + w.offset),
                                        in.step_lo[a], in.step_hi[a]);
            cost += w.step * (u - in.step_nominal[a]) * (u - in.step_nominal[a]) +
                    w.offset * (c - u - in.offset_nominal[a]) * (c - u - in.offset_nominal[a]);
        }
        return cost;
    };
    double best = 1e300;
    for (double T = 0.2; T <= 1.0; T += 1e-5) best = std::min(best, costAt(std::exp(kOmega * T)));
    CHECK(s.cost <= best + 1e-9);           // no τ of the scan does better
    CHECK_REL(s.cost, costAt(std::exp(kOmega * s.remaining_s)), 1e-9);  // and its cost is the scan's at its T
    CHECK(s.cost > best - 1e-6 * (1 + best));  // within the scan's resolution of its best
}

namespace {
/// A point-foot pendulum walking 0.25 m steps 0.18 m wide at 0.6 s, its DCM pushed by `push_mps`
/// (a velocity change, y) 0.3 s into the first step; the next footstep and the step's end chosen
/// by adjustStep every 1 ms tick (`adapt`), or kept as planned. Returns each touchdown's DCM
/// offset error |ξ − u − b_nom| [m], for `steps` steps.
std::vector<double> walkWithPush(double push_mps, bool adapt, int steps, double reach_y = 0.45) {
    const double L = 0.25, W = 0.18, T = 0.6, dt = 1e-3;
    Eigen::Vector2d p(0, -W / 2);
    Eigen::Vector2d xi = p + nominalDcmOffset(L, W, T, kOmega, false);
    bool next_left = true;
    double t_step = 0;
    bool pushed = false;
    std::vector<double> errors;
    while (int(errors.size()) < steps) {
        StepAdjustmentInput in;
        in.omega = kOmega;
        in.dcm = xi;
        in.stance = p;
        in.step_nominal = p + Eigen::Vector2d(L, next_left ? W : -W);
        in.remaining_nominal_s = std::max(0.0, T - t_step);
        in.offset_nominal = nominalDcmOffset(L, W, T, kOmega, next_left);
        // no crossing: the swing foot lands at least 0.1 m to its own side, within reach
        in.step_lo = Eigen::Vector2d(p.x() - 0.5, next_left ? p.y() + 0.1 : p.y() - reach_y);
        in.step_hi = Eigen::Vector2d(p.x() + 0.5, next_left ? p.y() + reach_y : p.y() - 0.1);
        in.remaining_min_s = std::max(0.0, 0.25 - t_step);
        in.remaining_max_s = std::max(in.remaining_min_s, 1.0 - t_step);
        StepAdjustment s;
        if (adapt) {
            s = adjustStep(in);
            REQUIRE(s.status == QpStatus::Solved);
        } else {
            s.step = in.step_nominal;
            s.remaining_s = in.remaining_nominal_s;
        }
        const double h = std::min(dt, s.remaining_s);
        xi = dcmAfter(xi, p, h);  // the CoP at the stance foot over the tick
        t_step += h;
        if (!pushed && errors.empty() && t_step >= 0.3 - 1e-12) {
            xi.y() += push_mps / kOmega;  // Δċ = Δv, so Δξ = Δv / ω
            pushed = true;
        }
        if (s.remaining_s <= dt + 1e-12) {  // touchdown
            errors.push_back((xi - s.step - in.offset_nominal).norm());
            p = s.step;
            next_left = !next_left;
            t_step = 0;
        }
    }
    return errors;
}
}  // namespace

TEST_CASE("a point-foot pendulum pushed 0.5 m/s sideways: with fixed steps its error grows by e^(ωT) a step, adapted, it is caught") {
    // fixed steps: the linear pendulum carries the push's offset, grown over the rest of the
    // first step, and multiplies it by e^(ωT) at every step after
    const std::vector<double> fixed = walkWithPush(0.5, false, 4);
    CHECK_REL(fixed[0], 0.5 / kOmega * std::exp(kOmega * 0.3), 1e-9);
    for (int k = 1; k < 4; ++k) CHECK_REL(fixed[k] / fixed[k - 1], std::exp(kOmega * 0.6), 1e-9);
    // undisturbed, the adapted walk is the plan
    for (double e : walkWithPush(0.0, true, 4)) CHECK_ABS(e, 0.0, 1e-9);
    // adapted: the first touchdown already takes most of it, and it dies out
    const std::vector<double> adapted = walkWithPush(0.5, true, 6);
    CAPTURE(adapted[0]);
    CAPTURE(adapted[5]);
    CHECK(adapted[0] < 0.02);   // observed 6.9 mm, against the fixed steps' 0.41 m
    CHECK(adapted[1] < 1e-3);   // observed 0.056 mm
    CHECK(adapted[5] < 1e-9);   // observed 2.5e-13 m
}
