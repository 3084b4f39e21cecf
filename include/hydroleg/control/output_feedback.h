// The discrete LQR when the controller sees only some of the plant's states and each input may
// read only some of what it sees (issue 24: each leg's valves from its own joints' readings, on
// the whole standing plant). Static output feedback u = −F·y, y = C·x, on x⁺ = A·x + B·u, with
// F zero outside its blocks, minimising the expected cost of unit initial states,
//
//   J(F) = tr(P·X0),  P = A_clᵀ·P·A_cl + Q + Cᵀ·Fᵀ·R·F·C,  A_cl = A − B·F·C.
//
// Method: quasi-Newton descent (BFGS) on J over F's free entries. J's gradient is
// 2·(H·F·S − G), kept to the blocks, with H = R + BᵀPB, S = C·L·Cᵀ, G = BᵀPA·L·Cᵀ and L the
// closed-loop covariance L = A_cl·L·A_clᵀ + X0 (two discrete Lyapunov equations a step). The
// first step is the Levine–Athans / Anderson–Moore one (the stationarity condition H·F·S = G
// solved for the free blocks, Kronecker form, with P and L held); BFGS then learns what holding
// them leaves out. Each step is halved until J falls enough (Armijo) with A_cl stable, so J falls
// monotonically from the stabilising start F0; it stops when a step lowers J by less than
// rel_tol of J. The result is a stationary point, not a proven global optimum: callers start
// from a good design (the swing leg's) and report J before and after. With C = I and one full
// block it is the DARE's gain (tested against solveDlqr).
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace hydroleg {

/// A block of F: rows [row, row + rows) of the inputs, columns [col, col + cols) of the outputs.
struct GainBlock {
    int row = 0, rows = 0, col = 0, cols = 0;
    bool free = true;  ///< false: held at F0's values
};

struct OutputFeedbackResult {
    Eigen::MatrixXd F;
    double cost_start = 0, cost = 0;  ///< J(F0) and J(F)
    double radius = 0;                ///< spectral radius of A − B·F·C (< 1)
    int iterations = 0;
};

/// Throws std::invalid_argument on mismatched sizes or when F0 does not stabilise the plant.
OutputFeedbackResult solveOutputFeedbackLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
                                            const Eigen::MatrixXd& R, const Eigen::MatrixXd& X0,
                                            const std::vector<GainBlock>& blocks, const Eigen::MatrixXd& F0,
                                            int max_iterations = 50, double rel_tol = 1e-4);

}  // namespace hydroleg
