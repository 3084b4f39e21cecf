#include "hydroleg/sim/motion_factory.h"

#include "hydroleg/motion/motion_registry.h"

#include <Simbody.h>

namespace hydroleg {

std::unique_ptr<Motion> makeMotion(const Scenario& sc, const RobotModel& model, const Humanoid& robot) {
    MotionContext c;
    c.model = &model;
    c.tick_s = 1.0 / sc.controller.rate_hz;
    c.scenario_file = sc.file;
    c.standing_pelvis = [&robot](const std::array<double, kNumJoints>& q) {
        SimTK::State s = robot.makeStandingState(q);
        robot.system().realize(s, SimTK::Stage::Position);
        const SimTK::Vec3 p = robot.pelvis().getBodyOriginLocation(s);
        return Eigen::Vector3d(p[0], p[1], p[2]);
    };
    return makeMotion(sc.motion, c);
}

}  // namespace hydroleg
