// Exact zero-order-hold discretization of a linear system, shared by the analyses that model
// the 1 kHz controller's sample-and-hold (the ZMP pendulum, the sampled joint servo).
#pragma once

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace hydroleg {

/// ẋ = A x + B u with u held over dt → x⁺ = Φ x + Γ u, from one matrix exponential.
template <int N, int M>
void discretizeZoh(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, M>& B,
                   double dt, Eigen::Matrix<double, N, N>& Phi, Eigen::Matrix<double, N, M>& Gamma) {
    Eigen::Matrix<double, N + M, N + M> X = Eigen::Matrix<double, N + M, N + M>::Zero();
    X.template topLeftCorner<N, N>() = A * dt;
    X.template topRightCorner<N, M>() = B * dt;
    const Eigen::Matrix<double, N + M, N + M> E = X.exp();
    Phi = E.template topLeftCorner<N, N>();
    Gamma = E.template topRightCorner<N, M>();
}

/// The same for sizes known at run time (the per-leg MIMO designs).
inline void discretizeZoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, Eigen::MatrixXd& Phi,
                          Eigen::MatrixXd& Gamma) {
    const Eigen::Index n = A.rows(), m = B.cols();
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n + m, n + m);
    X.topLeftCorner(n, n) = A * dt;
    X.topRightCorner(n, m) = B * dt;
    const Eigen::MatrixXd E = X.exp();
    Phi = E.topLeftCorner(n, n);
    Gamma = E.topRightCorner(n, m);
}

}  // namespace hydroleg
