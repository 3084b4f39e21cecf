// The dense QP against closed forms (a box's projection, an equality's Lagrange solution), and on
// random problems against the KKT conditions, which for a strictly convex QP hold at its minimum
// and nowhere else: stationarity, primal feasibility, λ_in ≥ 0 and complementary slackness.
// python/tests/test_qp.py checks the same solver against cvxopt.
#include "hydroleg/control/qp_solver.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

using namespace hydroleg;

namespace {

/// A random strictly convex problem with a known feasible point: b_in = A_in·x_f − |noise|.
QpProblem randomProblem(std::mt19937_64& rng, int n, int m_eq, int m_in) {
    std::normal_distribution<double> N01(0, 1);
    auto mat = [&](int r, int c) {
        Eigen::MatrixXd M(r, c);
        for (int i = 0; i < r; ++i)
            for (int j = 0; j < c; ++j) M(i, j) = N01(rng);
        return M;
    };
    QpProblem p;
    const Eigen::MatrixXd M = mat(n, n);
    p.H = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
    p.g = mat(n, 1).col(0) * 3;
    const Eigen::VectorXd xf = mat(n, 1).col(0);
    p.A_eq = mat(m_eq, n);
    p.b_eq = p.A_eq * xf;
    p.A_in = mat(m_in, n);
    p.b_in = p.A_in * xf - mat(m_in, 1).col(0).cwiseAbs();
    return p;
}

/// The largest KKT residual of a claimed minimum, each relative to its terms' size.
double kktResidual(const QpProblem& p, const QpResult& r) {
    const Eigen::VectorXd grad = p.H * r.x + p.g;
    const Eigen::VectorXd dual = p.A_eq.transpose() * r.lambda_eq + p.A_in.transpose() * r.lambda_in;
    double worst = (grad - dual).norm() / (1 + grad.norm());
    if (p.A_eq.rows() > 0) worst = std::max(worst, (p.A_eq * r.x - p.b_eq).cwiseAbs().maxCoeff() / (1 + p.b_eq.norm()));
    for (int i = 0; i < p.A_in.rows(); ++i) {
        const double slack = p.A_in.row(i).dot(r.x) - p.b_in[i];
        worst = std::max(worst, -slack / (1 + std::abs(p.b_in[i])));                        // feasible
        worst = std::max(worst, -r.lambda_in[i]);                                            // λ ≥ 0
        worst = std::max(worst, std::abs(r.lambda_in[i] * slack) / (1 + std::abs(r.lambda_in[i])));  // complementary
    }
    return worst;
}

}  // namespace

TEST_CASE("qp: a diagonal cost in a box is the unconstrained minimum clamped to the box") {
    QpProblem p;
    p.H = Eigen::Vector3d(2.0, 0.5, 4.0).asDiagonal();
    p.g = Eigen::Vector3d(-6.0, 1.0, 2.0);  // unconstrained: (3, −2, −0.5)
    p.A_eq.resize(0, 3);
    p.b_eq.resize(0);
    p.A_in.resize(6, 3);
    p.A_in << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();  // l ≤ x ≤ u
    const Eigen::Vector3d l(-1, -1, -1), u(1, 1, 1);
    p.b_in.resize(6);
    p.b_in << l, -u;
    const QpResult r = solveQp(p);
    REQUIRE(r.status == QpStatus::Solved);
    CHECK_ABS(r.x[0], 1.0, 1e-14);   // clamped at the upper bound
    CHECK_ABS(r.x[1], -1.0, 1e-14);  // at the lower
    CHECK_ABS(r.x[2], -0.5, 1e-14);  // free
    CHECK_ABS(r.lambda_in[3], 2.0 * (3 - 1), 1e-12);  // the bound's push: h·(x* − u)
    CHECK_ABS(r.lambda_in[1], 0.5 * (-1 - -2), 1e-12);
    CHECK(r.lambda_in[2] == 0);
}

