#include "hydroleg/actuation/actuator_force.h"

namespace hydroleg {

using namespace SimTK;

HydraulicActuatorForce::HydraulicActuatorForce(const MobilizedBody& mobod,
                                               const ActuatorParams& params)
    : matter_(mobod.getMatterSubsystem()), mobod_(mobod), params_(params) {
    validate(params_);
}

double HydraulicActuatorForce::getTorque(const State& s) const { return matter_.getZ(s)[tau_ix_]; }

void HydraulicActuatorForce::setTorque(State& s, double tau) const { matter_.updZ(s)[tau_ix_] = tau; }

// The variable was allocated as a Value<Real> in realizeTopology, so a static cast is exact.
double HydraulicActuatorForce::getValve(const State& s) const {
    return static_cast<const Value<Real>&>(matter_.getDiscreteVariable(s, valve_ix_)).get();
}

void HydraulicActuatorForce::setValve(State& s, double u) const {
    static_cast<Value<Real>&>(matter_.updDiscreteVariable(s, valve_ix_)).upd() =
        saturateValve(params_, u);
}

double HydraulicActuatorForce::getAngle(const State& s) const {
    return q_ix_ >= 0 ? s.getQ()[q_ix_] : mobod_.getOneQ(s, 0);
}

double HydraulicActuatorForce::getRate(const State& s) const {
    return u_ix_ >= 0 ? s.getU()[u_ix_] : mobod_.getOneU(s, 0);
}

void HydraulicActuatorForce::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                                       Vector& mobilityForces) const {
    mobod_.applyOneMobilityForce(s, MobilizerUIndex(0), getTorque(s), mobilityForces);
}

void HydraulicActuatorForce::realizeTopology(State& s) const {
    tau_ix_ = matter_.allocateZ(s, Vector(1, Real(0)));
    valve_ix_ = matter_.allocateDiscreteVariable(s, Stage::Acceleration, new Value<Real>(0));
}

void HydraulicActuatorForce::realizeModel(State& s) const {
    q_ix_ = mobod_.getFirstQIndex(s);
    u_ix_ = mobod_.getFirstUIndex(s);
}

void HydraulicActuatorForce::realizeAcceleration(const State& s) const {
    matter_.updZDot(s)[tau_ix_] =
        torqueRate(params_, getAngle(s), getRate(s), getTorque(s), getValve(s));
}

}  // namespace hydroleg
