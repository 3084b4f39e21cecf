// The classic hydraulic servo baseline behind the seam (controller.type: pid): PID on each joint's
// angle straight to its valve, with no torque (pressure) feedback, no gain modes and no model:
//   u = kp·(θd − θ) + ki·∫(θd − θ) dt − kd·θ̇,
// the derivative on the measured rate (no kick when the target steps), the integral frozen while
// the command is saturated and the error would drive it further (conditional integration).
// Its gains are the model file's `controllers: pid:` block, one row per joint group, both legs.
//
// designPid is how those rows were chosen: the largest loop bandwidth ω_c (kp = ω_c·a/c, the
// valve's flow per rad/s; ki = kp·ω_c/5; kd one of a few multiples of a/c) for which the joint's
// paper model (III.A eq. (1), (4)) closed by the PID keeps every pole's damping ratio ≥ ζ_min.
// Without torque feedback the joint's hydraulic resonance (the oil column's stiffness a against
// the link's inertia) limits that bandwidth: that is what eq. (5)'s k3 buys.
#pragma once

#include "hydroleg/control/controller.h"
#include "hydroleg/control/controller_registry.h"
#include "hydroleg/io/yaml_check.h"

#include <Eigen/Core>

#include <array>
#include <string>

namespace hydroleg {

struct PidGains {
    double kp = 0;  ///< [D/A per rad]
    double ki = 0;  ///< [D/A per rad·s]
    double kd = 0;  ///< [D/A per rad/s]
};

struct PidConfig {
    std::array<PidGains, kNumJoints> gains;
    double valve_limit = 32000;  ///< the valve's saturation, for the integral's freeze [D/A]
    double tick_s = 1e-3;        ///< the control period [s]
};

class PidController final : public Controller {
public:
    explicit PidController(const PidConfig& config);
    void step(const ControlInput& in, ControlOutput& out) override;

private:
    PidConfig config_;
    std::array<double, kNumJoints> integral_{};  ///< ∫(θd − θ) dt [rad·s]
};

/// The pid block of a model file: `source` and, under `groups`, each joint group's
/// {kp, ki, kd}; every group named, each gain finite and ≥ 0 (InputError naming the key).
std::array<PidGains, kNumJoints> readPidGains(const YamlField& block);

/// The PID that keeps a joint model ẋ = A·x + B·u, x = (θ, θ̇, τ), closed, at least ζ_min damped
/// at its largest loop bandwidth up to `max_bandwidth` [rad/s] (see the top of this file), and
/// that bandwidth.
struct PidDesign {
    PidGains gains;
    double bandwidth = 0;  ///< ω_c = kp·c/a [rad/s] (0: none found)
};
PidDesign designPid(const Eigen::Matrix3d& A, const Eigen::Vector3d& B, double zeta_min, double max_bandwidth);

/// The closed loop of designPid: its 4 × 4 matrix over (θ, θ̇, τ, ∫e) with θd = 0.
Eigen::Matrix4d pidClosedLoop(const Eigen::Matrix3d& A, const Eigen::Vector3d& B, const PidGains& g);

/// controller.type: pid (controller_registry.h).
ControllerEntry pidControllerEntry();

}  // namespace hydroleg
