#include "hydroleg/sim/simbody_dynamics.h"
#include "hydroleg/sim/eigen_simtk.h"

namespace hydroleg {

using namespace SimTK;

PelvisPose weldedPelvisPose(const Humanoid& robot) {
    robot.system().realizeTopology();
    State s = robot.system().getDefaultState();
    robot.system().realize(s, Stage::Position);
    const Transform& X = robot.pelvis().getBodyTransform(s);
    PelvisPose welded;
    welded.position = toEigen(X.p());
    const Quaternion q = X.R().convertRotationToQuaternion();
    welded.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    return welded;
}

SimbodyNominalDynamics::SimbodyNominalDynamics(const NominalHumanoid& nominal)
    : nominal_(nominal.humanoid()), welded_(weldedPelvisPose(nominal.humanoid())) {
    s_ = nominal_.system().getDefaultState();
}

const State& SimbodyNominalDynamics::state(const BelievedConfiguration& at, Stage stage) const {
    // one write of q and u (setOneQ per joint would invalidate the state 14 times)
    Vector& q = s_.updQ();
    Vector& u = s_.updU();
    for (int i = 0; i < kNumJoints; ++i) {
        const MobilizedBody& b = nominal_.jointBody(i);
        q[b.getFirstQIndex(s_)] = at.angle[i];
        u[b.getFirstUIndex(s_)] = at.rate[i];
    }
    if (at.floating) {
        const MobilizedBody& pelvis = nominal_.pelvis();
        const Rotation R(Quaternion(at.orientation.w(), at.orientation.x(), at.orientation.y(), at.orientation.z()));
        pelvis.setQToFitTransform(s_, Transform(R, toVec3(at.position)));
        pelvis.setUToFitVelocity(s_, SpatialVec(toVec3(at.angvel), toVec3(at.velocity)));
    }
    nominal_.system().realize(s_, stage);
    return s_;
}

std::array<double, kNumJoints> SimbodyNominalDynamics::supportTorques(const BelievedConfiguration& at,
                                                                      const std::array<double, 2>& share,
                                                                      const Eigen::Vector3d& pelvis_accel,
                                                                      const std::array<double, kNumJoints>& joint_accel) const {
    return nominal_.supportTorques(state(at, Stage::Velocity), share, pelvis_accel, joint_accel);
}

}  // namespace hydroleg
