// The model reports: hydroleg joints (each joint's inertia and gravity stiffness against the
// paper's joint models), hydroleg lqr (eq. 6's design on those models) and hydroleg gains (every
// gain row against its physics).
#include "commands.h"

#include "hydroleg/analysis/joint_report.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/design/mimo_design.h"
#include "hydroleg/sim/motion_factory.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace hydroleg::cli {
namespace {

struct ModelArgs {
    std::string model_path = kDefaultModel;
    bool json = false;
    bool mimo = false;      ///< lqr only
    std::string designs = "anchored";  ///< lqr --mimo only
    std::string scenario;              ///< lqr --mimo: design at this scenario's start posture
    double rate_hz = 1000;  ///< gains only
};

CLI::App* addModelCommand(CLI::App& app, const char* name, const char* help, ModelArgs& a) {
    auto* sub = app.add_subcommand(name, help);
    sub->add_option("--model", a.model_path, "model YAML")->capture_default_str();
    return sub;
}

int jointsCommand(const ModelArgs& a) {
    const RobotModel model = loadRobotModel(a.model_path);
    const auto joints = calibrateJoints(model);
    if (a.json) {
        std::cout << jointsJson(joints).dump(2) << "\n";
        return 0;
    }
    std::printf("Joint models: pelvis fixed, other joints locked, standard posture\n");
    std::printf("  %-14s %-17s %10s %10s %7s %11s %11s %7s\n", "joint", "paper model", "I",
                "paper I", "dI", "m*g*l", "paper mgl", "dK");
    for (const auto& c : joints) {
        const double dk = c.paper_gravity_stiffness != 0
                              ? 100 * (c.gravity_stiffness / c.paper_gravity_stiffness - 1)
                              : 0;
        std::printf("  %-14s %-17s %10.4f %10.4f %+6.0f%% %11.3f %11.3f %+6.0f%%\n",
                    c.name.c_str(), c.paper_model.c_str(), c.inertia, c.paper_inertia,
                    100 * (c.inertia / c.paper_inertia - 1), c.gravity_stiffness,
                    c.paper_gravity_stiffness, dk);
    }
    return 0;
}

int gainsCommand(const ModelArgs& a) {
    const ModelFile model = loadModelFile(a.model_path);
    const nlohmann::json j = gainsJson(model, a.rate_hz);
    if (a.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    const PendulumParams& body = *model.robot.zmp_pendulum;
    std::printf("Gain rows against their physics (eq. 5 through the actuator; servo_analysis.h)\n"
                "  K = c·k1/(b + c·k3) holds a load with error τ/K; lag = (a/c + k2)/k1 is the error per rad/s;\n"
                "  bias = −k4/k1 the error per rad of θd; D the servo's low-frequency damping. zeta own: the\n"
                "  joint's own model; stance: the robot (%.0f kg at %.3f m) swaying on the joint, sampled at %g Hz.\n",
                body.mass_kg, body.com_height_m, a.rate_hz);
    std::printf("  %-20s %-6s %11s %9s %8s %10s  %9s %8s %8s %8s  %7s %7s %7s\n", "group", "mode", "k1",
                "k2", "k3", "k4", "K N·m/rad", "lag ms", "bias", "D N·m·s", "zeta own", "stance", "sway Hz");
    for (const auto& [group, modes] : j.items())
        for (const char* m : {"low", "middle", "high"}) {
            const auto& r = modes[m];
            const auto& k = r["k"];
            std::printf("  %-20s %-6s %11.0f %9.1f %8.1f %10.1f  %9.0f %8.3f %+8.4f %8.1f  %7.3f %7.3f %7.2f\n",
                        group.c_str(), m, k[0].get<double>(), k[1].get<double>(), k[2].get<double>(),
                        k[3].get<double>(), r["stiffness_Nm_per_rad"].get<double>(),
                        1e3 * r["lag_s"].get<double>(), r["bias"].get<double>(),
                        r["servo_damping_Nms_per_rad"].get<double>(), r["own_zeta"].get<double>(),
                        r["stance_zeta"].get<double>(), r["stance_sway_hz"].get<double>());
        }
    return 0;
}

/// The per-leg MIMO designs (design/mimo_design.h), the three modes at the controller's 1 kHz:
/// swing from the plant held still in the air, double support and stance as --designs says.
int mimoCommand(const ModelArgs& a) {
    std::optional<Scenario> sc;
    if (!a.scenario.empty()) sc = loadScenario(a.scenario);
    const ModelFile file = loadModelFile(sc ? sc->model_file : a.model_path);
    const RobotModel& model = file.robot;
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model.standardAngle(jointNames()[i]);
    if (sc) {  // the posture the scenario starts standing at, as a run designs there
        const Humanoid nominal(model, Support::Ground, sc->pelvis_height_m);
        q = makeMotion(*sc, model, nominal)->targets(0).q;
    }
    const Eigen::Vector3d w = file.control.lqr.diagonal();
    nlohmann::json out = nlohmann::json::object();
    const MimoDesignKind kind = a.designs == "standing" ? MimoDesignKind::Standing
                                : a.designs == "swing"  ? MimoDesignKind::Swing
                                                        : MimoDesignKind::Anchored;
    const ModeDesigns m = modeDesigns(model, file.control.lqr, 1e-3, kind, 0.8, &q);
    for (const auto& [mode, designs] : {std::make_pair("swing", &m.swing),
                                        std::make_pair("double_support", &m.double_support),
                                        std::make_pair("stance", &m.stance)})
    for (int leg = 0; leg < 2; ++leg) {
        const LegLqrDesign& d = (*designs)[leg];
        nlohmann::json poles = nlohmann::json::array();
        for (Eigen::Index k = 0; k < d.poles.size(); ++k) poles.push_back({d.poles(k).real(), d.poles(k).imag()});
        const std::string name = leg == 0 ? "left" : "right";
        out[name][mode] = {{"dt_s", d.dt_s}, {"A", matrixJson(d.A)}, {"B", matrixJson(d.B)},
                           {"Q", matrixJson(d.Q)}, {"R", matrixJson(d.R)}, {"K", matrixJson(d.K)},
                           {"poles", poles}, {"riccati_relative_residual", d.relative_residual},
                           {"gain_coupling", d.coupling}};
        if (d.C.size() > 0) {  // a standing design: the whole plant seen through C, both legs' F
            out[name][mode]["C"] = matrixJson(d.C);
            out[name][mode]["F"] = matrixJson(d.F);
            out[name][mode]["cost_start"] = d.cost_start;
            out[name][mode]["cost"] = d.cost;
        }
        if (!a.json) {
            double slow = 1, fast = 0;
            for (Eigen::Index k = 0; k < d.poles.size(); ++k)
                slow = std::min(slow, 1 - std::abs(d.poles(k))), fast = std::max(fast, 1 - std::abs(d.poles(k)));
            const std::string how = std::string(mode) == "swing" ? "in the air, the leg's own model"
                                    : d.C.size() > 0 ? "the whole plant standing on its pads, output feedback"
                                    : std::string(kind == MimoDesignKind::Swing ? "the swing design"
                                                                                : "the leg anchored on a rigid sole");
            std::printf("%s leg, %s (%s), discrete at %g ms, Q = diag(%g, %g, %g)·dt, R = %g·dt\n", name.c_str(), mode,
                        how.c_str(), 1e3 * d.dt_s, w[0], w[1], w[2], file.control.lqr.R);
            if (d.C.size() > 0)
                std::printf("  cost tr(P·X0) %.4g from the swing gains, %.4g designed", d.cost_start, d.cost);
            else
                std::printf("  residual %.1e", d.relative_residual);
            std::printf("; gain coupling ‖K off-joint‖ / ‖K own-joint‖ = %.3f; pole radii %.5f … %.5f\n"
                        "  own-joint gains [k_θ, k_θ̇, k_τ]:\n",
                        d.coupling, 1 - fast, 1 - slow);
            for (int j = 0; j < kJointsPerLeg; ++j)
                std::printf("    %-14s %12.1f %10.2f %8.3f\n", jointNames()[leg * kJointsPerLeg + j].c_str(),
                            d.K(j, 3 * j), d.K(j, 3 * j + 1), d.K(j, 3 * j + 2));
        }
    }
    // each mode's gains on both legs, closed on the whole plant standing at the design posture
    // and with the pelvis 4 cm lower and higher
    Humanoid ground(model, Support::Ground, 1.0);
    ground.system().realizeTopology();
    const LegGeometry gl = model.legGeometry(true), gr = model.legGeometry(false);
    const double height = standingLegHeight(model, q);
    if (!a.json)
        std::printf("Each mode's gains on both legs (stance never runs on both), closed on the whole plant standing\n"
                    "on its pads (largest |z| and its frequency), at the design posture (leg height %.3f m) and 4 cm\n"
                    "lower and higher:\n", height);
    for (const auto& [mode, designs] : {std::make_pair("swing", &m.swing),
                                        std::make_pair("double_support", &m.double_support),
                                        std::make_pair("stance", &m.stance)}) {
        nlohmann::json loops = nlohmann::json::array();
        if (!a.json) std::printf("  %-15s", mode);
        for (double dz : {0.0, -0.04, 0.04}) {
            const JointTargets t = pelvisOffsetAngles(gl, gr, height + dz, Eigen::Vector3d::Zero());
            if (dz != 0 && !t.reachable()) {
                loops.push_back({{"leg_height_m", height + dz}, {"reachable", false}});
                if (!a.json) std::printf("  (out of reach)       ");
                continue;
            }
            const std::array<double, kNumJoints> qz = dz == 0 ? q : t.q;
            const StandingLoop loop = closeOnStandingPlant(ground, holdingState(ground, qz), *designs, 1e-3);
            loops.push_back({{"leg_height_m", height + dz}, {"radius", loop.radius}, {"frequency_hz", loop.frequency_hz}});
            if (!a.json)
                std::printf("  %.5f at %5.1f Hz%s", loop.radius, loop.frequency_hz, loop.radius < 1 ? "" : " UNSTABLE");
        }
        out["standing_closed_loop"][mode] = loops;
        if (!a.json) std::printf("\n");
    }
    if (a.json) std::cout << out.dump(1) << "\n";
    return 0;
}

int lqrCommand(const ModelArgs& a) {
    if (a.mimo) return mimoCommand(a);
    const ModelFile model = loadModelFile(a.model_path);
    const nlohmann::json j = lqrJson(model);
    if (a.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("LQR on the paper's joint models, Q = diag(%g, %g, %g), R = %g\n",
                model.control.lqr.Q(0, 0), model.control.lqr.Q(1, 1), model.control.lqr.Q(2, 2), model.control.lqr.R);
    for (const auto& [name, r] : j.items()) {
        std::printf("  %-17s K = [%12.3f %10.3f %8.4f]  residual %.1e  poles:", name.c_str(),
                    r["K"][0].get<double>(), r["K"][1].get<double>(), r["K"][2].get<double>(),
                    r["riccati_relative_residual"].get<double>());
        for (const auto& p : r["poles"])
            std::printf(" %.1f%+.1fi", p[0].get<double>(), p[1].get<double>());
        std::printf("\n");
    }
    return 0;
}

}  // namespace

Command addJointsCommand(CLI::App& app) {
    auto a = std::make_shared<ModelArgs>();
    auto* sub = addModelCommand(app, "joints", "Each joint's inertia and gravity stiffness vs the paper", *a);
    sub->add_flag("--json", a->json, "print JSON");
    return {sub, [a] { return jointsCommand(*a); }};
}

Command addLqrCommand(CLI::App& app) {
    auto a = std::make_shared<ModelArgs>();
    auto* sub = addModelCommand(app, "lqr", "LQR gains on the paper's five joint models", *a);
    sub->add_flag("--json", a->json, "print JSON");
    sub->add_flag("--mimo", a->mimo, "the per-leg multi-joint designs on the coupled model (issue 24)");
    sub->add_option("--designs", a->designs, "with --mimo: how double support and stance are designed")
        ->check(CLI::IsMember({"anchored", "standing", "swing"}))
        ->capture_default_str();
    sub->add_option("--scenario", a->scenario,
                    "with --mimo: design the support modes at this scenario's start posture (default: the model's "
                    "standard posture)");
    return {sub, [a] { return lqrCommand(*a); }};
}

Command addGainsCommand(CLI::App& app) {
    auto a = std::make_shared<ModelArgs>();
    auto* sub = addModelCommand(app, "gains", "Each gain row's stiffness, lag, bias and damping (stance and own)", *a);
    sub->add_option("--rate", a->rate_hz, "controller rate [Hz] of the sampled stance loop")
        ->check(positiveNumber())->capture_default_str();
    sub->add_flag("--json", a->json, "print JSON");
    return {sub, [a] { return gainsCommand(*a); }};
}

}  // namespace hydroleg::cli
