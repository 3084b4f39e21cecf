#include "hydroleg/sim/linearize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

using namespace SimTK;

namespace {

/// The derivatives of the state vector x = [coordinates; u; z] with valves v. The coordinates
/// are the joints' q and, on the ground, the pelvis's rotation vector about the world axes from
/// its start orientation and its origin's position: one per degree of freedom, whose rates are
/// the free joint's u (its angular velocity and velocity, in the world).
struct Evaluator {
    const Humanoid& robot;
    State s;
    bool floating;
    int nq, nu, nz;                 ///< coordinates (= nu), u, z
    std::vector<int> joint_q;       ///< each joint coordinate's Simbody q index
    std::vector<int> joint_coord;   ///< ... and its place among the coordinates
    int pelvis_u0 = -1;
    Rotation R0;
    Vec3 p0;

    Evaluator(const Humanoid& r, const State& start) : robot(r), s(start) {
        floating = r.support() == Support::Ground;
        nu = s.getNU(), nz = s.getNZ(), nq = nu;
        for (int i = 0; i < kNumJoints; ++i) {
            joint_q.push_back(r.jointBody(i).getFirstQIndex(s));
            joint_coord.push_back(r.jointBody(i).getFirstUIndex(s));  // coordinates ordered as u
        }
        if (floating) {
            r.system().realize(s, Stage::Position);
            pelvis_u0 = r.pelvis().getFirstUIndex(s);
            R0 = r.pelvis().getBodyRotation(s);
            p0 = r.pelvis().getBodyOriginLocation(s);
        }
    }
    Eigen::VectorXd state() const {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(nq + nu + nz);
        for (int i = 0; i < kNumJoints; ++i) x[joint_coord[i]] = s.getQ()[joint_q[i]];
        if (floating)
            for (int k = 0; k < 3; ++k) x[pelvis_u0 + 3 + k] = p0[k];  // rotation vector 0 at the start
        for (int i = 0; i < nu; ++i) x[nq + i] = s.getU()[i];
        for (int i = 0; i < nz; ++i) x[nq + nu + i] = s.getZ()[i];
        return x;
    }
    Eigen::VectorXd derivative(const Eigen::VectorXd& x, const std::array<double, kNumJoints>& valve) {
        Vector& q = s.updQ();
        for (int i = 0; i < kNumJoints; ++i) q[joint_q[i]] = x[joint_coord[i]];
        if (floating) {
            const Vec3 phi(x[pelvis_u0], x[pelvis_u0 + 1], x[pelvis_u0 + 2]);
            const double angle = phi.norm();
            const Rotation dR = angle > 0 ? Rotation(angle, UnitVec3(phi / angle)) : Rotation();
            robot.pelvis().setQToFitTransform(
                s, Transform(dR * R0, Vec3(x[pelvis_u0 + 3], x[pelvis_u0 + 4], x[pelvis_u0 + 5])));
        }
        Vector& u = s.updU();
        for (int i = 0; i < nu; ++i) u[i] = x[nq + i];
        Vector& z = s.updZ();
        for (int i = 0; i < nz; ++i) z[i] = x[nq + nu + i];
        for (int i = 0; i < kNumJoints; ++i) robot.actuator(i).setValve(s, valve[i]);
        robot.system().realize(s, Stage::Acceleration);
        Eigen::VectorXd f(nq + nu + nz);
        for (int i = 0; i < kNumJoints; ++i) f[joint_coord[i]] = s.getQDot()[joint_q[i]];
        if (floating)
            for (int k = 0; k < 6; ++k) f[pelvis_u0 + k] = s.getU()[pelvis_u0 + k];  // ω and v, world
        for (int i = 0; i < nu; ++i) f[nq + i] = s.getUDot()[i];
        for (int i = 0; i < nz; ++i) f[nq + nu + i] = s.getZDot()[i];
        return f;
    }
};

}  // namespace

Eigen::VectorXcd Linearization::eigenvalues() const { return Eigen::ComplexEigenSolver<Eigen::MatrixXd>(A).eigenvalues(); }

