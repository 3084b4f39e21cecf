// hydroleg's MuJoCo peer for `make bench`: the same robot in MuJoCo, built from hydroleg's own
// model files, so the speed comparison needs nothing outside this repository.
//
// The robot: every link, mass, inertia and joint of the model's URDF (through hydroleg's loader),
// the pelvis on a free joint, each sole's contact grid (the model's contact points) as small
// spheres on a plane, each of the 14 joints driven by hydroleg's own third-order actuator law
// (torqueRate of actuation/hydraulic_actuator.h) as a MuJoCo activation state, and eq. (5) with
// the model's middle gains at 1 kHz, zero-order hold and the valve limit, holding the standing
// posture the ground trials start from (0.70 m legs). MuJoCo's own soft contacts stand in for our
// sole pads: the benchmark compares engines on the same tree, not contact laws.
//
// Usage: hydroleg_mujoco_peer MODEL.yaml [SECONDS=5] [INTEGRATOR=rk4|euler|implicit] [DT=1e-3]
// Prints one line: simulated seconds, wall seconds, real-time factor and the pelvis height at
// the end (it stands: within a few mm of the start).
#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/motion/motion.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace hydroleg;

namespace {

constexpr double kContactRadius = 0.005;  // the sole's contact spheres [m]

std::vector<ActuatorParams> g_actuators;  // per actuator, for the activation callback

mjtNum actuatorDynamics(const mjModel* m, const mjData* d, int id) {
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * id]];
    const int qadr = m->jnt_qposadr[m->actuator_trnid[2 * id]];
    const ActuatorParams& p = g_actuators[id];
    return torqueRate(p, d->qpos[qadr], d->qvel[dof], d->act[id], saturateValve(p, d->ctrl[id]));
}

std::string vec(const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(17);
    s << v.x() << " " << v.y() << " " << v.z();
    return s.str();
}

/// MJCF of the model: the URDF tree below a free pelvis, sole spheres, one actuator per joint.
std::string mjcf(const RobotModel& model) {
    std::ostringstream x;
    x.precision(17);
    x << "<mujoco model='hydroleg'>\n <compiler angle='radian'/>\n"
      << " <option timestep='0.001' gravity='0 0 " << -model.gravity_mps2 << "'/>\n"
      << " <worldbody>\n  <geom name='floor' type='plane' size='20 20 0.1'/>\n";
    std::map<std::string, std::vector<const UrdfJoint*>> children;
    for (const UrdfJoint& j : model.tree.joints) children[j.parent].push_back(&j);
    const std::vector<Eigen::Vector3d> sole = model.solePoints();
    std::function<void(const std::string&, int)> body = [&](const std::string& name, int depth) {
        const UrdfLink& l = model.tree.link(name);
        const std::string pad(depth, ' ');
        const Eigen::Matrix3d& I = l.inertia_com;
        x << pad << "<inertial pos='" << vec(l.com) << "' mass='" << l.mass << "' fullinertia='" << I(0, 0) << " "
          << I(1, 1) << " " << I(2, 2) << " " << I(0, 1) << " " << I(0, 2) << " " << I(1, 2) << "'/>\n";
        if (name.find("foot") != std::string::npos)
            for (const Eigen::Vector3d& p : sole)
                x << pad << "<geom type='sphere' size='" << kContactRadius << "' pos='"
                  << vec(p + Eigen::Vector3d(0, 0, kContactRadius)) << "'/>\n";
        for (const UrdfJoint* j : children[name]) {
            const Eigen::Quaterniond q(j->origin_R);
            x << pad << "<body name='" << j->child << "' pos='" << vec(j->origin_xyz) << "' quat='" << q.w() << " "
              << q.x() << " " << q.y() << " " << q.z() << "'>\n";
            if (j->revolute)
                x << pad << " <joint name='" << j->name << "' axis='" << vec(j->axis) << "' damping='"
                  << model.joint_damping << "'/>\n";
            body(j->child, depth + 1);
            x << pad << "</body>\n";
        }
    };
    x << "  <body name='" << model.tree.root << "' pos='0 0 1'>\n   <freejoint/>\n";
    body(model.tree.root, 3);
    x << "  </body>\n </worldbody>\n <actuator>\n";
    for (const std::string& j : jointNames())
        x << "  <general joint='" << j << "' dyntype='user' gaintype='fixed' gainprm='1' biastype='none'/>\n";
    x << " </actuator>\n</mujoco>\n";
    return x.str();
}

}  // namespace

