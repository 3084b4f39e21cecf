// A small dense convex QP, for the walk's step adjustment (issue 33) and whatever else needs one
// at a control tick: minimise ½·xᵀ·H·x + gᵀ·x subject to A_eq·x = b_eq and A_in·x ≥ b_in, with H
// symmetric positive definite. No QP library is packaged in Debian (OSQP, qpOASES, eiquadprog,
// proxsuite), so this is Goldfarb and Idnani's dual active-set method ("A numerically stable
// dual method for solving strictly convex quadratic programs", Math. Programming 27, 1983), with
// each step's directions from the KKT system of the active set solved densely (a problem of a
// dozen variables at 1 kHz needs no factor updates). It starts at the equality-constrained
// minimum and adds the most violated inequality until none is left, dropping an active one
// whenever its multiplier would turn negative. An infeasible problem is said to be one
// (QpStatus::Infeasible), never answered.
#pragma once

#include <Eigen/Dense>

namespace hydroleg {

struct QpProblem {
    Eigen::MatrixXd H;     ///< n × n, symmetric positive definite
    Eigen::VectorXd g;     ///< n
    Eigen::MatrixXd A_eq;  ///< m_eq × n (0 rows: none)
    Eigen::VectorXd b_eq;
    Eigen::MatrixXd A_in;  ///< m_in × n: A_in·x ≥ b_in
    Eigen::VectorXd b_in;
};

enum class QpStatus { Solved, Infeasible, IterationLimit };

struct QpResult {
    QpStatus status = QpStatus::IterationLimit;
    Eigen::VectorXd x;          ///< the minimiser (Solved), else the last iterate
    Eigen::VectorXd lambda_eq;  ///< multipliers: H·x + g = A_eqᵀ·λ_eq + A_inᵀ·λ_in
    Eigen::VectorXd lambda_in;  ///< ≥ 0, zero for an inactive inequality
    double cost = 0;            ///< ½·xᵀ·H·x + gᵀ·x
    int iterations = 0;         ///< constraints added or dropped
};

/// Solves the problem; throws std::invalid_argument for mismatched sizes or an H that is not
/// positive definite. `tolerance` is the violation an inequality may keep [its units].
QpResult solveQp(const QpProblem& p, double tolerance = 1e-10);

const char* qpStatusName(QpStatus s);

}  // namespace hydroleg
