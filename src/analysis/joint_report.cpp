#include "hydroleg/analysis/joint_report.h"

#include "hydroleg/sim/humanoid.h"
#include "hydroleg/analysis/servo_analysis.h"
#include "hydroleg/io/yaml_check.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace hydroleg {

std::array<JointCalibration, kNumJoints> calibrateJoints(const RobotModel& model) {
    Humanoid robot(model, Support::FixedPelvis, 1.0);
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model.standardAngle(jointNames()[i]);
    const SimTK::State s = robot.makeState(q);
    const auto inertia = robot.lockedInertias(s);
    const auto stiffness = robot.gravityStiffness(s);
    std::array<JointCalibration, kNumJoints> out;
    for (int i = 0; i < kNumJoints; ++i) {
        JointCalibration& c = out[i];
        c.name = jointNames()[i];
        c.paper_model = model.group(c.name).paper_model;
        const JointModel& jm = model.paper_models.at(c.paper_model);
        c.inertia = inertia[i];
        c.gravity_stiffness = stiffness[i];
        c.paper_inertia = 1.0 / jm.A(1, 2);
        c.paper_gravity_stiffness = jm.A(1, 0) == 0 ? 0.0 : -jm.A(1, 0) / jm.A(1, 2);
        c.paper_damping = -jm.A(1, 1) / jm.A(1, 2);
    }
    return out;
}

JointModel ownJointModel(const JointCalibration& c, double damping, const ActuatorParams& act) {
    JointModel m;
    m.A << 0, 1, 0, -c.gravity_stiffness / c.inertia, -damping / c.inertia, 1 / c.inertia, 0,
        -act.a, -act.b;
    m.B << 0, 0, act.c;
    return m;
}

Eigen::VectorXcd closedLoopPoles(const JointModel& m, const GainRow& k) {
    const Eigen::RowVector3d K(k.k1, k.k2, k.k3);
    return Eigen::ComplexEigenSolver<Eigen::Matrix3d>(m.A - m.B * K).eigenvalues();
}

double minDampingRatio(const Eigen::VectorXcd& poles) {
    double zeta = 1.0;
    for (Eigen::Index i = 0; i < poles.size(); ++i) {
        const double r = std::abs(poles(i));
        if (r > 0) zeta = std::min(zeta, -poles(i).real() / r);
    }
    return zeta;
}

LqrResult designLqr(const ModelFile& model, const std::string& paper_model) {
    const JointModel& jm = model.robot.paper_models.at(paper_model);
    return solveLqr(jm.A, jm.B, model.control.lqr.Q, Eigen::MatrixXd::Constant(1, 1, model.control.lqr.R));
}

nlohmann::json jointsJson(const std::array<JointCalibration, kNumJoints>& joints) {
    nlohmann::json out = nlohmann::json::object();
    auto rel = [](double ours, double paper) {
        return paper != 0 ? nlohmann::json((ours - paper) / paper) : nlohmann::json(nullptr);
    };
    for (const auto& c : joints) {
        out[c.name] = {{"paper_model", c.paper_model},
                       {"inertia", c.inertia},
                       {"gravity_stiffness", c.gravity_stiffness},
                       {"paper_inertia", c.paper_inertia},
                       {"paper_gravity_stiffness", c.paper_gravity_stiffness},
                       {"inertia_rel_error", rel(c.inertia, c.paper_inertia)},
                       {"gravity_stiffness_rel_error",
                        rel(c.gravity_stiffness, c.paper_gravity_stiffness)},
                       {"paper_damping", c.paper_damping}};
    }
    return out;
}

nlohmann::json lqrJson(const ModelFile& model) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, jm] : model.robot.paper_models) {
        const LqrResult r = designLqr(model, name);
        nlohmann::json poles = nlohmann::json::array();
        for (Eigen::Index i = 0; i < r.poles.size(); ++i)
            poles.push_back({r.poles(i).real(), r.poles(i).imag()});
        out[name] = {{"K", {r.K(0, 0), r.K(0, 1), r.K(0, 2)}},
                     {"poles", poles},
                     {"riccati_relative_residual", r.relative_residual}};
    }
    return out;
}

nlohmann::json gainsJson(const ModelFile& file, double rate_hz) {
    const RobotModel& model = file.robot;
    if (!model.zmp_pendulum)
        throw InputError(model.file, "no zmp_pendulum block; the stance analysis needs the "
                                      "body's mass and mass-centre height");
    if (!(rate_hz > 0)) throw std::invalid_argument("gains: the controller rate must be positive");
    const auto calibration = calibrateJoints(model);
    auto rowJson = [&](const GainRow& k, const JointModel& own, const ActuatorParams& act) {
        const ServoBudget b = servoBudget(k, act);
        const JointModel stance = stanceJointModel(*model.zmp_pendulum, model.joint_damping, act);
        const Eigen::VectorXcd p = sampledClosedLoopPoles(stance, k, 1.0 / rate_hz);
        Eigen::Index slow = 0;  // the sway: the slowest pole
        for (Eigen::Index i = 1; i < p.size(); ++i)
            if (std::abs(p(i)) < std::abs(p(slow))) slow = i;
        return nlohmann::json{{"k", {k.k1, k.k2, k.k3, k.k4}},
                              {"stiffness_Nm_per_rad", b.stiffness_Nm_per_rad},
                              {"lag_s", b.lag_s},
                              {"bias", b.bias},
                              {"servo_damping_Nms_per_rad", b.damping_Nms_per_rad},
                              {"own_zeta", minDampingRatio(closedLoopPoles(own, k))},
                              {"stance_zeta", -p(slow).real() / std::abs(p(slow))},
                              {"stance_sway_hz", std::abs(p(slow).imag()) / (2 * M_PI)}};
    };
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [group, cfg] : file.control.groups) {
        const std::string joint = "l_" + group;
        JointModel own;
        for (const auto& c : calibration)
            if (c.name == joint) own = ownJointModel(c, model.joint_damping, model.actuator(joint));
        for (GainMode m : {GainMode::Low, GainMode::Middle, GainMode::High})
            out[group][gainModeName(m)] = rowJson(cfg.table.row(m), own, model.actuator(joint));
        if (group == "knee_pitch")
            for (GainMode m : {GainMode::Low, GainMode::Middle, GainMode::High})
                out["paper_table_ii_knee"][gainModeName(m)] =
                    rowJson(file.control.paper_knee_gains.row(m), own, model.actuator(joint));
    }
    return out;
}

}  // namespace hydroleg
