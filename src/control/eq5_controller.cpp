#include "hydroleg/control/eq5_controller.h"


namespace hydroleg {

Eq5Controller::Eq5Controller(const Eq5Config& config)
    : config_(config),
      schedule_(config.schedule, config.tick_s) {}

void Eq5Controller::step(const ControlInput& in, ControlOutput& out) {
    const LegBlends b = schedule_.update(in.zmp_valid, in.zmp_y, in.zmp_D);
    out.l_blend = b.left;
    out.r_blend = b.right;
    const PlannedFeedforward* plan = config_.feedforward ? in.plan : nullptr;
    for (int i = 0; i < kNumJoints; ++i) {
        GainRow k = blendGains(config_.gains[i], i < kJointsPerLeg ? b.left : b.right);
        if (plan) k.k4 = 0;  // the feed-forward carries the steady load in k4's place
        double u = stateFeedback(k, in.target[i], in.angle[i], in.rate[i], in.torque[i]);
        if (plan)
            u = u + loadFeedforward(k, config_.actuators[i], in.angle[i], plan->torque[i]) +
                rateFeedforward(k, config_.actuators[i], in.angle[i], plan->rate[i]);
        out.valve[i] = u;
        out.k1[i] = k.k1;
        out.k2[i] = k.k2;
        out.k3[i] = k.k3;
    }
}

ControllerEntry eq5ControllerEntry() {
    ControllerEntry e;
    e.name = "eq5";
    e.make = [](const ControlPlan& plan) -> std::unique_ptr<Controller> {
        Eq5Config c;
        c.gains = plan.gains;
        c.actuators = plan.nominal->jointActuators();
        c.schedule = plan.schedule;
        c.feedforward = plan.feedforward;
        c.tick_s = plan.tick_s;
        return std::make_unique<Eq5Controller>(c);
    };
    return e;
}

}  // namespace hydroleg
