// Step position and timing from the divergent component of motion (issue 33; Khadiv et al.,
// "Walking control based on step timing adaptation", IEEE T-RO 2020). With the linear inverted
// pendulum's ω = √(g / z_c), the DCM ξ = c + ċ/ω and the centre of pressure held at the stance
// foot p, the DCM at the end of the current step, T from now, is p + (ξ − p)·τ with τ = e^(ωT).
// The next footstep u, τ and the DCM's offset from that footstep at touchdown, b = ξ(T) − u, are
// chosen by one small QP each control cycle:
//   min  α·|u − u_nom|² + β·(τ − τ_nom)² + γ·|b − b_nom|²
//   s.t. u + b − (ξ − p)·τ = p,   u_lo ≤ u ≤ u_hi (reach, no crossing),   τ_lo ≤ τ ≤ τ_hi.
// b is free, so the problem is always feasible when its boxes are not empty: a push the steps
// cannot take shows as a b far from b_nom, never as a QP without an answer.
#pragma once

#include "hydroleg/control/qp_solver.h"

#include <Eigen/Core>

namespace hydroleg {

struct StepAdjustmentWeights {
    double step = 1.0;     ///< α [1/m²]
    double timing = 10.0;  ///< β [-]
    double offset = 1e3;   ///< γ [1/m²]
};

struct StepAdjustmentInput {
    double omega = 0;                                    ///< √(g / z_c) [1/s]
    Eigen::Vector2d dcm = Eigen::Vector2d::Zero();       ///< ξ now, world x, y [m]
    Eigen::Vector2d stance = Eigen::Vector2d::Zero();    ///< p: the stance foot's CoP [m]
    Eigen::Vector2d step_nominal = Eigen::Vector2d::Zero();    ///< u_nom [m]
    double remaining_nominal_s = 0;                      ///< the current step's planned rest [s]
    Eigen::Vector2d offset_nominal = Eigen::Vector2d::Zero();  ///< b_nom [m]
    Eigen::Vector2d step_lo = Eigen::Vector2d::Constant(-1e3), step_hi = Eigen::Vector2d::Constant(1e3);  ///< [m]
    double remaining_min_s = 0, remaining_max_s = 1;     ///< the bounds on T [s]
    StepAdjustmentWeights weights;
};

struct StepAdjustment {
    QpStatus status = QpStatus::IterationLimit;
    Eigen::Vector2d step = Eigen::Vector2d::Zero();    ///< u [m]
    double remaining_s = 0;                            ///< T = ln(τ) / ω [s]
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< b [m]
    double cost = 0;
};

/// The QP above; throws std::invalid_argument for ω ≤ 0, an empty box or non-positive weights.
StepAdjustment adjustStep(const StepAdjustmentInput& in);

/// The DCM offset b at touchdown of a periodic gait of step length L (x) and width W (y, the
/// feet's distance) at T per step: x: L / (e^(ωT) − 1); y: W / (1 + e^(ωT)) from the new stance
/// foot toward the other, so negative when the next stance foot is the left one [m].
Eigen::Vector2d nominalDcmOffset(double step_length_m, double step_width_m, double step_s, double omega, bool next_left);

}  // namespace hydroleg
