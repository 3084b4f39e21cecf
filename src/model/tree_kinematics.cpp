#include "hydroleg/model/tree_kinematics.h"

#include <stdexcept>

namespace hydroleg {

TreeKinematics::TreeKinematics(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated)
    : joints_(treeJoints(tree, actuated, "TreeKinematics")) {
    for (const UrdfLink& l : tree.links) {
        mass_.push_back(l.mass);
        com_.push_back(l.com);
        total_mass_ += l.mass;
    }
    if (!(total_mass_ > 0)) throw std::invalid_argument("TreeKinematics: the tree has no mass");
}

void TreeKinematics::linkPoses(const std::array<double, kNumJoints>& q, std::vector<Eigen::Isometry3d>& X) const {
    X.resize(joints_.size() + 1);
    X[0].setIdentity();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const TreeJoint& j = joints_[i];
        const Eigen::Isometry3d& P = X[j.parent];
        X[i + 1].translation() = P.translation() + P.linear() * j.origin_p;
        const Eigen::Matrix3d R = j.frame(P.linear());
        X[i + 1].linear() = j.angle >= 0 ? j.axis.turned(R, q[j.angle]) : R;
        X[i + 1].makeAffine();
    }
}

Eigen::Vector3d TreeKinematics::massCentre(const std::array<double, kNumJoints>& q) const {
    std::vector<Eigen::Isometry3d>& X = poses_;
    linkPoses(q, X);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t b = 0; b < X.size(); ++b) sum += mass_[b] * (X[b] * com_[b]);
    return sum / total_mass_;
}

std::array<double, kNumJoints> TreeKinematics::holdingTorques(const std::array<double, kNumJoints>& q,
                                                              const Eigen::Vector3d& g) const {
    std::vector<Eigen::Isometry3d>& X = poses_;
    linkPoses(q, X);
    // each link's subtree: its mass and first mass moment, children folded into parents
    std::vector<double>& m = subtree_mass_;
    m = mass_;
    std::vector<Eigen::Vector3d>& s = subtree_moment_;
    s.resize(X.size());
    for (std::size_t b = 0; b < X.size(); ++b) s[b] = mass_[b] * (X[b] * com_[b]);
    for (std::size_t i = joints_.size(); i-- > 0;) {
        m[joints_[i].parent] += m[i + 1];
        s[joints_[i].parent] += s[i + 1];
    }
    std::array<double, kNumJoints> tau{};
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const TreeJoint& j = joints_[i];
        if (j.angle < 0) continue;
        const Eigen::Vector3d p = X[i + 1].translation(), axis = X[i + 1].linear() * j.axis.axis;
        tau[j.angle] = -axis.dot((s[i + 1] - m[i + 1] * p).cross(g));  // gravity's moment, held
    }
    return tau;
}

}  // namespace hydroleg
