#include "hydroleg/stack/tree_nominal_dynamics.h"

namespace hydroleg {

TreeNominalDynamics::TreeNominalDynamics(const RobotModel& nominal, bool ground, const PelvisPose& welded)
    : tree_(nominal.tree, jointNames(), Eigen::Vector3d(0, 0, -nominal.gravity_mps2)),
      ground_(ground),
      welded_(welded),
      foot_{tree_.linkIndex("l_foot"), tree_.linkIndex("r_foot")},
      sole_(nominal.soleCentre()) {}

std::array<double, kNumJoints> TreeNominalDynamics::supportTorques(const BelievedConfiguration& at,
                                                                   const std::array<double, 2>& share,
                                                                   const Eigen::Vector3d& pelvis_accel,
                                                                   const std::array<double, kNumJoints>& joint_accel) const {
    RootMotion root;
    if (at.floating) {
        root.R = at.orientation.toRotationMatrix();
        root.position = at.position;
        root.angvel = at.angvel;
        root.velocity = at.velocity;
    } else {
        root.R = welded_.orientation.toRotationMatrix();
        root.position = welded_.position;
    }
    if (ground_) root.accel = pelvis_accel;  // the pelvis's angular acceleration is taken as 0
    tree_.compute(root, at.angle, at.rate, joint_accel);
    std::array<double, kNumJoints> tau = tree_.jointTorques();
    if (!ground_) return tau;
    // What the free pelvis still needs (moment about its origin, force) is the ground's push W.
    // It goes to the feet by the shares: force share·F at each sole centre, and share·(W's moment
    // about the shares' centre of pressure c), together exactly W.
    const Eigen::Vector3d F = tree_.rootForce();
    std::array<Eigen::Vector3d, 2> sole;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int f = 0; f < 2; ++f) {
        sole[f] = tree_.origin(foot_[f]) + tree_.rotation(foot_[f]) * sole_;
        c += share[f] * sole[f];
    }
    const Eigen::Vector3d M_c = tree_.rootMoment() + (root.position - c).cross(F);
    for (int f = 0; f < 2; ++f) tree_.apply(foot_[f], share[f] * F, share[f] * M_c, sole[f]);
    return tree_.jointTorques();
}

}  // namespace hydroleg
