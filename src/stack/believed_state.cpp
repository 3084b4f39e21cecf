#include "hydroleg/stack/believed_state.h"

namespace hydroleg {

BelievedState::BelievedState(const RobotModel& nominal, const NominalDynamics& dynamics, bool ground)
    : dynamics_(dynamics),
      legs_{nominal.legGeometry(true), nominal.legGeometry(false)},
      tree_(nominal.tree, jointNames()),
      sole_sensor_(nominal.soleSensor()),
      ground_(ground) {
    const PelvisPose welded = dynamics.weldedPelvis();  // for the feet in the air
    at_.position = welded.position;
    at_.orientation = welded.orientation;
}

void BelievedState::update(const BaseEstimate* base, const SensorReadings& read) {
    at_.angle = read.angle;
    at_.rate = read.rate;
    at_.floating = base && ground_;
    if (at_.floating) {
        at_.orientation = base->orientation;
        at_.position = base->position;
        at_.velocity = base->velocity;
        at_.angvel = at_.orientation * read.gyro;  // the gyro's rate is in the pelvis frame
    }
    const Eigen::Matrix3d R = at_.orientation.toRotationMatrix();
    for (int f = 0; f < 2; ++f) {
        LegAngles q;
        for (int k = 0; k < kJointsPerLeg; ++k) q[k] = at_.angle[f * kJointsPerLeg + k];
        const FootPose in_pelvis = legForwardKinematics(legs_[f], q);
        feet_[f].ankle = at_.position + R * in_pelvis.ankle;
        feet_[f].R = R * in_pelvis.R;
    }
}

FootWrench BelievedState::soleWrench(int foot, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) const {
    FootWrench w;
    w.origin = feet_[foot].ankle + feet_[foot].R * sole_sensor_;
    w.force = feet_[foot].R * force;
    w.moment = feet_[foot].R * moment;
    return w;
}

Eigen::Vector3d BelievedState::massCentre() const {
    return at_.position + at_.orientation * tree_.massCentre(at_.angle);
}

std::array<double, kNumJoints> BelievedState::supportTorques(const std::array<double, 2>& share,
                                                             const Eigen::Vector3d& pelvis_accel,
                                                             const std::array<double, kNumJoints>& joint_accel) const {
    return dynamics_.supportTorques(at_, share, pelvis_accel, joint_accel);
}

}  // namespace hydroleg
