#include "hydroleg/sim/motion_factory.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/tree_kinematics.h"
#include "hydroleg/motion/adaptive_walking.h"
#include "hydroleg/motion/ground_walking.h"
#include "hydroleg/motion/zmp_motion.h"

#include <Simbody.h>

#include <stdexcept>

namespace hydroleg {

using namespace SimTK;

std::unique_ptr<Motion> makeMotion(const Scenario& sc, const RobotModel& model, const Humanoid& robot) {
    std::unique_ptr<Motion> motion;
    const LegGeometry left = model.legGeometry(true), right = model.legGeometry(false);
    switch (sc.motion) {
        case MotionKind::WalkingGait:
            motion = std::make_unique<WalkingGaitMotion>(sc.gait, left, right);
            break;
        case MotionKind::PelvisMotion:
            motion = std::make_unique<PelvisMotion>(sc.pelvis, left, right);
            break;
        case MotionKind::PelvisStep:
            motion = std::make_unique<PelvisStepMotion>(sc.pelvis_step, left, right);
            break;
        case MotionKind::GroundWalking: {
            // the standing stance the walk starts from fixes the pelvis's start
            const JointTargets q0 = pelvisOffsetAngles(left, right, sc.walking.leg_height_m, ::Eigen::Vector3d::Zero());
            State s0 = robot.makeStandingState(q0.q);
            robot.system().realize(s0, SimTK::Stage::Position);
            const Vec3 p0 = robot.pelvis().getBodyOriginLocation(s0);
            const MassCentreFn mass_centre = [tree = TreeKinematics(model.tree, jointNames())](
                                                 const JointTargets& q, const ::Eigen::Vector3d& pelvis, double yaw) {
                const ::Eigen::Vector3d c = tree.massCentre(q.q);  // from the pelvis, upright
                return ::Eigen::Vector3d(pelvis + rotZ(yaw) * c);
            };
            const ::Eigen::Vector3d start(p0[0], p0[1], p0[2]);
            try {
                if (sc.walking.footsteps == FootstepMode::Adaptive)
                    motion = std::make_unique<AdaptiveWalkingMotion>(sc.walking, left, right, model.feet.sole_center_x_m,
                                                                     start, model.gravity_mps2, mass_centre);
                else
                    motion = std::make_unique<GroundWalkingMotion>(sc.walking, left, right, model.feet.sole_center_x_m,
                                                                   start, model.gravity_mps2, mass_centre);
            } catch (const std::invalid_argument& e) {
                throw InputError(sc.file, std::string("motion: ") + e.what());
            }
            break;
        }
        case MotionKind::ZmpControl:
            if (!model.zmp_pendulum)
                throw InputError(model.file, "zmp_control needs the model's zmp_pendulum block "
                                 "(identify it: hydroleg zmp-identify scenarios/zmp_identify.yaml --write)");
            motion = std::make_unique<ZmpControlMotion>(sc.zmp, *model.zmp_pendulum,
                                                        1.0 / sc.controller.rate_hz, left, right);
            break;
    }
    return motion;
}

}  // namespace hydroleg
