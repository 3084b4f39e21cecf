// Simbody adapter for the hydraulic actuator: a custom force element on one pin mobility whose
// torque τ is a continuous state (a Z variable of the system, integrated with q and u) and whose
// valve command u is a discrete variable, written by the controller at its ticks and held in
// between. The derivative itself is hydroleg::torqueRate (hydraulic_actuator.h).
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"

#include <Simbody.h>

namespace hydroleg {

class HydraulicActuatorForce : public SimTK::Force::Custom::Implementation {
public:
    HydraulicActuatorForce(const SimTK::MobilizedBody& mobod, const ActuatorParams& params);

    const ActuatorParams& params() const { return params_; }
    double getTorque(const SimTK::State& s) const;         ///< τ [N·m]
    void setTorque(SimTK::State& s, double tau) const;
    double getValve(const SimTK::State& s) const;          ///< held u [D/A units]
    void setValve(SimTK::State& s, double u) const;        ///< saturates to ±u_max
    double getAngle(const SimTK::State& s) const;          ///< θ [rad]
    double getRate(const SimTK::State& s) const;           ///< θ̇ [rad/s]

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;
    void realizeModel(SimTK::State& s) const override;
    void realizeAcceleration(const SimTK::State& s) const override;

private:
    const SimTK::SimbodyMatterSubsystem& matter_;
    SimTK::MobilizedBody mobod_;
    ActuatorParams params_;
    // Topology cache, written once by realizeTopology().
    mutable SimTK::ZIndex tau_ix_;
    mutable SimTK::DiscreteVariableIndex valve_ix_;
    // Model cache: where this mobility's q and u sit in the state (the matter subsystem is the
    // only one with q and u). Reading them directly skips Simbody's handle downcasts, which
    // Debian's debug-flavoured build makes dynamic_casts — a tenth of the run time otherwise.
    mutable int q_ix_ = -1, u_ix_ = -1;
};

}  // namespace hydroleg
