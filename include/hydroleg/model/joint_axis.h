// A revolute joint's axis, and a rotation matrix turned about it. The shipped tree's axes are all
// x, y or z of their joint frames, and a turn about one of those changes two columns of the
// matrix by its cosine and sine: 12 products instead of a 3×3 product and Eigen's general
// axis-angle matrix (model/tree_kinematics.h and model/tree_dynamics.h do it for every link at
// every call). Any other axis takes Eigen's general form.
#pragma once

#include <Eigen/Geometry>

#include <cmath>

namespace hydroleg {

struct JointAxis {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit
    int unit = 2;  ///< 0, 1, 2: the axis is +x, +y or +z exactly; -1: any other

    JointAxis() = default;
    explicit JointAxis(const Eigen::Vector3d& a) : axis(a.normalized()), unit(-1) {
        for (int k = 0; k < 3; ++k)
            if (axis == Eigen::Vector3d::Unit(k)) unit = k;
    }

    /// R·Rot(axis, q): R turned by q about the axis in R's own frame.
    Eigen::Matrix3d turned(const Eigen::Matrix3d& R, double q) const {
        if (unit < 0) return R * Eigen::AngleAxisd(q, axis).toRotationMatrix();
        const double c = std::cos(q), s = std::sin(q);
        const int i = (unit + 1) % 3, j = (unit + 2) % 3;  // the columns that turn, in right-hand order
        Eigen::Matrix3d out;
        out.col(unit) = R.col(unit);
        out.col(i) = c * R.col(i) + s * R.col(j);
        out.col(j) = c * R.col(j) - s * R.col(i);
        return out;
    }
};

}  // namespace hydroleg
