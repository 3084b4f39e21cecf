#include "hydroleg/model/tree_kinematics.h"

#include <stdexcept>

namespace hydroleg {

TreeKinematics::TreeKinematics(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated) {
    if (tree.links.size() != tree.joints.size() + 1)
        throw std::invalid_argument("TreeKinematics: a tree has one joint per link but the root");
    auto linkIndex = [&](const std::string& name) {
        for (std::size_t i = 0; i < tree.links.size(); ++i)
            if (tree.links[i].name == name) return int(i);
        throw std::invalid_argument("TreeKinematics: no link " + name);
    };
    for (const UrdfLink& l : tree.links) {
        mass_.push_back(l.mass);
        com_.push_back(l.com);
        total_mass_ += l.mass;
    }
    for (std::size_t i = 0; i < tree.joints.size(); ++i) {
        const UrdfJoint& j = tree.joints[i];
        if (linkIndex(j.child) != int(i) + 1) throw std::invalid_argument("TreeKinematics: links out of joint order");
        Joint k;
        k.parent = linkIndex(j.parent);
        if (k.parent > int(i)) throw std::invalid_argument("TreeKinematics: a parent after its child");
        k.origin = Eigen::Isometry3d::Identity();
        k.origin.linear() = j.origin_R;
        k.origin.translation() = j.origin_xyz;
        k.axis = j.axis.normalized();
        if (j.revolute)
            for (std::size_t a = 0; a < actuated.size(); ++a)
                if (actuated[a] == j.name) k.angle = int(a);
        joints_.push_back(k);
    }
    if (!(total_mass_ > 0)) throw std::invalid_argument("TreeKinematics: the tree has no mass");
}

void TreeKinematics::linkPoses(const std::array<double, kNumJoints>& q, std::vector<Eigen::Isometry3d>& X) const {
    X.resize(joints_.size() + 1);
    X[0].setIdentity();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const Joint& j = joints_[i];
        X[i + 1] = X[j.parent] * j.origin;
        if (j.angle >= 0) X[i + 1].linear() *= Eigen::AngleAxisd(q[j.angle], j.axis).toRotationMatrix();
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
        const Joint& j = joints_[i];
        if (j.angle < 0) continue;
        const Eigen::Vector3d p = X[i + 1].translation(), axis = X[i + 1].linear() * j.axis;
        tau[j.angle] = -axis.dot((s[i + 1] - m[i + 1] * p).cross(g));  // gravity's moment, held
    }
    return tau;
}

}  // namespace hydroleg