int main(int argc, char** argv) try {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s MODEL.yaml [SECONDS=5] [rk4|euler|implicit] [DT=1e-3]\n", argv[0]);
        return 2;
    }
    const ModelFile file = loadModelFile(argv[1]);
    const RobotModel& model = file.robot;
    const double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;
    const std::string integrator = argc > 3 ? argv[3] : "rk4";
    const double dt = argc > 4 ? std::atof(argv[4]) : 1e-3;

    char error[1000] = "";
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const std::string xml = mjcf(model);
    mj_makeEmptyFileVFS(&vfs, "hydroleg.xml", int(xml.size()));
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[vfs.nfile - 1]));
    mjModel* m = mj_loadXML("hydroleg.xml", &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    if (!m) {
        std::fprintf(stderr, "mujoco: %s\n", error);
        return 1;
    }
    m->opt.timestep = dt;
    m->opt.integrator = integrator == "euler" ? mjINT_EULER : integrator == "implicit" ? mjINT_IMPLICIT : mjINT_RK4;
    for (const std::string& j : jointNames()) g_actuators.push_back(model.actuator(j));
    mjcb_act_dyn = actuatorDynamics;
    mjData* d = mj_makeData(m);

    // the ground trials' standing posture, the feet's spheres just touching the floor
    const JointTargets q0 = pelvisOffsetAngles(model.legGeometry(true), model.legGeometry(false), 0.70,
                                               Eigen::Vector3d::Zero());
    std::vector<int> qadr, dofadr;
    for (int i = 0; i < kNumJoints; ++i) {
        const int jid = mj_name2id(m, mjOBJ_JOINT, jointNames()[i].c_str());
        qadr.push_back(m->jnt_qposadr[jid]);
        dofadr.push_back(m->jnt_dofadr[jid]);
        d->qpos[qadr.back()] = q0.q[i];
    }
    mj_kinematics(m, d);
    double lowest = 1e9;
    for (int g = 0; g < m->ngeom; ++g)
        if (m->geom_type[g] == mjGEOM_SPHERE) lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - kContactRadius);
    d->qpos[2] -= lowest;
    mj_forward(m, d);
    const double z0 = d->qpos[2];

    // eq. (5) with the middle row, at 1 kHz, held between ticks
    const long substeps = std::max(1L, std::lround(1e-3 / dt));
    const auto start = std::chrono::steady_clock::now();
    const long ticks = std::lround(seconds / 1e-3);
    for (long k = 0; k < ticks; ++k) {
        for (int i = 0; i < kNumJoints; ++i) {
            const GainRow& g = file.control.gains(jointNames()[i]).table.row(GainMode::Middle);
            const double th = d->qpos[qadr[i]], w = d->qvel[dofadr[i]], tau = d->act[i];
            d->ctrl[i] = saturateValve(g_actuators[i], g.k1 * (q0.q[i] - th) - g.k2 * w - g.k3 * tau + g.k4 * q0.q[i]);
        }
        for (long s = 0; s < substeps; ++s) mj_step(m, d);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("mujoco_peer: %s at %g s, %.2f s simulated in %.4f s wall: %.1fx real time; pelvis %.4f m (start %.4f)\n",
                integrator.c_str(), dt, seconds, wall, seconds / wall, d->qpos[2], z0);
    mj_deleteData(d);
    mj_deleteModel(m);
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "hydroleg_mujoco_peer: %s\n", e.what());
    return 2;
}
