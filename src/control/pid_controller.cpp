#include "hydroleg/control/pid_controller.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

PidController::PidController(const PidConfig& config) : config_(config) {
    if (!(config.tick_s > 0)) throw std::invalid_argument("pid: tick_s must be > 0");
    if (!(config.valve_limit > 0)) throw std::invalid_argument("pid: valve_limit must be > 0");
}

void PidController::step(const ControlInput& in, ControlOutput& out) {
    for (int i = 0; i < kNumJoints; ++i) {
        const PidGains& g = config_.gains[i];
        const double e = in.target[i] - in.angle[i];
        const double integral = integral_[i] + e * config_.tick_s;
        const double u = g.kp * e + g.ki * integral - g.kd * in.rate[i];
        // conditional integration: the integral moves unless the command is saturated and the
        // error pushes it further into saturation
        if (std::abs(u) < config_.valve_limit || (u > 0) != (e > 0)) {
            integral_[i] = integral;
            out.valve[i] = u;
        } else {
            out.valve[i] = g.kp * e + g.ki * integral_[i] - g.kd * in.rate[i];
        }
        out.k1[i] = g.kp;
    }
    out.l_blend = out.r_blend = 0;  // no gain modes: reported as the middle, fixed
}

std::array<PidGains, kNumJoints> readPidGains(const YamlField& block) {
    YamlMap m(block);
    m.required("source").asString();
    YamlMap groups(m.required("groups"));
    std::map<std::string, PidGains> by_group;
    for (const std::string& name : groups.keys()) {
        YamlMap g(groups.required(name));
        PidGains p;
        p.kp = g.required("kp").asDouble(0, 1e9);
        p.ki = g.required("ki").asDouble(0, 1e12);
        p.kd = g.required("kd").asDouble(0, 1e9);
        g.finish();
        by_group[name] = p;
    }
    std::array<PidGains, kNumJoints> out;
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string group = jointGroup(jointNames()[i]);
        const auto it = by_group.find(group);
        if (it == by_group.end()) groups.field().fail("missing joint group '" + group + "'");
        out[i] = it->second;
    }
    if (by_group.size() != kJointsPerLeg) groups.field().fail("a group that is not a joint group of the legs");
    m.finish();
    return out;
}

Eigen::Matrix4d pidClosedLoop(const Eigen::Matrix3d& A, const Eigen::Vector3d& B, const PidGains& g) {
    // u = −kp·θ − kd·θ̇ + ki·ξ, ξ̇ = −θ
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M.topLeftCorner<3, 3>() = A;
    M.block<3, 1>(0, 0) -= B * g.kp;
    M.block<3, 1>(0, 1) -= B * g.kd;
    M.block<3, 1>(0, 3) = B * g.ki;
    M(3, 0) = -1;
    return M;
}

namespace {
/// The least damping ratio of the closed loop's poles, or −1 if one is unstable.
double leastDamping(const Eigen::Matrix4d& M) {
    const Eigen::Vector4cd poles = Eigen::EigenSolver<Eigen::Matrix4d>(M).eigenvalues();
    double zeta = 1;
    for (int k = 0; k < 4; ++k) {
        if (poles[k].real() >= 0) return -1;
        zeta = std::min(zeta, -poles[k].real() / std::abs(poles[k]));
    }
    return zeta;
}
}  // namespace

PidDesign designPid(const Eigen::Matrix3d& A, const Eigen::Vector3d& B, double zeta_min, double max_bandwidth) {
    const double a = -A(2, 1), c = B(2);  // τ̇ = −a·θ̇ − b·τ + c·u
    if (!(a > 0 && c > 0)) throw std::invalid_argument("designPid: the model's actuator row needs a > 0 and c > 0");
    PidDesign best;
    for (const double kd_flows : {0.0, 0.5, 1.0, 2.0, 4.0}) {
        for (double wc = 1.0; wc <= max_bandwidth; wc *= 1.02) {  // a 2 % grid
            PidGains g;
            g.kp = wc * a / c;
            g.ki = g.kp * wc / 5;
            g.kd = kd_flows * a / c;
            if (wc > best.bandwidth && leastDamping(pidClosedLoop(A, B, g)) >= zeta_min) {
                best.gains = g;
                best.bandwidth = wc;
            }
        }
    }
    return best;
}

ControllerEntry pidControllerEntry() {
    ControllerEntry e;
    e.name = "pid";
    e.make = [](const ControlPlan& plan) -> std::unique_ptr<Controller> {
        const auto it = plan.control->controller_blocks.find("pid");
        if (it == plan.control->controller_blocks.end())
            throw InputError(plan.nominal->file + ": controllers.pid: missing (controller.type pid reads its gains there)");
        PidConfig c;
        c.gains = readPidGains(it->second);
        c.valve_limit = plan.nominal->actuator(jointNames()[0]).u_max;
        c.tick_s = plan.tick_s;
        return std::make_unique<PidController>(c);
    };
    return e;
}

}  // namespace hydroleg