namespace {

/// Names each state of the linearization and finds where each joint's angle, rate and torque sit.
void labelStates(const Humanoid& robot, const State& s0, const Evaluator& ev, Linearization& L) {
    const int n = ev.nq + ev.nu + ev.nz;
    L.states.assign(n, "");
    for (int i = 0; i < kNumJoints; ++i) {
        const MobilizedBody& b = robot.jointBody(i);
        L.angle[i] = b.getFirstUIndex(s0);
        L.rate[i] = ev.nq + b.getFirstUIndex(s0);
        L.states[L.angle[i]] = "q:" + jointNames()[i];
        L.states[L.rate[i]] = "u:" + jointNames()[i];
    }
    // each actuator's torque: the z entry its setTorque moves
    for (int i = 0; i < kNumJoints; ++i) {
        State probe = s0;
        robot.actuator(i).setTorque(probe, robot.actuator(i).getTorque(s0) + 1.0);
        int found = -1;
        for (int k = 0; k < ev.nz; ++k)
            if (probe.getZ()[k] != s0.getZ()[k]) found = k;
        if (found < 0) throw std::logic_error("linearize: an actuator torque is not a z state");
        L.torque[i] = ev.nq + ev.nu + found;
        L.states[L.torque[i]] = "tau:" + jointNames()[i];
    }
    if (robot.support() == Support::Ground) {
        const MobilizedBody& pelvis = robot.pelvis();
        const char* names[6] = {"rx", "ry", "rz", "x", "y", "z"};
        for (int k = 0; k < 6; ++k) {
            L.states[pelvis.getFirstUIndex(s0) + k] = std::string("q:pelvis_") + names[k];
            L.states[ev.nq + pelvis.getFirstUIndex(s0) + k] = std::string("u:pelvis_") + names[k];
        }
    }
    for (int k = 0, pad = 0; k < n; ++k)
        if (L.states[k].empty()) L.states[k] = "pad:" + std::to_string(pad++);
}

/// A and B by central differences at two steps, the finer kept, and how far they disagree.
void differentiate(const Humanoid& robot, const State& s0, Evaluator& ev, Linearization& L) {
    const int n = ev.nq + ev.nu + ev.nz;
    const Eigen::VectorXd x0 = ev.state();
    std::array<double, kNumJoints> v0{};
    for (int i = 0; i < kNumJoints; ++i) v0[i] = robot.actuator(i).getValve(s0);
    // the step of each state, by its kind: angles and lengths 1e-6, rates 1e-5, torques and pad
    // strokes by their size
    Eigen::VectorXd h(n);
    for (int k = 0; k < n; ++k) {
        const std::string& name = L.states[k];
        const double scale = name.rfind("tau:", 0) == 0 ? std::max(1.0, std::abs(x0[k])) * 1e-6
                             : name.rfind("pad:", 0) == 0 ? 1e-7
                             : name.rfind("u:", 0) == 0   ? 1e-5
                                                          : 1e-6;
        h[k] = scale;
    }
    auto column = [&](int k, double step) {
        Eigen::VectorXd xp = x0, xm = x0;
        xp[k] += step, xm[k] -= step;
        return Eigen::VectorXd((ev.derivative(xp, v0) - ev.derivative(xm, v0)) / (2 * step));
    };
    auto input = [&](int i, double step) {
        std::array<double, kNumJoints> vp = v0, vm = v0;
        vp[i] += step, vm[i] -= step;
        return Eigen::VectorXd((ev.derivative(x0, vp) - ev.derivative(x0, vm)) / (2 * step));
    };
    L.A.resize(n, n);
    L.B.resize(n, kNumJoints);
    Eigen::MatrixXd A_h(n, n), B_h(n, kNumJoints);
    for (int k = 0; k < n; ++k) {
        A_h.col(k) = column(k, h[k]);
        L.A.col(k) = column(k, 0.5 * h[k]);
    }
    for (int i = 0; i < kNumJoints; ++i) {
        const double step = 1.0;  // a D/A unit: the law is linear in u below saturation
        B_h.col(i) = input(i, step);
        L.B.col(i) = input(i, 0.5 * step);
    }
    // each entry's change between the steps, against its row's largest entry: how many digits
    // of the row the differences can be trusted to (a weak coupling's own relative error is
    // larger, and means nothing beside its row)
    for (int i = 0; i < n; ++i) {
        const double scale = std::max(L.A.row(i).cwiseAbs().maxCoeff(), L.B.row(i).cwiseAbs().maxCoeff());
        if (!(scale > 0)) continue;
        const double change = std::max((A_h.row(i) - L.A.row(i)).cwiseAbs().maxCoeff(),
                                       (B_h.row(i) - L.B.row(i)).cwiseAbs().maxCoeff());
        L.step_residual = std::max(L.step_residual, change / scale);
    }
}

}  // namespace

Linearization linearize(const Humanoid& robot, const State& s_in) {
    State s0 = s_in;
    const bool ground = robot.support() == Support::Ground;
    robot.system().realize(s0, Stage::Velocity);
    Evaluator ev(robot, s0);
    if (ev.nu != kNumJoints + (ground ? 6 : 0)) throw std::logic_error("linearize: a mobility that is not a joint");
    Linearization L;
    labelStates(robot, s0, ev, L);
    differentiate(robot, s0, ev, L);
    return L;
}

State holdingState(const Humanoid& robot, const std::array<double, kNumJoints>& q) {
    State s = robot.support() == Support::Ground ? robot.makeStandingState(q) : robot.makeState(q);
    robot.system().realize(s, Stage::Position);
    for (int i = 0; i < kNumJoints; ++i) {
        const ActuatedJoint& act = robot.actuator(i);
        act.setValve(s, holdingValve(act.params(), act.getAngle(s), act.getTorque(s)));
    }
    return s;
}

}  // namespace hydroleg
