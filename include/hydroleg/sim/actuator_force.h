// Simbody adapter for the actuated joints: one custom force element carries every actuated pin
// mobility's forces — its hydraulic actuator torque, its viscous damping and its range stop.
// Each actuator's torque τ is a continuous state (a Z variable of the system, integrated with q
// and u) and its valve command u a discrete variable, written by the controller at its ticks and
// held in between. The laws themselves are pure functions: hydroleg::torqueRate
// (hydraulic_actuator.h) and hydroleg::stopTorque (joint_stop.h).
//
// One element rather than three per joint (an actuator, a Force::MobilityLinearDamper and a
// Force::MobilityLinearStop each): Simbody's per-element bookkeeping and handle downcasts cost
// more than the forces themselves (docs/performance.md).
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/actuation/joint_stop.h"

#include <Simbody.h>

#include <vector>

namespace hydroleg {

/// What one actuated joint of the element is made of.
struct ActuatedJointSpec {
    SimTK::MobilizedBody mobod;  ///< a one-mobility (pin) body; the force acts on its mobility
    ActuatorParams actuator;
    JointPassive passive;
};

/// One actuated joint's state, read and written through the element that owns it.
class ActuatedJoint {
public:
    const ActuatorParams& params() const { return actuator_; }
    const JointPassive& passive() const { return passive_; }
    double getTorque(const SimTK::State& s) const;   ///< τ [N·m]
    void setTorque(SimTK::State& s, double tau) const;
    double getValve(const SimTK::State& s) const;    ///< held u [D/A units]
    void setValve(SimTK::State& s, double u) const;  ///< saturates to ±u_max
    double getAngle(const SimTK::State& s) const;    ///< θ [rad]
    double getRate(const SimTK::State& s) const;     ///< θ̇ [rad/s]

private:
    friend class ActuatedJointsForce;
    ActuatedJoint(const SimTK::SimbodyMatterSubsystem& matter, const ActuatedJointSpec& spec);

    const SimTK::SimbodyMatterSubsystem* matter_;
    SimTK::MobilizedBody mobod_;
    ActuatorParams actuator_;
    JointPassive passive_;
    // Topology cache, written once by realizeTopology().
    SimTK::ZIndex tau_ix_;
    SimTK::DiscreteVariableIndex valve_ix_;
    // Model cache: where this mobility's q and u sit in the state (the matter subsystem is the
    // only one with q and u). Reading them directly skips Simbody's handle downcasts, which
    // Debian's debug-flavoured build makes dynamic_casts.
    int q_ix_ = -1, u_ix_ = -1;
};

class ActuatedJointsForce : public SimTK::Force::Custom::Implementation {
public:
    ActuatedJointsForce(const SimTK::SimbodyMatterSubsystem& matter,
                        const std::vector<ActuatedJointSpec>& joints);

    int size() const { return static_cast<int>(joints_.size()); }
    const ActuatedJoint& joint(int i) const { return joints_[i]; }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;  ///< the stops' ½·k·x²
    void realizeTopology(SimTK::State& s) const override;
    void realizeModel(SimTK::State& s) const override;
    void realizeAcceleration(const SimTK::State& s) const override;

private:
    // mutable: Simbody's realize hooks are const, and they fill the joints' state indices
    mutable std::vector<ActuatedJoint> joints_;
};

}  // namespace hydroleg
