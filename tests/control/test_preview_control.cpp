// ZMP preview control on the cart-table model: the discrete Riccati solution against the
// Riccati difference equation iterated to its limit, the preview gains' decay, and the planned
// ZMP following a walk's reference within 10 mm once the preview is full.
#include "hydroleg/control/preview_control.h"
#include "hydroleg/motion/walking_pattern.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

TEST_CASE("the discrete Riccati solution is the limit of the Riccati difference equation") {
    const CartTable m = cartTable(0.8, 9.81, 0.005);
    const Eigen::Matrix3d Q = m.C.transpose() * 1.0 * m.C;
    const double R = 1e-6;
    const DiscreteRiccati d = solveDiscreteRiccati(m.A, m.B, Q, R);
    CHECK(d.relative_residual < 1e-9);
    // the plain backward recursion P ← Q + AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA from P = Q
    Eigen::Matrix3d P = Q;
    for (int k = 0; k < 200000; ++k) {
        const double s = R + m.B.dot(P * m.B);
        P = Q + m.A.transpose() * P * m.A - (m.A.transpose() * P * m.B) * (m.B.transpose() * P * m.A) / s;
    }
    CHECK((P - d.P).norm() / P.norm() < 1e-6);
    // the closed loop is stable
    const double s = R + m.B.dot(d.P * m.B);
    const Eigen::RowVector3d K = (m.B.transpose() * d.P * m.A) / s;
    const Eigen::Matrix3d Ac = m.A - m.B * K;
    for (const auto& l : Ac.eigenvalues()) CHECK(std::abs(l) < 1.0);
}

TEST_CASE("Kajita's weights: the preview gains decay over a 1.6 s window") {
    const CartTable m = cartTable(0.8, 9.81, 0.005);
    const PreviewGains g = previewGains(m, 1.0, 1e-6, 320);
    REQUIRE(g.f.size() == 320);
    double peak = 0;
    for (double f : g.f) peak = std::max(peak, std::abs(f));
    CHECK(std::abs(g.f.back()) < 0.01 * peak);     // negligible at the window's end
    CHECK(std::abs(g.f[100]) < 0.5 * peak);        // and decaying well inside it
    CHECK(g.relative_residual < 1e-9);
}

TEST_CASE("on the cart-table model the planned ZMP follows a walk's reference within 10 mm") {
    GroundWalkingParams p;
    const FootstepPlan plan = planFootsteps(p, Eigen::Vector2d(0, 0.089), Eigen::Vector2d(0, -0.089), 0.05);
    const double T = 0.005;
    const CartTable m = cartTable(0.79, 9.81, T);
    const int preview = int(std::lround(p.preview_s / T));  // 2.0 s
    const PreviewGains g = previewGains(m, p.q_error, p.r_jerk, preview);
    std::vector<double> rx, ry;
    const int n = int(plan.end_s / T) + preview;
    for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d r = zmpReference(plan, k * T);
        rx.push_back(r.x());
        ry.push_back(r.y());
    }
    const auto x = planCartTable(m, g, rx), y = planCartTable(m, g, ry);
    double worst = 0;
    // from the first full preview window to the walk's end (observed 9.2 mm, at the last double
    // support where the mass centre must stop; with Kajita's 1.6 s window 21 mm)
    for (int k = preview; k < n - preview; ++k)
        worst = std::max(worst, std::hypot(m.C.dot(x[k]) - rx[k], m.C.dot(y[k]) - ry[k]));
    CHECK(worst < 0.010);
    // the mass centre ends standing between the final feet
    CHECK(std::abs(x[n - preview](1)) < 1e-3);
    CHECK(std::abs(y[n - preview](0) - ry.back()) < 2e-3);
}
