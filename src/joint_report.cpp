#include "hydroleg/joint_report.h"

#include "hydroleg/humanoid.h"

#include <algorithm>
#include <complex>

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

LqrResult designLqr(const RobotModel& model, const std::string& paper_model) {
    const JointModel& jm = model.paper_models.at(paper_model);
    return solveLqr(jm.A, jm.B, model.lqr_Q, Eigen::MatrixXd::Constant(1, 1, model.lqr_R));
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

nlohmann::json lqrJson(const RobotModel& model) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, jm] : model.paper_models) {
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

}  // namespace hydroleg
