// Converting vectors between Eigen (the math below sim/) and SimTK (the plant in Simbody).
#pragma once

#include <Eigen/Core>
#include <Simbody.h>

namespace hydroleg {

inline SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace hydroleg