TEST_CASE("qp: min ½|x|² on aᵀx = b is x = a·b/|a|², with λ = b/|a|²") {
    QpProblem p;
    p.H = Eigen::MatrixXd::Identity(4, 4);
    p.g = Eigen::VectorXd::Zero(4);
    p.A_eq = Eigen::RowVector4d(1, -2, 0.5, 3);
    p.b_eq = Eigen::VectorXd::Constant(1, 2.0);
    p.A_in.resize(0, 4);
    p.b_in.resize(0);
    const QpResult r = solveQp(p);
    REQUIRE(r.status == QpStatus::Solved);
    const double a2 = p.A_eq.squaredNorm();
    CHECK_ABS((r.x - p.A_eq.transpose() * (2.0 / a2)).norm(), 0.0, 1e-14);
    CHECK_REL(r.lambda_eq[0], 2.0 / a2, 1e-14);
}

TEST_CASE("qp: 500 random feasible problems meet the KKT conditions") {
    std::mt19937_64 rng(33);
    std::uniform_int_distribution<int> dim(1, 8), eq(0, 2), in(0, 16);
    double worst = 0;
    int active = 0;
    for (int k = 0; k < 500; ++k) {
        const int n = dim(rng), m_eq = std::min(eq(rng), n - 1 < 0 ? 0 : n - 1);
        const QpProblem p = randomProblem(rng, n, m_eq, in(rng));
        const QpResult r = solveQp(p);
        CAPTURE(k);
        REQUIRE(r.status == QpStatus::Solved);
        worst = std::max(worst, kktResidual(p, r));
        active += int((r.lambda_in.array() > 0).count());
    }
    CHECK(worst < 1e-12);  // observed 6.1e-14
    CHECK(active > 500);  // the inequalities bind: this is not the unconstrained minimum 500 times
}

TEST_CASE("qp: an infeasible problem is said to be one") {
    QpProblem p;  // x ≥ 1 and x ≤ 0
    p.H = Eigen::MatrixXd::Identity(1, 1);
    p.g = Eigen::VectorXd::Zero(1);
    p.A_eq.resize(0, 1);
    p.b_eq.resize(0);
    p.A_in = (Eigen::MatrixXd(2, 1) << 1, -1).finished();
    p.b_in = Eigen::Vector2d(1, 0);
    CHECK(solveQp(p).status == QpStatus::Infeasible);
    // random problems made infeasible by a pair aᵀx ≥ c + 1, aᵀx ≤ c
    std::mt19937_64 rng(34);
    for (int k = 0; k < 100; ++k) {
        QpProblem q = randomProblem(rng, 4, 1, 6);
        const Eigen::RowVectorXd a = q.A_in.row(0);
        q.A_in.conservativeResize(8, 4);
        q.b_in.conservativeResize(8);
        q.A_in.row(6) = a;
        q.b_in[6] = q.b_in[0] + 1;
        q.A_in.row(7) = -a;
        q.b_in[7] = -q.b_in[0];
        CAPTURE(k);
        CHECK(solveQp(q).status == QpStatus::Infeasible);
    }
}

TEST_CASE("qp: sizes that do not match, an H that is not positive definite and dependent equalities are refused") {
    QpProblem p;
    p.H = Eigen::Matrix2d(Eigen::Vector2d(1, -1).asDiagonal());
    p.g = Eigen::Vector2d::Zero();
    p.A_eq.resize(0, 2);
    p.b_eq.resize(0);
    p.A_in.resize(0, 2);
    p.b_in.resize(0);
    CHECK_THROWS_WITH_AS(solveQp(p), doctest::Contains("positive definite"), std::invalid_argument);
    p.H = Eigen::Matrix2d::Identity();
    p.A_eq = (Eigen::MatrixXd(2, 2) << 1, 1, 2, 2).finished();
    p.b_eq = Eigen::Vector2d(1, 2);
    CHECK_THROWS_WITH_AS(solveQp(p), doctest::Contains("independent"), std::invalid_argument);
    p.b_eq.resize(1);
    CHECK_THROWS_AS(solveQp(p), std::invalid_argument);
}
