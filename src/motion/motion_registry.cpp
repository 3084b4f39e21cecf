#include "hydroleg/motion/motion_registry.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/tree_kinematics.h"
#include "hydroleg/motion/adaptive_walking.h"
#include "hydroleg/motion/ground_walking.h"
#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/motion/zmp_motion.h"
#include "hydroleg/util/registry.h"

#include <stdexcept>

namespace hydroleg {

namespace {

LegGeometry leg(const MotionContext& c, bool left) { return c.model->legGeometry(left); }

std::unique_ptr<Motion> makeWalkingGait(const MotionSettings& s, const MotionContext& c) {
    return std::make_unique<WalkingGaitMotion>(s.gait, leg(c, true), leg(c, false));
}

std::unique_ptr<Motion> makePelvisMotion(const MotionSettings& s, const MotionContext& c) {
    return std::make_unique<PelvisMotion>(s.pelvis, leg(c, true), leg(c, false));
}

std::unique_ptr<Motion> makePelvisStep(const MotionSettings& s, const MotionContext& c) {
    return std::make_unique<PelvisStepMotion>(s.pelvis_step, leg(c, true), leg(c, false));
}

std::unique_ptr<Motion> makeZmpControl(const MotionSettings& s, const MotionContext& c) {
    if (!c.model->zmp_pendulum)
        throw InputError(c.model->file, "zmp_control needs the model's zmp_pendulum block "
                                        "(identify it: hydroleg zmp-identify scenarios/zmp_identify.yaml --write)");
    return std::make_unique<ZmpControlMotion>(s.zmp, *c.model->zmp_pendulum, c.tick_s, leg(c, true), leg(c, false));
}

std::unique_ptr<Motion> makeGroundWalking(const MotionSettings& s, const MotionContext& c) {
    const RobotModel& model = *c.model;
    const LegGeometry left = leg(c, true), right = leg(c, false);
    // the standing stance the walk starts from fixes the pelvis's start
    const JointTargets q0 = pelvisOffsetAngles(left, right, s.walking.leg_height_m, Eigen::Vector3d::Zero());
    const Eigen::Vector3d start = c.standing_pelvis(q0.q);
    const MassCentreFn mass_centre = [tree = TreeKinematics(model.tree, jointNames())](
                                         const JointTargets& q, const Eigen::Vector3d& pelvis, double yaw) {
        const Eigen::Vector3d m = tree.massCentre(q.q);  // from the pelvis, upright
        return Eigen::Vector3d(pelvis + rotZ(yaw) * m);
    };
    try {
        if (s.walking.footsteps == FootstepMode::Adaptive)
            return std::make_unique<AdaptiveWalkingMotion>(s.walking, left, right, model.feet.sole_center_x_m, start,
                                                           model.gravity_mps2, mass_centre);
        return std::make_unique<GroundWalkingMotion>(s.walking, left, right, model.feet.sole_center_x_m, start,
                                                     model.gravity_mps2, mass_centre);
    } catch (const std::invalid_argument& e) {
        throw InputError(c.scenario_file, std::string("motion: ") + e.what());
    }
}

}  // namespace

const std::vector<MotionEntry>& motionEntries() {
    static const std::vector<MotionEntry> entries = {
        {"walking_gait", MotionKind::WalkingGait, true, readWalkingGaitKeys, makeWalkingGait},
        {"up_down", MotionKind::PelvisMotion, false, readUpDownKeys, makePelvisMotion},
        {"side_to_side", MotionKind::PelvisMotion, false, readSideToSideKeys, makePelvisMotion},
        {"pelvis_step", MotionKind::PelvisStep, false, readPelvisStepKeys, makePelvisStep},
        {"zmp_control", MotionKind::ZmpControl, false, readZmpControlKeys, makeZmpControl},
        {"ground_walking", MotionKind::GroundWalking, false, readGroundWalkingKeys, makeGroundWalking},
    };
    return entries;
}

std::vector<std::string> motionNames() { return entryNames(motionEntries()); }

const MotionEntry& motionEntry(const std::string& name) {
    if (const MotionEntry* e = findEntry(motionEntries(), name)) return *e;
    throw std::invalid_argument("no motion named " + name);
}

std::unique_ptr<Motion> makeMotion(const MotionSettings& s, const MotionContext& c) {
    if (!c.model) throw std::logic_error("makeMotion: the context has no model");
    return motionEntry(s.type).make(s, c);
}

}  // namespace hydroleg
