// The structured output-feedback LQR (control/output_feedback.h) against answers found another
// way: with every state seen and one full block it is the DARE's gain (solveDlqr); on two plants
// that do not interact, a decentralised gain is each plant's own DARE gain; on two that do, the
// result is stationary, J's finite-difference gradient over the free entries vanishing (and
// not at the start), with one block held too.
#include "hydroleg/control/output_feedback.h"
#include "hydroleg/control/lqr.h"

#include "approx.h"
#include <doctest/doctest.h>

using namespace hydroleg;
using Eigen::MatrixXd;

namespace {
// a damped mass on a spring (stable: ζ about 0.07) and a torque lag, sampled at 10 ms (Euler): x = (θ, θ̇, τ)
void joint(double k, double m, MatrixXd& A, MatrixXd& B) {
    A.resize(3, 3);
    A << 1, 0.01, 0, -0.01 * k / m, 1 - 0.02, 0.01 / m, 0, 0, 0.8;
    B.resize(3, 1);
    B << 0, 0, 0.2;
}
// two such joints side by side (a stiff heavy one and a soft light one), each with its input
void twoJoints(MatrixXd& A, MatrixXd& B) {
    MatrixXd A1, B1, A2, B2;
    joint(40, 2, A1, B1);
    joint(10, 1, A2, B2);
    A = MatrixXd::Zero(6, 6), B = MatrixXd::Zero(6, 2);
    A.block(0, 0, 3, 3) = A1, A.block(3, 3, 3, 3) = A2;
    B.block(0, 0, 3, 1) = B1, B.block(3, 1, 3, 1) = B2;
}
double cost(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
            const MatrixXd& X0, const MatrixXd& F) {
    const MatrixXd Acl = A - B * F * C;
    return (solveDiscreteLyapunov(Acl, Q + C.transpose() * F.transpose() * R * F * C) * X0).trace();
}
}  // namespace

TEST_CASE("Output-feedback LQR: every state seen, one full block: the DARE's gain") {
    MatrixXd A, B;
    joint(40, 2, A, B);
    const MatrixXd Q = Eigen::Vector3d(100, 1, 0.01).asDiagonal(), R = MatrixXd::Identity(1, 1) * 0.1;
    const DlqrResult dare = solveDlqr(A, B, Q, R);
    const MatrixXd C = MatrixXd::Identity(3, 3), X0 = MatrixXd::Identity(3, 3);
    const OutputFeedbackResult r =
        solveOutputFeedbackLqr(A, B, C, Q, R, X0, {{0, 1, 0, 3, true}}, 0.5 * dare.K, 100, 1e-14);
    MESSAGE("iterations " << r.iterations << ", J " << r.cost_start << " -> " << r.cost);
    const double err = (r.F - dare.K).norm() / dare.K.norm();
    MESSAGE("relative distance from the DARE's gain " << err);
    CHECK(err < 1e-6);  // observed 1.0e-7: J, the stopping test, is flat to second order there
    CHECK(r.cost < r.cost_start);
    CHECK(r.radius < 1);
    // J at the DARE gain is tr(P·X0), P the Riccati solution
    CHECK_REL(r.cost, dare.P.trace(), 1e-10);
}

TEST_CASE("Output-feedback LQR: decentralised on two plants that do not interact: each plant's own DARE gain") {
    MatrixXd A, B;
    twoJoints(A, B);
    const MatrixXd A1 = A.block(0, 0, 3, 3), B1 = B.block(0, 0, 3, 1), A2 = A.block(3, 3, 3, 3), B2 = B.block(3, 1, 3, 1);
    const MatrixXd q = Eigen::Vector3d(100, 1, 0.01).asDiagonal();
    MatrixXd Q = MatrixXd::Zero(6, 6);
    Q.block(0, 0, 3, 3) = q, Q.block(3, 3, 3, 3) = q;
    const MatrixXd R = MatrixXd::Identity(2, 2) * 0.1;
    const MatrixXd K1 = solveDlqr(A1, B1, q, R.block(0, 0, 1, 1)).K, K2 = solveDlqr(A2, B2, q, R.block(0, 0, 1, 1)).K;
    const std::vector<GainBlock> blocks{{0, 1, 0, 3, true}, {1, 1, 3, 3, true}};
    MatrixXd F0 = MatrixXd::Zero(2, 6);
    F0.block(0, 0, 1, 3) = 0.5 * K1, F0.block(1, 3, 1, 3) = 0.5 * K2;
    const OutputFeedbackResult r =
        solveOutputFeedbackLqr(A, B, MatrixXd::Identity(6, 6), Q, R, MatrixXd::Identity(6, 6), blocks, F0, 100, 1e-14);
    CHECK((r.F.block(0, 0, 1, 3) - K1).norm() / K1.norm() < 5e-7);  // observed 4.3e-8
    CHECK((r.F.block(1, 3, 1, 3) - K2).norm() / K2.norm() < 5e-7);
    CHECK(r.F.block(0, 3, 1, 3).norm() == 0);  // outside the blocks F stays zero
    CHECK(r.F.block(1, 0, 1, 3).norm() == 0);
}

