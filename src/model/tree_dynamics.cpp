#include "hydroleg/model/tree_dynamics.h"

#include <stdexcept>

namespace hydroleg {

TreeDynamics::TreeDynamics(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated,
                           const Eigen::Vector3d& gravity)
    : joints_(treeJoints(tree, actuated, "TreeDynamics")), gravity_(gravity) {
    for (const UrdfLink& l : tree.links) {
        names_.push_back(l.name);
        mass_.push_back(l.mass);
        com_.push_back(l.com);
        inertia_.push_back(0.5 * (l.inertia_com + l.inertia_com.transpose()));  // as Simbody's body
    }
    std::vector<bool> used(kNumJoints, false);
    for (const TreeJoint& j : joints_)
        if (j.angle >= 0) used[j.angle] = true;
    for (int a = 0; a < kNumJoints; ++a)
        if (!used[a]) throw std::invalid_argument("TreeDynamics: no revolute joint " + actuated[a]);
    const std::size_t n = tree.links.size();
    R_.resize(n);
    for (auto* v : {&p_, &z_, &own_f_, &own_n_, &f_, &n_, &w_, &v_, &al_, &a_}) v->assign(n, Eigen::Vector3d::Zero());
}

int TreeDynamics::linkIndex(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
        if (names_[i] == name) return int(i);
    throw std::invalid_argument("TreeDynamics: no link " + name);
}

void TreeDynamics::compute(const RootMotion& root, const std::array<double, kNumJoints>& q,
                           const std::array<double, kNumJoints>& qd, const std::array<double, kNumJoints>& qdd) {
    const std::size_t n = names_.size();
    std::vector<Eigen::Vector3d>& w = w_;
    std::vector<Eigen::Vector3d>& v = v_;
    std::vector<Eigen::Vector3d>& al = al_;
    std::vector<Eigen::Vector3d>& a = a_;
    R_[0] = root.R;
    p_[0] = root.position;
    w[0] = root.angvel;
    v[0] = root.velocity;
    al[0] = root.angaccel;
    a[0] = root.accel;
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const TreeJoint& j = joints_[i];
        const std::size_t c = i + 1, P = std::size_t(j.parent);
        const Eigen::Matrix3d R_joint = j.frame(R_[P]);
        const Eigen::Vector3d r = R_[P] * j.origin_p;  // parent's origin → the joint (= the child's origin)
        p_[c] = p_[P] + r;
        const Eigen::Vector3d wxr = w[P].cross(r);
        v[c] = v[P] + wxr;
        a[c] = a[P] + al[P].cross(r) + w[P].cross(wxr);
        if (j.angle >= 0) {
            const double qd_j = qd[j.angle];
            z_[c] = R_joint * j.axis.axis;
            R_[c] = j.axis.turned(R_joint, q[j.angle]);
            const Eigen::Vector3d wz = z_[c] * qd_j;
            w[c] = w[P] + wz;
            al[c] = al[P] + z_[c] * qdd[j.angle] + w[P].cross(wz);
        } else {
            z_[c].setZero();
            R_[c] = R_joint;
            w[c] = w[P];
            al[c] = al[P];
        }
    }
    for (std::size_t b = 0; b < n; ++b) {
        if (mass_[b] == 0) {
            own_f_[b].setZero();
            own_n_[b].setZero();
            continue;
        }
        const Eigen::Matrix3d& R = R_[b];
        const Eigen::Vector3d rc = R * com_[b];  // origin → mass centre, world
        const Eigen::Vector3d a_c = a[b] + al[b].cross(rc) + w[b].cross(w[b].cross(rc));
        own_f_[b] = mass_[b] * (a_c - gravity_);
        // the world inertia R·I·Rᵀ applied to a vector as three products, not formed
        const Eigen::Vector3d Iw = R * (inertia_[b] * (R.transpose() * w[b]));
        const Eigen::Vector3d Ial = R * (inertia_[b] * (R.transpose() * al[b]));
        own_n_[b] = Ial + w[b].cross(Iw) + rc.cross(own_f_[b]);
    }
}

void TreeDynamics::apply(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& moment_about_at,
                         const Eigen::Vector3d& at) {
    own_f_[link] -= force;
    own_n_[link] -= moment_about_at + (at - p_[link]).cross(force);
}

std::array<double, kNumJoints> TreeDynamics::jointTorques() {
    f_ = own_f_;
    n_ = own_n_;
    std::array<double, kNumJoints> tau{};
    for (std::size_t i = joints_.size(); i-- > 0;) {
        const std::size_t c = i + 1, P = std::size_t(joints_[i].parent);
        if (joints_[i].angle >= 0) tau[joints_[i].angle] = z_[c].dot(n_[c]);
        f_[P] += f_[c];
        n_[P] += n_[c] + (p_[c] - p_[P]).cross(f_[c]);
    }
    return tau;
}

}  // namespace hydroleg
