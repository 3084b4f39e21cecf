// A joint's passive torques besides its actuator, as pure functions: viscous damping and the
// range stop — a linear spring with Hunt–Crossley dissipation that engages past either limit
// and never pulls (Simbody's MobilityLinearStop law, which hydroleg used as separate force
// elements until the joints' forces became one element: actuator_force.h).
#pragma once

namespace hydroleg {

/// The passive part of one joint's mobility force.
struct JointPassive {
    double damping = 0;           ///< viscous coefficient c [N·m·s/rad]
    double lower = 0, upper = 0;  ///< range limits [rad]
    double stop_stiffness = 0;    ///< k of the stop [N·m/rad]; 0 disables it
    double stop_dissipation = 0;  ///< d of the stop [s/rad]
};

/// The stop's torque at angle q and rate q̇: past the upper limit, −k·x·(1 + d·q̇) with
/// x = q − upper, and past the lower limit −k·x·(1 − d·q̇) with x = q − lower, each clipped so
/// the stop only pushes the joint back into its range; 0 inside the range [N·m].
double stopTorque(const JointPassive& p, double q, double qdot);

/// Energy stored in the stop, ½·k·x² past a limit [J].
double stopEnergy(const JointPassive& p, double q);

}  // namespace hydroleg
