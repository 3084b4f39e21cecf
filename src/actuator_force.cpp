#include "hydroleg/actuator_force.h"

namespace hydroleg {

using namespace SimTK;

HydraulicActuatorForce::HydraulicActuatorForce(const MobilizedBody& mobod,
                                               const ActuatorParams& params)
    : matter_(mobod.getMatterSubsystem()), mobod_(mobod), params_(params) {
    validate(params_);
}

double HydraulicActuatorForce::getTorque(const State& s) const { return matter_.getZ(s)[tau_ix_]; }

void HydraulicActuatorForce::setTorque(State& s, double tau) const { matter_.updZ(s)[tau_ix_] = tau; }

double HydraulicActuatorForce::getValve(const State& s) const {
    return Value<Real>::downcast(matter_.getDiscreteVariable(s, valve_ix_));
}

void HydraulicActuatorForce::setValve(State& s, double u) const {
    Value<Real>::updDowncast(matter_.updDiscreteVariable(s, valve_ix_)) = saturateValve(params_, u);
}

double HydraulicActuatorForce::getAngle(const State& s) const { return mobod_.getOneQ(s, 0); }

double HydraulicActuatorForce::getRate(const State& s) const { return mobod_.getOneU(s, 0); }

void HydraulicActuatorForce::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                                       Vector& mobilityForces) const {
    mobod_.applyOneMobilityForce(s, MobilizerUIndex(0), getTorque(s), mobilityForces);
}

void HydraulicActuatorForce::realizeTopology(State& s) const {
    tau_ix_ = matter_.allocateZ(s, Vector(1, Real(0)));
    valve_ix_ = matter_.allocateDiscreteVariable(s, Stage::Acceleration, new Value<Real>(0));
}

void HydraulicActuatorForce::realizeAcceleration(const State& s) const {
    matter_.updZDot(s)[tau_ix_] =
        torqueRate(params_, getAngle(s), getRate(s), getTorque(s), getValve(s));
}

}  // namespace hydroleg
