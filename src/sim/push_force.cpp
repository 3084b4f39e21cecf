#include "hydroleg/sim/push_force.h"

namespace hydroleg {

using namespace SimTK;

PushForce::PushForce(std::vector<Applied> pushes) : pushes_(std::move(pushes)) {
    for (const Applied& a : pushes_) validate(a.push);
}

void PushForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
    const double t = s.getTime();
    for (const Applied& a : pushes_) {
        if (!pushActive(a.push, t)) continue;
        const Vec3 f(a.push.force_N.x(), a.push.force_N.y(), a.push.force_N.z());
        const Vec3 r = a.body.getBodyRotation(s) * Vec3(a.push.point.x(), a.push.point.y(), a.push.point.z());
        bodyForces[a.body.getMobilizedBodyIndex()] += SpatialVec(r % f, f);
    }
}

Eigen::Vector3d PushForce::totalForce(double t) const {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const Applied& a : pushes_)
        if (pushActive(a.push, t)) f += a.push.force_N;
    return f;
}

}  // namespace hydroleg
