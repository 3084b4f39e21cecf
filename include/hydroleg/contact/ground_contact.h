// Compliant point contact between a sole and the flat ground z = 0, as pure functions.
//
// Normal: Hunt–Crossley with a linear spring, f_n = max(0, k·δ·(1 + c·δ̇)), δ the penetration.
// It has no force jump at touch-down and dissipates in proportion to the load.
// Tangential: an elastic "stick" anchor per point. While a point is loaded, its tangential force
// is the spring-damper −(k_t·s + d_t·v_t) towards its anchor (s = point − anchor in plan),
// limited to the friction cone μ·f_n. At every control tick the anchor is moved so the spring
// never exceeds the cone (Coulomb slip) and re-seated under an unloaded point. Unlike a
// velocity-regularised (tanh) friction, a sole held by this model does not creep under a
// sustained sideways load, and it needs no tiny transition velocity (the stiff, 27× slower
// setting the design brief measured). The force is continuous in the state between ticks.
#pragma once

#include <Eigen/Dense>

namespace hydroleg {

struct ContactParams {
    double stiffness_N_per_m = 1e5;             ///< k per point
    double dissipation_s_per_m = 1.0;           ///< Hunt–Crossley c
    double friction_coefficient = 0.8;          ///< μ
    double tangential_stiffness_N_per_m = 5e4;  ///< k_t per point
    double tangential_damping_Ns_per_m = 200;   ///< d_t per point
};

/// Throws std::invalid_argument naming the field when a parameter is out of range.
void validate(const ContactParams& p);

/// Force of the ground on a point at p moving with v (world, ground plane z = 0), given its anchor.
Eigen::Vector3d pointContactForce(const ContactParams& c, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v, const Eigen::Vector2d& anchor);

/// The anchor after a tick: unloaded points re-seat under themselves; a loaded point whose
/// spring would leave the friction cone slips until it sits on the cone's edge.
Eigen::Vector2d updatedAnchor(const ContactParams& c, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector2d& anchor);

}  // namespace hydroleg
