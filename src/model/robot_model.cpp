#include "hydroleg/model/robot_model.h"

#include "hydroleg/model/control_config.h"

#include "hydroleg/contact/contact_laws.h"

#include "hydroleg/io/yaml_check.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

namespace hydroleg {

namespace fs = std::filesystem;

const std::array<std::string, kNumJoints>& jointNames() {
    static const std::array<std::string, kNumJoints> names = {
        "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee_pitch",
        "l_ankle_yaw", "l_ankle_pitch", "l_ankle_roll",
        "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee_pitch",
        "r_ankle_yaw", "r_ankle_pitch", "r_ankle_roll"};
    return names;
}

std::string jointGroup(const std::string& joint_name) {
    if (joint_name.size() > 2 && (joint_name[0] == 'l' || joint_name[0] == 'r') &&
        joint_name[1] == '_')
        return joint_name.substr(2);
    return joint_name;
}

const UrdfLink& UrdfTree::link(const std::string& name) const {
    for (const auto& l : links)
        if (l.name == name) return l;
    throw InputError(file, "URDF has no link '" + name + "'");
}

const UrdfJoint& UrdfTree::joint(const std::string& name) const {
    for (const auto& j : joints)
        if (j.name == name) return j;
    throw InputError(file, "URDF has no joint '" + name + "'");
}

double UrdfTree::totalMass() const {
    double m = 0;
    for (const auto& l : links) m += l.mass;
    return m;
}

namespace {

Eigen::Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Matrix3d toEigen(const urdf::Rotation& r) {
    return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

}  // namespace

UrdfTree loadUrdf(const std::string& path) {
    if (!isRegularFile(path)) throw InputError(path, "URDF file not found (or not a regular file)");
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
    if (!model) throw InputError(path, "not a valid URDF (urdfdom could not parse it)");
    UrdfTree tree;
    tree.file = path;
    const auto root = model->getRoot();
    if (!root) throw InputError(path, "URDF has no root link");
    tree.root = root->name;

    std::function<void(const urdf::LinkConstSharedPtr&)> visit =
        [&](const urdf::LinkConstSharedPtr& link) {
            UrdfLink out;
            out.name = link->name;
            if (!link->inertial || !(link->inertial->mass > 0))
                throw InputError(path, "link '" + link->name + "' needs <inertial> with mass > 0");
            const auto& in = *link->inertial;
            out.mass = in.mass;
            out.com = toEigen(in.origin.position);
            Eigen::Matrix3d I;
            I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
            const Eigen::Matrix3d R = toEigen(in.origin.rotation);
            out.inertia_com = R * I * R.transpose();
            const Eigen::Vector3d pm = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
            if (pm.minCoeff() <= 0 || pm(0) + pm(1) < pm(2) * (1 - 1e-9))
                throw InputError(path, "link '" + link->name +
                                 "' inertia is not physical (principal moments must be positive "
                                 "and obey the triangle inequality)");
            if (link->visual && link->visual->geometry &&
                link->visual->geometry->type == urdf::Geometry::BOX) {
                const auto* box = static_cast<const urdf::Box*>(link->visual->geometry.get());
                out.has_box = true;
                out.box_size = toEigen(box->dim);
                out.box_center = toEigen(link->visual->origin.position);
            }
            tree.links.push_back(out);
            for (const auto& j : link->child_joints) {
                UrdfJoint uj;
                uj.name = j->name;
                uj.parent = j->parent_link_name;
                uj.child = j->child_link_name;
                if (j->type == urdf::Joint::REVOLUTE) {
                    uj.revolute = true;
                    if (!j->limits)
                        throw InputError(path, "revolute joint '" + j->name + "' needs <limit>");
                    uj.lower = j->limits->lower;
                    uj.upper = j->limits->upper;
                    if (!(uj.lower < uj.upper))
                        throw InputError(path, "joint '" + j->name + "' limit lower >= upper");
                } else if (j->type == urdf::Joint::FIXED) {
                    uj.revolute = false;
                } else {
                    throw InputError(path, "joint '" + j->name +
                                     "': only revolute and fixed joints are supported");
                }
                uj.origin_xyz = toEigen(j->parent_to_joint_origin_transform.position);
                uj.origin_R = toEigen(j->parent_to_joint_origin_transform.rotation);
                uj.axis = toEigen(j->axis);
                if (uj.revolute && uj.axis.norm() < 1e-9)
                    throw InputError(path, "joint '" + j->name + "' has a zero axis");
                uj.axis.normalize();
                tree.joints.push_back(uj);
                for (const auto& child : link->child_links)
                    if (child->name == j->child_link_name) visit(child);
            }
        };
    visit(root);
    return tree;
}

const JointGroupConfig& RobotModel::group(const std::string& joint_name) const {
    const auto it = groups.find(jointGroup(joint_name));
    if (it == groups.end()) throw InputError(file, "no joint group for '" + joint_name + "'");
    return it->second;
}

const ActuatorParams& RobotModel::actuator(const std::string& joint_name) const {
    return actuator_classes.at(group(joint_name).actuator_class);
}

std::array<ActuatorParams, kNumJoints> RobotModel::jointActuators() const {
    std::array<ActuatorParams, kNumJoints> a;
    for (int i = 0; i < kNumJoints; ++i) a[i] = actuator(jointNames()[i]);
    return a;
}

double RobotModel::standardAngle(const std::string& joint_name) const {
    const auto it = standard_posture.find(joint_name);
    return it == standard_posture.end() ? 0.0 : it->second;
}

std::vector<Eigen::Vector3d> RobotModel::solePoints() const {
    std::vector<Eigen::Vector3d> pts;
    const int nx = feet.contact_points_x, ny = feet.contact_points_y;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const double x = feet.sole_center_x_m + feet.sole_length_m * (double(i) / (nx - 1) - 0.5);
            const double y = feet.sole_width_m * (double(j) / (ny - 1) - 0.5);
            pts.emplace_back(x, y, -feet.ankle_height_m);
        }
    return pts;
}

Eigen::Vector3d RobotModel::soleCentre() const { return {feet.sole_center_x_m, 0.0, -feet.ankle_height_m}; }

Eigen::Vector3d RobotModel::soleSensor() const {
    return soleCentre() + Eigen::Vector3d(0, 0, feet.sensor_height_m);
}

LegGeometry RobotModel::legGeometry(bool left) const {
    const std::string s = left ? "l_" : "r_";
    LegGeometry g;
    g.hip_in_pelvis = tree.joint(s + "hip_yaw").origin_xyz;
    g.thigh_m = tree.joint(s + "knee_pitch").origin_xyz.norm();
    g.shank_m = tree.joint(s + "ankle_yaw").origin_xyz.norm();
    return g;
}

namespace {

GainRow readGainRow(const YamlField& f) {
    const auto v = f.asDoubles(4);
    return {v[0], v[1], v[2], v[3]};
}

GainTable readGainTable(YamlMap& m) {
    GainTable t;
    t.low = readGainRow(m.required("low"));
    t.middle = readGainRow(m.required("middle"));
    t.high = readGainRow(m.required("high"));
    return t;
}

// The URDF must have the chain the IK and the controller assume (docs/architecture.md: the joint order, axes,
// and coincident hip and ankle axes); anything else is a model error, not a silent mismatch.
void checkLegChain(const RobotModel& m) {
    const std::array<Eigen::Vector3d, 7> axes = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                                 Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                                 Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                                 Eigen::Vector3d::UnitX()};
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& name = jointNames()[i];
        const UrdfJoint& j = m.tree.joint(name);
        const int k = i % kJointsPerLeg;
        if (!j.revolute) throw InputError(m.urdf_file, "joint '" + name + "' must be revolute");
        if ((j.axis - axes[k]).norm() > 1e-9 || !j.origin_R.isIdentity(1e-9))
            throw InputError(m.urdf_file, "joint '" + name +
                             "' must have the axis of docs/architecture.md's conventions and no origin rotation");
        const bool at_joint_centre = (k == 1 || k == 2 || k == 5 || k == 6);
        if (at_joint_centre && j.origin_xyz.norm() > 1e-9)
            throw InputError(m.urdf_file, "joint '" + name +
                             "' must sit at its predecessor's origin (coincident axes)");
        if ((k == 3 || k == 4) && j.origin_xyz.head<2>().norm() > 1e-9)
            throw InputError(m.urdf_file, "joint '" + name + "' must be straight below");
        if (k > 0 && j.parent != m.tree.joint(jointNames()[i - 1]).child)
            throw InputError(m.urdf_file, "joint '" + name + "' must follow '" +
                             jointNames()[i - 1] + "' in the chain");
    }
}

}  // namespace

