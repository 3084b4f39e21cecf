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

// Discrete-time LQR: the stabilising P of the discrete algebraic Riccati equation
//   A'PA − P − A'PB (R + B'PB)⁻¹ B'PA + Q = 0
// and K = (R + B'PB)⁻¹ B'PA, so that u_k = −K x_k minimises Σ x'Qx + u'Ru for x⁺ = A x + B u.
// Method: the structure-preserving doubling algorithm (Chu, Fan, Lin & Wang, 2004: A_{k+1} =
// A_k W⁻¹ A_k, G_{k+1} = G_k + A_k W⁻¹ G_k A_k', H_{k+1} = H_k + A_k' H_k W⁻¹ A_k, W = I + G_k H_k,
// H → P quadratically), then Hewer's Newton steps (each a discrete Lyapunov equation, solved by
// doubling) while they lower the residual, which is returned.
struct DlqrResult {
    Eigen::MatrixXd P, K;
    Eigen::VectorXcd poles;          ///< eigenvalues of A − B K (inside the unit circle)
    double relative_residual = 0.0;  ///< ‖dareResidual‖_F / ‖Q‖_F
    int doubling_steps = 0;
};

/// A'PA − P − A'PB (R + B'PB)⁻¹ B'PA + Q.
Eigen::MatrixXd dareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                             const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

/// X from X = A'XA + M (A Schur stable, M symmetric), by doubling: X ← X + A'XA, A ← A².
Eigen::MatrixXd solveDiscreteLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& M);

/// Throws as solveLqr does; std::runtime_error when no stabilising solution is found.
DlqrResult solveDlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R);

}  // namespace hydroleg
