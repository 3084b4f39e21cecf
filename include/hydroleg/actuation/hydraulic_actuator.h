// The paper's third-order hydraulic actuator (section III.A) as pure functions.
//
//   tau_dot = -C(theta)^2 * a * theta_dot - b * tau + C(theta) * c * u
//
// `u` is the servo-valve command in D/A units, saturated to [-u_max, u_max]. The constant
// moment-arm form of the paper is C = 1; the angle-dependent form it names as future work is
// supported with C(theta) = c0 + c1 * theta (c0 = 1, c1 = 0 by default). These functions know
// nothing of Simbody, so the Simbody force element and the unit tests share exactly one
// definition of the actuator.
#pragma once

namespace hydroleg {

/// Coefficients of one actuator class (paper eq. 3-4): ankle or other joints.
struct ActuatorParams {
    double a = 0.0;        ///< flow-to-torque coefficient of piston velocity [N·m/rad]
    double b = 0.0;        ///< leakage coefficient [1/s]
    double c = 0.0;        ///< valve gain [N·m/(s·D/A unit)]
    double u_max = 32000;  ///< valve saturation [D/A units]
    double arm_c0 = 1.0;   ///< moment-arm factor C(theta) = arm_c0 + arm_c1·theta [-]
    double arm_c1 = 0.0;   ///< [1/rad]
};

/// Throws std::invalid_argument naming the field when a coefficient is non-finite or out of range.
void validate(const ActuatorParams& p);

/// Valve command clamped to [-u_max, u_max].
double saturateValve(const ActuatorParams& p, double u);

/// Moment-arm factor C(theta).
double momentArm(const ActuatorParams& p, double theta);

/// tau_dot for the given joint state, torque and (already saturated) valve command.
double torqueRate(const ActuatorParams& p, double theta, double theta_dot, double tau, double u);

/// The valve command that holds torque `tau` on a joint at rest: tau_dot = 0 at theta_dot = 0,
/// u = b·tau / (C(theta)·c) [D/A units, unsaturated].
double holdingValve(const ActuatorParams& p, double theta, double tau);

/// Closed-form torque of a joint held still (theta_dot = 0, C = 1) under a constant valve command
/// u from initial torque tau0: tau(t) = c·u/b + (tau0 − c·u/b)·exp(−b·t). The reference the
/// actuator tests integrate against.
double lockedStepResponse(const ActuatorParams& p, double u, double tau0, double t);

}  // namespace hydroleg
