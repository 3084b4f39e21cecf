#include "hydroleg/sim/actuator_force.h"

#include <stdexcept>

namespace hydroleg {

using namespace SimTK;

ActuatedJoint::ActuatedJoint(const SimbodyMatterSubsystem& matter, const ActuatedJointSpec& spec)
    : matter_(&matter), mobod_(spec.mobod), actuator_(spec.actuator), passive_(spec.passive) {
    validate(actuator_);
}

double ActuatedJoint::getTorque(const State& s) const { return matter_->getZ(s)[tau_ix_]; }

void ActuatedJoint::setTorque(State& s, double tau) const { matter_->updZ(s)[tau_ix_] = tau; }

// The variable was allocated as a Value<Real> in realizeTopology, so a static cast is exact.
double ActuatedJoint::getValve(const State& s) const {
    return static_cast<const Value<Real>&>(matter_->getDiscreteVariable(s, valve_ix_)).get();
}

void ActuatedJoint::setValve(State& s, double u) const {
    static_cast<Value<Real>&>(matter_->updDiscreteVariable(s, valve_ix_)).upd() =
        saturateValve(actuator_, u);
}

double ActuatedJoint::getAngle(const State& s) const {
    return q_ix_ >= 0 ? s.getQ()[q_ix_] : mobod_.getOneQ(s, 0);
}

double ActuatedJoint::getRate(const State& s) const {
    return u_ix_ >= 0 ? s.getU()[u_ix_] : mobod_.getOneU(s, 0);
}

ActuatedJointsForce::ActuatedJointsForce(const SimbodyMatterSubsystem& matter,
                                         const std::vector<ActuatedJointSpec>& joints) {
    if (joints.empty()) throw std::invalid_argument("ActuatedJointsForce: no joints");
    joints_.reserve(joints.size());
    for (const ActuatedJointSpec& j : joints) joints_.push_back(ActuatedJoint(matter, j));
}

void ActuatedJointsForce::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                                    Vector& mobilityForces) const {
    // Per mobility in the order the three separate elements added theirs: τ, damping, stop
    // (a pin's q̇ is its u).
    const Vector& q = s.getQ();
    const Vector& u = s.getU();
    const Vector& z = joints_.front().matter_->getZ(s);
    for (const ActuatedJoint& j : joints_) {
        Real& f = mobilityForces[j.u_ix_];
        f += z[j.tau_ix_];
        if (j.passive_.damping > 0) f += -j.passive_.damping * u[j.u_ix_];
        if (j.passive_.stop_stiffness != 0) {
            const Real stop = stopTorque(j.passive_, q[j.q_ix_], u[j.u_ix_]);
            if (stop != 0) f += stop;
        }
    }
}

Real ActuatedJointsForce::calcPotentialEnergy(const State& s) const {
    Real e = 0;
    for (const ActuatedJoint& j : joints_) e += stopEnergy(j.passive_, j.getAngle(s));
    return e;
}

void ActuatedJointsForce::realizeTopology(State& s) const {
    for (ActuatedJoint& j : joints_) {
        j.tau_ix_ = j.matter_->allocateZ(s, Vector(1, Real(0)));
        j.valve_ix_ = j.matter_->allocateDiscreteVariable(s, Stage::Acceleration, new Value<Real>(0));
    }
}

void ActuatedJointsForce::realizeModel(State& s) const {
    for (ActuatedJoint& j : joints_) {
        if (j.mobod_.getNumQ(s) != 1 || j.mobod_.getNumU(s) != 1)
            throw std::logic_error("ActuatedJointsForce: every joint must have one mobility");
        j.q_ix_ = j.mobod_.getFirstQIndex(s);
        j.u_ix_ = j.mobod_.getFirstUIndex(s);
    }
}

void ActuatedJointsForce::realizeAcceleration(const State& s) const {
    const Vector& q = s.getQ();
    const Vector& u = s.getU();
    Vector& zdot = joints_.front().matter_->updZDot(s);
    const Vector& z = joints_.front().matter_->getZ(s);
    for (const ActuatedJoint& j : joints_)
        zdot[j.tau_ix_] = torqueRate(j.actuator_, q[j.q_ix_], u[j.u_ix_], z[j.tau_ix_], j.getValve(s));
}

}  // namespace hydroleg