TEST_CASE("Output-feedback LQR: coupled plants, each input seeing its own plant's position and torque: stationary") {
    MatrixXd A, B;
    twoJoints(A, B);
    A(1, 3) = 0.004, A(4, 0) = 0.003;  // each plant's position pulls on the other's rate
    MatrixXd C = MatrixXd::Zero(4, 6);  // the rates are not seen
    C(0, 0) = C(1, 2) = C(2, 3) = C(3, 5) = 1;
    MatrixXd Q = MatrixXd::Zero(6, 6);
    for (int i : {0, 3}) Q(i, i) = 100, Q(i + 1, i + 1) = 1, Q(i + 2, i + 2) = 0.01;
    const MatrixXd R = MatrixXd::Identity(2, 2) * 0.1, X0 = MatrixXd::Identity(6, 6);
    const std::vector<GainBlock> blocks{{0, 1, 0, 2, true}, {1, 1, 2, 2, true}};
    MatrixXd F0 = MatrixXd::Zero(2, 4);
    F0(0, 0) = 1, F0(1, 2) = 0.5;
    const OutputFeedbackResult r = solveOutputFeedbackLqr(A, B, C, Q, R, X0, blocks, F0, 500, 1e-15);
    MESSAGE("iterations " << r.iterations << ", J " << r.cost_start << " -> " << r.cost << ", radius " << r.radius);
    CHECK(r.cost < r.cost_start);
    CHECK(r.radius < 1);
    CHECK_REL(cost(A, B, C, Q, R, X0, r.F), r.cost, 1e-12);
    // J's central-difference gradient over the given entries, against J's own size
    const auto gradient = [&](const MatrixXd& F, const std::vector<std::pair<int, int>>& entries) {
        double worst = 0;
        for (const auto& [i, j] : entries) {
            const double h = 1e-5 * (1 + std::abs(F(i, j)));
            MatrixXd Fp = F, Fm = F;
            Fp(i, j) += h, Fm(i, j) -= h;
            const double g = (cost(A, B, C, Q, R, X0, Fp) - cost(A, B, C, Q, R, X0, Fm)) / (2 * h);
            worst = std::max(worst, std::abs(g) * (1 + std::abs(F(i, j))) / cost(A, B, C, Q, R, X0, F));
        }
        return worst;
    };
    const double worst = gradient(r.F, {{0, 0}, {0, 1}, {1, 2}, {1, 3}});
    MESSAGE("largest relative gradient " << worst);
    CHECK(worst < 1e-6);  // observed 6.7e-8
    CHECK(gradient(F0, {{0, 0}, {0, 1}}) > 1e-3);  // the start is not stationary: the test above has work to see
    // a held block keeps its values, and the free one is optimised with it held: stationary over
    // the free entries, J its own, no better than the fully free optimum
    const OutputFeedbackResult held =
        solveOutputFeedbackLqr(A, B, C, Q, R, X0, {{0, 1, 0, 2, true}, {1, 1, 2, 2, false}}, F0, 500, 1e-15);
    CHECK(held.F(1, 2) == F0(1, 2));
    CHECK(held.F(1, 3) == F0(1, 3));
    CHECK(held.iterations > 0);
    const double held_gradient = gradient(held.F, {{0, 0}, {0, 1}});
    MESSAGE("held: J " << held.cost_start << " -> " << held.cost << ", largest relative gradient " << held_gradient);
    CHECK(held_gradient < 1e-6);
    CHECK_REL(cost(A, B, C, Q, R, X0, held.F), held.cost, 1e-12);
    CHECK_REL(cost(A, B, C, Q, R, X0, F0), held.cost_start, 1e-12);
    CHECK(held.cost >= r.cost * (1 - 1e-12));
    // a start that does not stabilise is refused
    CHECK_THROWS_AS(solveOutputFeedbackLqr(A, B, C, Q, R, X0, blocks, -100 * F0), std::invalid_argument);
}
