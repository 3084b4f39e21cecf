// The Riccati solver against closed forms, its own residual, and the paper's joint models.
#include "hydroleg/control/lqr.h"
#include "hydroleg/control/zoh.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;
using Eigen::MatrixXd;

namespace {
MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }

// The paper's five joint models, eq. (1) and (4).
std::vector<std::pair<MatrixXd, MatrixXd>> paperModels() {
    auto model = [](double k, double d, double inv_i, double a, double b, double c) {
        MatrixXd A(3, 3), B(3, 1);
        A << 0, 1, 0, k, d, inv_i, 0, a, b;
        B << 0, 0, c;
        return std::make_pair(A, B);
    };
    return {model(-14.2, -0.98, 0.22, -4441.3, -14.14, 1.97),
            model(0, -31.44, 7.06, -4441.3, -14.14, 1.97),
            model(-45.42, -13.833, 3.11, -4441.3, -14.14, 1.97),
            model(-98.1, -218.65, 49.14, -3078.9, -4.43, 1.44),
            model(0, -64.54, 14.5, -3078.9, -4.43, 1.44)};
}

MatrixXd paperQ() { return Eigen::Vector3d(1e10, 1e6, 1e4).asDiagonal(); }
}  // namespace

TEST_CASE("scalar LQR matches the closed form P = r(a + sqrt(a^2 + b^2 q/r))/b^2") {
    const double a = 0.7, b = 2.0, q = 3.0, r = 0.5;
    const LqrResult res = solveLqr(m1(a), m1(b), m1(q), m1(r));
    const double P = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    CHECK_REL(res.P(0, 0), P, 1e-12);
    CHECK_REL(res.K(0, 0), b * P / r, 1e-12);
    CHECK(res.poles(0).real() == doctest::Approx(-std::sqrt(a * a + b * b * q / r)));
}

