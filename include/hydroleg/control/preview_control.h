// ZMP preview control on the cart-table model (Kajita et al., 2003), as pure functions.
//
// Per horizontal axis the mass centre is a cart on a massless table of height z_c: the state
// x = [c, ċ, c̈] is driven by its jerk u, sampled with period T (exact for a jerk held over the
// sample), and the table's ZMP is p = c − (z_c/g)·c̈. The controller minimises
// Σ Q_e·(p_k − p_ref,k)² + R·u_k² over an infinite horizon knowing the reference N samples ahead:
//
//     u_k = −K·x_k + Σ_{j=1..N} f_j·p_ref,k+j,
//     K = (R + BᵀPB)⁻¹BᵀPA,  f_j = (R + BᵀPB)⁻¹·Bᵀ·(A_cᵀ)^{j−1}·Cᵀ·Q_e,  A_c = A − BK,
//
// with P the stabilising solution of the discrete Riccati equation for (A, B, CᵀQ_eC, R). The
// preview gains f_j decay as the closed loop's poles do, so a preview of ~1.6 s captures them.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace hydroleg {

struct CartTable {
    Eigen::Matrix3d A;
    Eigen::Vector3d B;
    Eigen::RowVector3d C;
};

/// The sampled cart-table model for mass-centre height z_c [m], gravity g, sample period T [s].
CartTable cartTable(double com_height_m, double gravity_mps2, double sample_s);

struct DiscreteRiccati {
    Eigen::Matrix3d P;
    double relative_residual = 0;  ///< ‖AᵀPA − P − AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q‖ / ‖Q‖
    int iterations = 0;
};

/// Stabilising solution of P = Q + AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA by the doubling algorithm
/// (structure-preserving, quadratic convergence); throws std::runtime_error if it does not
/// converge.
DiscreteRiccati solveDiscreteRiccati(const Eigen::Matrix3d& A, const Eigen::Vector3d& B,
                                     const Eigen::Matrix3d& Q, double R);

struct PreviewGains {
    Eigen::RowVector3d K;        ///< state feedback
    std::vector<double> f;       ///< preview gains f_1 … f_N on p_ref,k+1 … p_ref,k+N
    double relative_residual = 0;
};

/// The preview controller of the header for weights Q_e, R and N preview samples.
PreviewGains previewGains(const CartTable& m, double q_error, double r_jerk, int preview_samples);

/// Runs the controller over a whole reference (one axis), starting at rest at x0 = [p_ref,0, 0, 0];
/// beyond the reference's end the last value is held. Returns the states x_k, k = 0 … n.
std::vector<Eigen::Vector3d> planCartTable(const CartTable& m, const PreviewGains& g,
                                           const std::vector<double>& zmp_reference);

}  // namespace hydroleg
