#include "hydroleg/model/tree_joints.h"

#include <stdexcept>

namespace hydroleg {

std::vector<TreeJoint> treeJoints(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated,
                                  const std::string& who) {
    if (tree.links.size() != tree.joints.size() + 1)
        throw std::invalid_argument(who + ": a tree has one joint per link but the root");
    auto linkIndex = [&](const std::string& name) {
        for (std::size_t i = 0; i < tree.links.size(); ++i)
            if (tree.links[i].name == name) return int(i);
        throw std::invalid_argument(who + ": no link " + name);
    };
    std::vector<TreeJoint> out;
    for (std::size_t i = 0; i < tree.joints.size(); ++i) {
        const UrdfJoint& j = tree.joints[i];
        if (linkIndex(j.child) != int(i) + 1) throw std::invalid_argument(who + ": links out of joint order");
        TreeJoint k;
        k.parent = linkIndex(j.parent);
        if (k.parent > int(i)) throw std::invalid_argument(who + ": a parent after its child");
        k.origin_R = j.origin_R;
        k.origin_p = j.origin_xyz;
        k.turned = !j.origin_R.isIdentity(0.0);
        k.axis = JointAxis(j.axis);
        if (j.revolute)
            for (std::size_t a = 0; a < actuated.size(); ++a)
                if (actuated[a] == j.name) k.angle = int(a);
        out.push_back(k);
    }
    return out;
}

}  // namespace hydroleg