TEST_CASE("double integrator with Q = I, R = 1 gives K = [1, sqrt(3)]") {
    MatrixXd A(2, 2), B(2, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    const LqrResult res = solveLqr(A, B, MatrixXd::Identity(2, 2), m1(1));
    CHECK_REL(res.K(0, 0), 1.0, 1e-12);
    CHECK_REL(res.K(0, 1), std::sqrt(3.0), 1e-12);
}

TEST_CASE("paper joint models: Riccati residual below 1e-12 and a stable closed loop") {
    for (const auto& [A, B] : paperModels()) {
        const LqrResult res = solveLqr(A, B, paperQ(), m1(0.1));
        CHECK(res.relative_residual < 1e-12);
        CHECK(riccatiResidual(A, B, paperQ(), m1(0.1), res.P).norm() / paperQ().norm() < 1e-12);
        CHECK(res.poles.real().maxCoeff() < 0);
        // P is symmetric positive definite and K = R⁻¹B'P.
        CHECK((res.P - res.P.transpose()).norm() <= 1e-12 * res.P.norm());
        CHECK(Eigen::SelfAdjointEigenSolver<MatrixXd>(res.P).eigenvalues().minCoeff() > 0);
        CHECK((res.K - B.transpose() * res.P / 0.1).norm() <= 1e-9 * res.K.norm());
    }
}

TEST_CASE("hip pitch/roll LQR: k1 = 2.96e5 and the large k2 the design brief warns of") {
    const auto [A, B] = paperModels()[0];
    const LqrResult res = solveLqr(A, B, paperQ(), m1(0.1));
    CHECK_REL(res.K(0, 0), 295880.742, 1e-6);
    CHECK_REL(res.K(0, 1), 26223.005, 1e-6);
    CHECK_REL(res.K(0, 2), 318.2581, 1e-6);
}

TEST_CASE("Lyapunov solver satisfies A'X + XA + C = 0") {
    MatrixXd A(3, 3);
    A << -1, 2, 0, 0, -3, 1, 0.5, 0, -2;
    const MatrixXd C = Eigen::Vector3d(1, 2, 3).asDiagonal();
    const MatrixXd X = solveLyapunov(A, C);
    CHECK((A.transpose() * X + X * A + C).norm() < 1e-12);
}

TEST_CASE("bad LQR inputs are rejected") {
    MatrixXd A = MatrixXd::Identity(2, 2), B(2, 1);
    B << 0, 1;
    CHECK_THROWS_WITH_AS(solveLqr(A, MatrixXd::Ones(3, 1), MatrixXd::Identity(2, 2), m1(1)),
                         "LQR: B must have 2 rows (got 3)", std::invalid_argument);
    CHECK_THROWS_WITH_AS(solveLqr(A, B, MatrixXd::Identity(2, 2), m1(0)),
                         "LQR: R must be positive definite", std::invalid_argument);
    // x1 unstable and unreachable from u: no stabilising solution exists.
    MatrixXd A2(2, 2);
    A2 << 1, 0, 0, -1;
    CHECK_THROWS_AS(solveLqr(A2, B, MatrixXd::Identity(2, 2), m1(1)), std::runtime_error);
}

TEST_CASE("discrete LQR: the scalar DARE's closed form") {
    // b²p² + (r − a²r − q·b²)·p − q·r = 0, its positive root
    for (const auto& [a, b, q, r] : std::vector<std::array<double, 4>>{{0.9, 0.5, 2.0, 1.0}, {1.2, 0.1, 1e4, 0.1}, {-1.5, 2.0, 1.0, 3.0}}) {
        const double B = r - a * a * r - q * b * b;
        const double p = (-B + std::sqrt(B * B + 4 * b * b * q * r)) / (2 * b * b);
        const DlqrResult res = solveDlqr(m1(a), m1(b), m1(q), m1(r));
        CHECK_REL(res.P(0, 0), p, 2e-15);  // observed 1.3e-16
        CHECK_REL(res.K(0, 0), a * b * p / (r + b * b * p), 2e-15);
        CHECK(std::abs(res.poles(0)) < 1);
    }
}

TEST_CASE("discrete LQR on the paper's joint models at 1 kHz: residual, stability, and the continuous design as dt → 0") {
    for (const auto& [A, B] : paperModels()) {
        MatrixXd Phi, Gamma;
        discretizeZoh(A, B, 1e-3, Phi, Gamma);
        const DlqrResult d = solveDlqr(Phi, Gamma, paperQ() * 1e-3, m1(0.1 * 1e-3));
        CHECK(d.relative_residual < 1e-13);  // observed up to 7.7e-15 (Q spans 1e4..1e10)
        CHECK(dareResidual(Phi, Gamma, paperQ() * 1e-3, m1(0.1 * 1e-3), d.P).norm() / (paperQ().norm() * 1e-3) < 1e-13);
        CHECK(d.poles.cwiseAbs().maxCoeff() < 1);
        // the sampled cost Σ (x'Qx + u'Ru)·dt tends to the continuous one: K_d → K_c, error O(dt)
        const MatrixXd Kc = solveLqr(A, B, paperQ(), m1(0.1)).K;
        auto gap = [&](double dt) {
            MatrixXd P_, G_;
            discretizeZoh(A, B, dt, P_, G_);
            return (solveDlqr(P_, G_, paperQ() * dt, m1(0.1 * dt)).K - Kc).norm() / Kc.norm();
        };
        const double g4 = gap(1e-4), g5 = gap(1e-5);
        MESSAGE("K_d against K_c: dt 1e-4 " << g4 << ", dt 1e-5 " << g5);
        CHECK(g5 < 0.2 * g4);  // first order: ten times smaller dt, about ten times closer (observed 0.101)
        CHECK(g5 < 0.005);     // observed 0.0027-0.0034
    }
}

TEST_CASE("discrete LQR: a block-diagonal plant gives the blocks' own designs, and its Lyapunov solver") {
    const auto models = paperModels();
    MatrixXd A = MatrixXd::Zero(6, 6), B = MatrixXd::Zero(6, 2), Q = MatrixXd::Zero(6, 6), R = MatrixXd::Zero(2, 2);
    std::array<MatrixXd, 2> Ks;
    for (int k = 0; k < 2; ++k) {
        MatrixXd Phi, Gamma;
        discretizeZoh(models[k].first, models[k].second, 1e-3, Phi, Gamma);
        A.block(3 * k, 3 * k, 3, 3) = Phi;
        B.block(3 * k, k, 3, 1) = Gamma;
        Q.block(3 * k, 3 * k, 3, 3) = paperQ() * 1e-3;
        R(k, k) = 1e-4;
        Ks[k] = solveDlqr(Phi, Gamma, paperQ() * 1e-3, m1(1e-4)).K;
    }
    const DlqrResult both = solveDlqr(A, B, Q, R);
    for (int k = 0; k < 2; ++k) {
        CHECK((both.K.block(k, 3 * k, 1, 3) - Ks[k]).norm() <= 1e-14 * Ks[k].norm());  // observed 6.9e-16
        CHECK(both.K.block(k, 3 * (1 - k), 1, 3).norm() <= 1e-14 * Ks[k].norm());
    }
    const MatrixXd Ac = A - B * both.K, M = Q + both.K.transpose() * R * both.K;
    const MatrixXd X = solveDiscreteLyapunov(Ac, M);
    CHECK((Ac.transpose() * X * Ac + M - X).norm() <= 1e-16 * X.norm());  // observed 7.6e-18
    CHECK((X - both.P).norm() <= 3e-14 * X.norm());  // the Riccati P is that Lyapunov's solution (2.3e-15)
}

TEST_CASE("discrete LQR: an unstabilisable plant and bad inputs are refused") {
    MatrixXd A(2, 2), B(2, 1);
    A << 1.1, 0, 0, 0.5;  // the unstable mode is not reached by u
    B << 0, 1;
    CHECK_THROWS_AS(solveDlqr(A, B, MatrixXd::Identity(2, 2), m1(1)), std::runtime_error);
    CHECK_THROWS_AS(solveDlqr(A, B, MatrixXd::Identity(3, 3), m1(1)), std::invalid_argument);
    CHECK_THROWS_AS(solveDiscreteLyapunov(A, MatrixXd::Identity(2, 2)), std::runtime_error);
}