ModelFile loadModelFile(const std::string& path) {
    ModelFile out;
    RobotModel& m = out.robot;
    ControlConfig& control = out.control;
    m.file = path;
    YamlMap top(YamlField(loadYamlFile(path), path, ""));
    const fs::path dir = fs::path(path).parent_path();

    const YamlField urdf = top.required("urdf");
    m.urdf_file = (dir / urdf.asString()).lexically_normal().string();
    if (!isRegularFile(m.urdf_file)) urdf.fail("URDF file not found (or not a regular file): " + m.urdf_file);
    m.tree = loadUrdf(m.urdf_file);
    const YamlField results = top.required("paper_results");
    m.paper_results_file = (dir / results.asString()).lexically_normal().string();
    if (!isRegularFile(m.paper_results_file)) results.fail("file not found (or not a regular file): " + m.paper_results_file);

    m.gravity_mps2 = top.required("gravity_mps2").asDouble(0, 100);
    m.joint_damping = top.required("joint_damping_Nms_per_rad").asDouble(0, 1e6);
    {
        YamlMap stop(top.required("joint_limit_stop"));
        m.limit_stiffness = stop.required("stiffness_Nm_per_rad").asDouble(1, 1e9);
        m.limit_dissipation = stop.required("dissipation_s_per_rad").asDouble(0, 100);
        stop.finish();
    }
    const double u_max = top.required("valve_limit").asDouble(1, 1e9);
    double arm_c0 = 1, arm_c1 = 0;
    {
        YamlMap arm(top.required("moment_arm"));
        arm_c0 = arm.required("c0").asDouble(1e-3, 100);
        const YamlField c1 = arm.required("c1_per_rad");
        arm_c1 = c1.asDouble(-100, 100);
        // C(θ) = c0 + c1·θ must stay positive over every actuated joint's range: a zero or
        // negative moment arm reverses or kills the valve's authority
        for (const std::string& name : jointNames()) {
            const UrdfJoint& j = m.tree.joint(name);
            for (double theta : {j.lower, j.upper}) {
                const double C = arm_c0 + arm_c1 * theta;
                if (!(C > 0)) {
                    std::ostringstream msg;
                    msg << "C(theta) = c0 + c1*theta = " << C << " at " << name << "'s limit theta = " << theta
                        << " rad: the moment arm must stay > 0 over every joint's range";
                    c1.fail(msg.str());
                }
            }
        }
        arm.finish();
    }
    {
        YamlMap classes(top.required("actuator_classes"));
        for (const auto& name : classes.keys()) {
            YamlMap c(classes.required(name));
            ActuatorParams p;
            p.a = c.required("a").asDouble(0, 1e9);
            p.b = c.required("b").asDouble(0, 1e6);
            p.c = c.required("c").asDouble(1e-9, 1e6);
            p.u_max = u_max;
            p.arm_c0 = arm_c0;
            p.arm_c1 = arm_c1;
            c.finish();
            m.actuator_classes[name] = p;
        }
    }
    {
        YamlMap models(top.required("paper_joint_models"));
        for (const auto& name : models.keys()) {
            YamlMap jm(models.required(name));
            JointModel model;
            const YamlField A = jm.required("A");
            if (!A.isSequence() || A.size() != 3) A.fail("expected 3 rows of 3 numbers");
            for (int r = 0; r < 3; ++r) {
                const auto row = A.at(r).asDoubles(3);
                for (int c = 0; c < 3; ++c) model.A(r, c) = row[c];
            }
            const auto B = jm.required("B").asDoubles(3);
            model.B = Eigen::Vector3d(B[0], B[1], B[2]);
            jm.finish();
            m.paper_models[name] = model;
        }
    }
    {
        YamlMap lqr(top.required("lqr"));
        const auto q = lqr.required("Q_diag").asDoubles(3);
        for (int i = 0; i < 3; ++i)
            if (q[i] < 0) lqr.field().fail("Q_diag entries must be >= 0");
        control.lqr.Q = Eigen::Vector3d(q[0], q[1], q[2]).asDiagonal();
        control.lqr.R = lqr.required("R").asDouble(1e-12, 1e12);
        lqr.finish();
    }
    {
        YamlMap feet(top.required("feet"));
        m.feet.sole_length_m = feet.required("sole_length_m").asDouble(0.05, 1.0);
        m.feet.sole_width_m = feet.required("sole_width_m").asDouble(0.02, 0.5);
        m.feet.ankle_height_m = feet.required("ankle_height_m").asDouble(0.0, 0.5);
        m.feet.sole_center_x_m = feet.required("sole_center_x_m").asDouble(-0.5, 0.5);
        m.feet.contact_points_x = static_cast<int>(feet.required("contact_points_x").asInt(2, 20));
        m.feet.contact_points_y = static_cast<int>(feet.required("contact_points_y").asInt(2, 20));
        m.feet.sensor_height_m = feet.required("sensor_height_m").asDouble(0.0, 0.5);
        feet.finish();
    }
    {
        YamlMap c(top.required("contact"));
        // the normal law (contact/contact_law.h); each reads only its own figures
        if (auto law = c.optional("law")) m.contact.law = law->asChoice(contactLawNames());
        m.contact.stiffness_N_per_m = c.required("stiffness_N_per_m").asDouble(1, 1e10);
        contactLaw(m.contact.law).read(c, m.contact);
        m.contact.friction_coefficient = c.required("friction_coefficient").asDouble(0, 10);
        m.contact.tangential_stiffness_N_per_m =
            c.required("tangential_stiffness_N_per_m").asDouble(1, 1e10);
        m.contact.tangential_damping_Ns_per_m =
            c.required("tangential_damping_Ns_per_m").asDouble(0, 1e6);
        m.contact.anchor_update_hz = c.required("anchor_update_hz").asDouble(100, 1e5);
        m.min_zmp_load_N = c.required("min_zmp_load_N").asDouble(0, 1e4);
        m.contact_on_N = c.required("touchdown_N").asDouble(1e-3, 1e5);
        const YamlField off = c.required("liftoff_N");
        m.contact_off_N = off.asDouble(0, 1e5);
        if (m.contact_off_N >= m.contact_on_N) off.fail("must be below touchdown_N (the hysteresis)");
        m.contact_debounce_s = c.required("debounce_s").asDouble(0, 1);
        c.finish();
    }
    if (auto zp = top.optional("zmp_pendulum")) {
        YamlMap z(*zp);
        PendulumParams p;
        p.gravity_mps2 = m.gravity_mps2;
        p.mass_kg = z.required("mass_kg").asDouble(1, 1e4);
        p.com_height_m = z.required("com_height_m").asDouble(0.05, 5);
        const YamlField k = z.required("stiffness_Nm_per_rad");
        p.stiffness_Nm_per_rad = k.asDouble(1, 1e9);
        if (p.stiffness_Nm_per_rad <= p.mass_kg * p.gravity_mps2 * p.com_height_m)
            k.fail("must exceed m·g·h (the pendulum would fall)");
        p.damping_Nms_per_rad = z.required("damping_Nms_per_rad").asDouble(0, 1e7);
        p.pelvis_share = z.required("pelvis_share").asDouble(0.05, 2);
        m.zmp_pendulum_source = z.required("source").asString();
        z.finish();
        m.zmp_pendulum = p;
    }
    if (auto sp = top.optional("standard_posture_rad")) {
        YamlMap posture(*sp);
        for (const auto& name : posture.keys()) {
            bool known = false;
            for (const auto& j : jointNames()) known = known || j == name;
            const YamlField v = posture.required(name);
            if (!known) v.fail("unknown joint '" + name + "'");
            m.standard_posture[name] = v.asDouble(-3.2, 3.2);
        }
    }
    {
        YamlMap groups(top.required("joint_groups"));
        for (const auto& name : groups.keys()) {
            YamlMap g(groups.required(name));
            JointGroupConfig cfg;
            const YamlField act = g.required("actuator");
            cfg.actuator_class = act.asString();
            if (!m.actuator_classes.count(cfg.actuator_class))
                act.fail("unknown actuator class '" + cfg.actuator_class + "'");
            const YamlField pm = g.required("paper_model");
            cfg.paper_model = pm.asString();
            if (!m.paper_models.count(cfg.paper_model))
                pm.fail("unknown paper joint model '" + cfg.paper_model + "'");
            YamlMap gains(g.required("gains"));
            GroupGains gg;
            gg.table = readGainTable(gains);
            {
                YamlMap src(gains.required("source"));
                gg.source[0] = src.required("low").asString();
                gg.source[1] = src.required("middle").asString();
                gg.source[2] = src.required("high").asString();
                src.finish();
            }
            gains.finish();
            g.finish();
            m.groups[name] = cfg;
            control.groups[name] = gg;
        }
        for (const auto& j : jointNames())
            if (!m.groups.count(jointGroup(j)))
                groups.field().fail("missing joint group '" + jointGroup(j) + "'");
    }
    {
        YamlMap ref(top.required("paper_table_ii_knee_gains"));
        control.paper_knee_gains = readGainTable(ref);
        ref.finish();
    }
    if (auto c = top.optional("controllers")) {
        YamlMap blocks(*c);
        for (const std::string& name : blocks.keys()) control.controller_blocks.emplace(name, blocks.required(name));
    }
    top.finish();
    checkLegChain(m);
    return out;
}

RobotModel loadRobotModel(const std::string& path) { return loadModelFile(path).robot; }

}  // namespace hydroleg
