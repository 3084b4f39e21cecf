// Continuous-time LQR: solve A'P + PA − P B R⁻¹ B' P + Q = 0 for the stabilising P and the gain
// K = R⁻¹ B' P, so that u = −K x minimises ∫ x'Qx + u'Ru dt.
//
// Method: the stable invariant subspace of the Hamiltonian matrix (complex eigenvectors, Eigen)
// gives a first P, then Newton–Kleinman iterations (each a Lyapunov equation solved through its
// Kronecker form — fine for the 3-state joint models) polish it until the Riccati residual stops
// falling. The eigenvector step alone loses digits on the paper's badly scaled models
// (Q spans 1e4..1e10); the Newton step restores them. The residual is returned so callers and
// tests can check the answer instead of trusting it.
#pragma once

#include <Eigen/Dense>

namespace hydroleg {

struct LqrResult {
    Eigen::MatrixXd P;               ///< stabilising Riccati solution (symmetric)
    Eigen::MatrixXd K;               ///< optimal gain, u = −K x
    Eigen::VectorXcd poles;          ///< eigenvalues of A − B K
    double relative_residual = 0.0;  ///< ‖A'P + PA − PBR⁻¹B'P + Q‖_F / ‖Q‖_F
};

/// Riccati residual A'P + PA − P B R⁻¹ B' P + Q.
Eigen::MatrixXd riccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                const Eigen::MatrixXd& P);

/// Solves X from A'X + XA + C = 0 (A n×n, C symmetric); throws if A has eigenvalues summing to 0.
Eigen::MatrixXd solveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

/// Throws std::invalid_argument on mismatched sizes, non-symmetric or indefinite Q/R, and
/// std::runtime_error when no stabilising solution exists (e.g. (A, B) not stabilisable).
LqrResult solveLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                   const Eigen::MatrixXd& R);

}  // namespace hydroleg
