#include "hydroleg/controller_handler.h"

#include <cmath>

namespace hydroleg {

using namespace SimTK;

ControlPlan makeControlPlan(const RobotModel& model, GainMode fixed_mode, bool paper_knee_gains) {
    ControlPlan plan;
    plan.fixed_mode = fixed_mode;
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& name = jointNames()[i];
        plan.gains[i] = (paper_knee_gains && jointGroup(name) == "knee_pitch")
                            ? model.paper_knee_gains
                            : model.group(name).gains;
    }
    return plan;
}

JointControllerHandler::JointControllerHandler(const Humanoid& robot, const Motion& motion,
                                               const ControlPlan& plan, double rate_hz,
                                               double settle_s, TickObserver* observer)
    : PeriodicEventHandler(1.0 / rate_hz),
      robot_(robot),
      motion_(motion),
      plan_(plan),
      settle_s_(settle_s),
      observer_(observer) {}

bool JointControllerHandler::update(State& s) const {
    const double t = s.getTime();
    if (std::abs(t - last_tick_) < 1e-12) return true;  // this tick was already handled
    last_tick_ = t;
    robot_.system().realize(s, Stage::Velocity);

    TickSample sample;
    sample.time = t;
    const JointTargets target = motion_.targets(t - settle_s_);
    const double blend = blendOf(plan_.fixed_mode);
    sample.l_blend = sample.r_blend = blend;
    for (int i = 0; i < kNumJoints; ++i) {
        const HydraulicActuatorForce& act = robot_.actuator(i);
        const double theta = act.getAngle(s), rate = act.getRate(s), tau = act.getTorque(s);
        const GainRow k = blendGains(plan_.gains[i], i < kJointsPerLeg ? sample.l_blend
                                                                       : sample.r_blend);
        act.setValve(s, stateFeedback(k, target.q[i], theta, rate, tau));
        sample.des[i] = target.q[i];
        sample.pos[i] = theta;
        sample.vel[i] = rate;
        sample.tau[i] = tau;
        sample.u[i] = act.getValve(s);
    }
    sample.pelvis = robot_.pelvis().getBodyOriginLocation(s);
    return observer_ ? observer_->onTick(sample) : true;
}

void JointControllerHandler::handleEvent(State& s, Real, bool& shouldTerminate) const {
    if (!update(s)) shouldTerminate = true;
}

}  // namespace hydroleg
