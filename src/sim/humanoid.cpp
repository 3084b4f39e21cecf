#include "hydroleg/sim/humanoid.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/sim/eigen_simtk.h"

#include <stdexcept>

namespace hydroleg {

using namespace SimTK;

namespace {

// Column by column: SimTK's Mat(i, j) goes through a strided row view that extends past the
// matrix for the last rows, which clang's UBSan reports (the scenario fuzzer's first finding).
Mat33 toMat33(const ::Eigen::Matrix3d& m) {
    Mat33 out;
    for (int c = 0; c < 3; ++c) out.col(c) = Vec3(m(0, c), m(1, c), m(2, c));
    return out;
}

Body::Rigid makeBody(const UrdfLink& link) {
    // URDF gives the inertia about the mass centre; Simbody wants it about the body origin.
    const Vec3 com = toVec3(link.com);
    const Inertia I_com(toMat33(0.5 * (link.inertia_com + link.inertia_com.transpose())));
    Body::Rigid body(MassProperties(link.mass, com, I_com.shiftFromMassCenter(com, link.mass)));
    // What the renderer draws (robot_scene.h): the URDF's visual box, or a joint housing for
    // the small links between the axes of a hip or an ankle.
    if (link.has_box)
        body.addDecoration(Transform(toVec3(link.box_center)),
                           DecorativeBrick(toVec3(0.5 * link.box_size)).setColor(Vec3(0.62, 0.64, 0.68)));
    else
        body.addDecoration(Transform(), DecorativeSphere(0.045).setColor(Vec3(0.45, 0.46, 0.50)));
    return body;
}

}  // namespace

Humanoid::Humanoid(const RobotModel& model, Support support, double pelvis_height_m, const Terrain& terrain,
                   const std::vector<Push>& pushes)
    : model_(model), support_(support), matter_(system_), forces_(system_) {
    gravity_ = Force::Gravity(forces_, matter_, UnitVec3(0, 0, -1), model.gravity_mps2);
    addBodies(pelvis_height_m);
    findFallBodies();
    addJointForces();
    addGroundAndPushes(terrain, pushes);
    system_.realizeTopology();
}

void Humanoid::addBodies(double pelvis_height_m) {
    const UrdfTree& tree = model_.tree;
    const UrdfLink& root = tree.link(tree.root);
    if (support_ == Support::FixedPelvis)
        bodies_[root.name] = MobilizedBody::Weld(
            matter_.Ground(), Transform(Vec3(0, 0, pelvis_height_m)), makeBody(root), Transform());
    else
        bodies_[root.name] = MobilizedBody::Free(matter_.Ground(), Transform(), makeBody(root), Transform());
    for (const UrdfJoint& j : tree.joints) {
        const UrdfLink& child = tree.link(j.child);
        MobilizedBody& parent = bodies_.at(j.parent);
        const Rotation R_align(UnitVec3(toVec3(j.axis)), ZAxis);  // mobilizer z along the axis
        const Transform X_PF(Rotation(toMat33(j.origin_R)) * R_align, toVec3(j.origin_xyz));
        const Transform X_BM(R_align, Vec3(0));
        if (j.revolute)
            bodies_[child.name] = MobilizedBody::Pin(parent, X_PF, makeBody(child), X_BM);
        else
            bodies_[child.name] = MobilizedBody::Weld(parent, X_PF, makeBody(child), X_BM);
    }
}

// The bodies whose touching the ground is a fall: all but the feet and the ankle links, each
// with the corners of its URDF box (or its origin, for a link without one).
void Humanoid::findFallBodies() {
    const UrdfTree& tree = model_.tree;
    for (const auto& [name, mb] : bodies_)
        if (name != "l_foot" && name != "r_foot" && name.find("ankle") == std::string::npos) {
            fall_bodies_.push_back(mb);
            std::vector<Vec3> corners;
            const UrdfLink& link = tree.link(name);
            if (link.has_box) {
                for (int k = 0; k < 8; ++k) {
                    const ::Eigen::Vector3d sign((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
                    corners.push_back(toVec3(link.box_center + 0.5 * link.box_size.cwiseProduct(sign)));
                }
            } else {
                corners.push_back(Vec3(0));
            }
            fall_corners_.push_back(corners);
        }
}

// Every actuated joint's actuator, damping and range stop: one force element.
void Humanoid::addJointForces() {
    const UrdfTree& tree = model_.tree;
    const RobotModel& model = model_;
    std::vector<ActuatedJointSpec> specs;
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& name = jointNames()[i];
        const UrdfJoint& j = tree.joint(name);
        joint_bodies_[i] = bodies_.at(j.child);
        JointPassive passive;
        passive.damping = model.joint_damping;
        passive.lower = j.lower;
        passive.upper = j.upper;
        passive.stop_stiffness = model.limit_stiffness;
        passive.stop_dissipation = model.limit_dissipation;
        specs.push_back({joint_bodies_[i], model.actuator(name), passive});
    }
    auto* joints = new ActuatedJointsForce(matter_, specs);
    Force::Custom(forces_, joints);  // the subsystem owns the element
    joints_ = joints;
}

// On the ground, the soles' contact on the terrain and its anchors' handler; and the pushes.
void Humanoid::addGroundAndPushes(const Terrain& terrain, const std::vector<Push>& pushes) {
    const UrdfTree& tree = model_.tree;
    const RobotModel& model = model_;
    if (support_ == Support::Ground) {
        std::vector<Vec3> points;
        for (const ::Eigen::Vector3d& p : model.solePoints()) points.push_back(toVec3(p));
        auto* contact = new GroundContactForce({{bodies_.at("l_foot"), points},
                                                {bodies_.at("r_foot"), points}},
                                               model.contact, terrain);
        Force::Custom(forces_, contact);
        contact_ = contact;
        addPeriodicHandler(new ContactAnchorHandler(*contact, 1.0 / model.contact.anchor_update_hz));
    } else if (!terrain.flat()) {
        throw std::invalid_argument("terrain needs support: ground");
    }
    if (!pushes.empty()) {
        std::vector<PushForce::Applied> applied;
        for (const Push& p : pushes) {
            const auto it = bodies_.find(p.body);
            if (it == bodies_.end())
                throw std::invalid_argument("push body '" + p.body + "': no such link in " + tree.file);
            applied.push_back({it->second, p});
        }
        auto* push = new PushForce(std::move(applied));
        Force::Custom(forces_, push);
        pushes_ = push;
    }
}

void Humanoid::addPeriodicHandler(PeriodicEventHandler* handler) {
    system_.addEventHandler(handler);
    periodic_.push_back(handler);
}

const MobilizedBody& Humanoid::body(const std::string& link) const {
    const auto it = bodies_.find(link);
    if (it == bodies_.end()) throw std::out_of_range("no body '" + link + "'");
    return it->second;
}

State Humanoid::makeState(const std::array<double, kNumJoints>& q) const {
    State s = system_.getDefaultState();
    for (int i = 0; i < kNumJoints; ++i) joint_bodies_[i].setOneQ(s, 0, q[i]);
    const auto hold = holdingTorques(s);
    for (int i = 0; i < kNumJoints; ++i) joints_->joint(i).setTorque(s, hold[i]);
    system_.realize(s, Stage::Model);
    return s;
}

State Humanoid::makeStandingState(const std::array<double, kNumJoints>& q) const {
    if (!contact_) throw std::logic_error("makeStandingState needs support: ground");
    State s = system_.getDefaultState();
    for (int i = 0; i < kNumJoints; ++i) joint_bodies_[i].setOneQ(s, 0, q[i]);
    // Where the sole points sit relative to the pelvis with the pelvis at the origin.
    pelvis().setQToFitTransform(s, Transform());
    system_.realize(s, Stage::Position);
    // The lowest sole point above the floor under it (the terrain's height, 0 on flat ground).
    double lowest = 1e9;
    const auto pts = model_.solePoints();
    const Terrain& floor = contact_->terrain();
    for (bool left : {true, false})
        for (const auto& p : pts) {
            const Vec3 w = foot(left).findStationLocationInGround(s, toVec3(p));
            lowest = std::min(lowest, w[2] - floor.height(w[0], w[1]));
        }
    // Both soles at the depth where 2·N relaxed pads carry the weight: m·g / (2·N·k_r).
    const double depth = model_.tree.totalMass() * model_.gravity_mps2 /
                         (2.0 * pts.size() * contact_->law().heldStiffness());
    pelvis().setQToFitTransform(s, Transform(Vec3(0, 0, -lowest - depth)));
    system_.realize(s, Stage::Velocity);
    contact_->resetAnchors(s);
    contact_->relaxPads(s);
    const auto hold = holdingTorques(s);
    for (int i = 0; i < kNumJoints; ++i) joints_->joint(i).setTorque(s, hold[i]);
    system_.realize(s, Stage::Model);
    return s;
}

::Eigen::Vector3d Humanoid::massCentre(State& s, const std::array<double, kNumJoints>& q,
                                     const ::Eigen::Vector3d& pelvis) const {
    for (int i = 0; i < kNumJoints; ++i) joint_bodies_[i].setOneQ(s, 0, q[i]);
    this->pelvis().setQToFitTransform(s, Transform(Vec3(pelvis.x(), pelvis.y(), pelvis.z())));
    system_.realize(s, Stage::Position);
    const Vec3 c = matter_.calcSystemMassCenterLocationInGround(s);
    return {c[0], c[1], c[2]};
}

double Humanoid::lowestNonFootHeight(const State& s) const {
    double lowest = 1e9;
    for (std::size_t b = 0; b < fall_bodies_.size(); ++b) {
        const Transform& X_GB = fall_bodies_[b].getBodyTransform(s);  // one lookup per body
        for (const Vec3& c : fall_corners_[b]) lowest = std::min(lowest, (X_GB * c)[2]);
    }
    return lowest;
}

std::array<double, kNumJoints> Humanoid::holdingTorques(const State& s_in) const {
    State s = s_in;
    s.updU() = 0;
    system_.realize(s, Stage::Dynamics);
    // Gravity and the ground contact act on bodies; the other forces are mobility forces.
    const Vector_<SpatialVec>& body_forces = system_.getRigidBodyForces(s, Stage::Dynamics);
    Vector residual;
    matter_.calcResidualForceIgnoringConstraints(s, Vector(s.getNU(), Real(0)), body_forces,
                                                 Vector(s.getNU(), Real(0)), residual);
    std::array<double, kNumJoints> out{};
    for (int i = 0; i < kNumJoints; ++i)
        out[i] = joint_bodies_[i].getOneFromUPartition(s, 0, residual);
    return out;
}

std::array<double, kNumJoints> Humanoid::supportTorques(const State& s, const std::array<double, 2>& share,
                                                        const ::Eigen::Vector3d& pelvis_accel,
                                                        const std::array<double, kNumJoints>& joint_accel) const {
    Vector_<SpatialVec> forces = gravity_.getBodyForces(s);  // Simbody's, cached at Position
    Vector udot(s.getNU(), Real(0));
    for (int i = 0; i < kNumJoints; ++i) joint_bodies_[i].updOneFromUPartition(s, 0, udot) = joint_accel[i];
    const MobilizedBody& pel = pelvis();
    if (support_ == Support::Ground) {  // the free joint's u: angular velocity, then the origin's velocity
        for (int k = 0; k < 3; ++k) pel.updOneFromUPartition(s, 3 + k, udot) = pelvis_accel[k];
    }
    Vector residual;
    const Vector no_mobility_forces(s.getNU(), Real(0));
    matter_.calcResidualForceIgnoringConstraints(s, no_mobility_forces, forces, udot, residual);
    if (support_ == Support::Ground) {
        // What the free joint still needs (moment about the pelvis origin, force) is the ground's
        // push W. It goes to the feet by the shares: force share·F at each sole centre, and
        // share·(W's moment about the shares' centre of pressure c) — together exactly W.
        const int u0 = pel.getFirstUIndex(s);
        const Vec3 M_pelvis(residual[u0], residual[u0 + 1], residual[u0 + 2]);
        const Vec3 F(residual[u0 + 3], residual[u0 + 4], residual[u0 + 5]);
        const Vec3 sole = toVec3(model_.soleCentre());
        std::array<Vec3, 2> at;
        Vec3 c(0);
        for (int f = 0; f < 2; ++f) {
            at[f] = foot(f == 0).findStationLocationInGround(s, sole);
            c += share[f] * at[f];
        }
        const Vec3 M_c = M_pelvis + (pel.getBodyOriginLocation(s) - c) % F;
        for (int f = 0; f < 2; ++f) {
            const MobilizedBody& mb = foot(f == 0);
            const Vec3 push = share[f] * F;
            forces[mb.getMobilizedBodyIndex()] +=
                SpatialVec(share[f] * M_c + (at[f] - mb.getBodyOriginLocation(s)) % push, push);
        }
        matter_.calcResidualForceIgnoringConstraints(s, no_mobility_forces, forces, udot, residual);
    }
    std::array<double, kNumJoints> out{};
    for (int i = 0; i < kNumJoints; ++i) out[i] = joint_bodies_[i].getOneFromUPartition(s, 0, residual);
    return out;
}

std::array<double, kNumJoints> Humanoid::lockedInertias(const State& s_in) const {
    State s = s_in;
    system_.realize(s, Stage::Position);
    Matrix M;
    matter_.calcM(s, M);
    std::array<double, kNumJoints> out{};
    for (int i = 0; i < kNumJoints; ++i) {
        const int k = joint_bodies_[i].getFirstUIndex(s);
        out[i] = M(k, k);
    }
    return out;
}

std::array<double, kNumJoints> Humanoid::gravityStiffness(const State& s_in) const {
    constexpr double h = 1e-6;  // central difference, O(h²) ≈ 1e-12 relative
    std::array<double, kNumJoints> out{};
    for (int i = 0; i < kNumJoints; ++i) {
        State s = s_in;
        const double q0 = joint_bodies_[i].getOneQ(s, 0);
        joint_bodies_[i].setOneQ(s, 0, q0 + h);
        const double plus = holdingTorques(s)[i];
        joint_bodies_[i].setOneQ(s, 0, q0 - h);
        const double minus = holdingTorques(s)[i];
        out[i] = (plus - minus) / (2 * h);
    }
    return out;
}

}  // namespace hydroleg
