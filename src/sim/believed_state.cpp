#include "hydroleg/sim/believed_state.h"

namespace hydroleg {

using namespace SimTK;

namespace {
Vec3 toVec3(const Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
}  // namespace

BelievedState::BelievedState(const Humanoid& nominal)
    : nominal_(nominal),
      legs_{nominal.model().legGeometry(true), nominal.model().legGeometry(false)},
      tree_(nominal.model().tree, jointNames()),
      sole_sensor_(nominal.model().soleSensor()) {
    nominal_.system().realizeTopology();
    s_ = nominal_.system().getDefaultState();
    nominal_.system().realize(s_, Stage::Position);
    // the welded pelvis's pose, for the feet in the air
    const Transform& X = nominal_.pelvis().getBodyTransform(s_);
    position_ = toEigen(X.p());
    const Quaternion q = X.R().convertRotationToQuaternion();
    orientation_ = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

void BelievedState::update(const BaseEstimate* base, const SensorReadings& read) {
    angle_ = read.angle;
    rate_ = read.rate;
    floating_ = base && nominal_.support() == Support::Ground;
    if (floating_) {
        orientation_ = base->orientation;
        position_ = base->position;
        velocity_ = base->velocity;
        angvel_ = orientation_ * read.gyro;  // the gyro's rate is in the pelvis frame
    }
    const Eigen::Matrix3d R = orientation_.toRotationMatrix();
    for (int f = 0; f < 2; ++f) {
        LegAngles q;
        for (int k = 0; k < kJointsPerLeg; ++k) q[k] = angle_[f * kJointsPerLeg + k];
        const FootPose in_pelvis = legForwardKinematics(legs_[f], q);
        feet_[f].ankle = position_ + R * in_pelvis.ankle;
        feet_[f].R = R * in_pelvis.R;
    }
    synced_ = false;
}

FootWrench BelievedState::soleWrench(int foot, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) const {
    FootWrench w;
    w.origin = feet_[foot].ankle + feet_[foot].R * sole_sensor_;
    w.force = feet_[foot].R * force;
    w.moment = feet_[foot].R * moment;
    return w;
}

const State& BelievedState::state(Stage stage) const {
    if (!synced_) {  // one write of q and u (setOneQ per joint would invalidate the state 14 times)
        Vector& q = s_.updQ();
        Vector& u = s_.updU();
        for (int i = 0; i < kNumJoints; ++i) {
            const MobilizedBody& b = nominal_.jointBody(i);
            q[b.getFirstQIndex(s_)] = angle_[i];
            u[b.getFirstUIndex(s_)] = rate_[i];
        }
        if (floating_) {
            const MobilizedBody& pelvis = nominal_.pelvis();
            const Rotation R(Quaternion(orientation_.w(), orientation_.x(), orientation_.y(), orientation_.z()));
            pelvis.setQToFitTransform(s_, Transform(R, toVec3(position_)));
            pelvis.setUToFitVelocity(s_, SpatialVec(toVec3(angvel_), toVec3(velocity_)));
        }
        synced_ = true;
    }
    nominal_.system().realize(s_, stage);
    return s_;
}

Eigen::Vector3d BelievedState::massCentre() const {
    return position_ + orientation_ * tree_.massCentre(angle_);
}

std::array<double, kNumJoints> BelievedState::supportTorques(const std::array<double, 2>& share,
                                                             const Eigen::Vector3d& pelvis_accel,
                                                             const std::array<double, kNumJoints>& joint_accel) const {
    return nominal_.supportTorques(state(Stage::Velocity), share, pelvis_accel, joint_accel);
}

}  // namespace hydroleg
