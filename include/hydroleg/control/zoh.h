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

}  // namespace hydroleg
