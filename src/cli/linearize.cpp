// hydroleg linearize SCENARIO [--time T] [--json]: the scenario's plant (its ground: and plant: blocks
// applied, as a run simulates it) linearized at the posture the nominal model's
// scenario's motion asks for at motion time T, held still (sim/linearize.h), each joint's
// diagonal beside eq. (1)'s row of its paper model and our locked-joint figures (hydroleg joints).
#include "commands.h"

#include "hydroleg/analysis/joint_report.h"
#include "hydroleg/sim/linearize.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/sim/motion_factory.h"
#include "hydroleg/sim/scenario.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace hydroleg::cli {
namespace {

struct LinearizeArgs {
    std::string scenario_path;
    double time_s = 0;
    bool json = false;
};

int linearizeCommand(const LinearizeArgs& a) {
    const Scenario sc = loadScenario(a.scenario_path);
    const RobotModel model = loadRobotModel(sc.model_file);
    // the posture from the nominal model, as the controller plans it; the plant linearized there
    // is the scenario's (its ground: and plant: blocks applied, as `hydroleg run` simulates it)
    const RobotModel plant = plantModel(model, sc);
    Humanoid nominal(model, sc.support, sc.pelvis_height_m);
    const std::unique_ptr<Motion> motion = makeMotion(sc, model, nominal);
    Humanoid robot(plant, sc.support, sc.pelvis_height_m);
    robot.system().realizeTopology();
    const JointTargets target = motion->targets(a.time_s);
    if (!target.reachable())
        throw InputError(sc.file, "motion: the pose at motion time " + std::to_string(a.time_s) +
                         " s is out of reach of the " + target.unreachableLegs());
    const SimTK::State s = holdingState(robot, target.q);
    const Linearization L = linearize(robot, s);
    const auto calibration = calibrateJoints(plant);
    nlohmann::json joints = nlohmann::json::object();
    for (int i = 0; i < kNumJoints; ++i) {
        const JointCalibration& c = calibration[i];
        const JointModel& paper = model.paper_models.at(c.paper_model);
        const double inv_i = L.A(L.rate[i], L.torque[i]);
        joints[jointNames()[i]] = {
            {"linearized", {{"dqdd_dq", L.A(L.rate[i], L.angle[i])}, {"dqdd_dqd", L.A(L.rate[i], L.rate[i])},
                            {"dqdd_dtau", inv_i}, {"dtaud_dqd", L.A(L.torque[i], L.rate[i])},
                            {"dtaud_dtau", L.A(L.torque[i], L.torque[i])}, {"dtaud_du", L.B(L.torque[i], i)}}},
            {"paper_eq1", {{"dqdd_dq", paper.A(1, 0)}, {"dqdd_dqd", paper.A(1, 1)}, {"dqdd_dtau", paper.A(1, 2)},
                           {"dtaud_dqd", paper.A(2, 1)}, {"dtaud_dtau", paper.A(2, 2)}, {"dtaud_du", paper.B(2)}}},
            {"locked", {{"inertia", c.inertia}, {"gravity_stiffness", c.gravity_stiffness}}}};
    }
    const Eigen::VectorXcd ev = L.eigenvalues();
    if (a.json) {
        nlohmann::json eig = nlohmann::json::array();
        for (Eigen::Index k = 0; k < ev.size(); ++k) eig.push_back({ev(k).real(), ev(k).imag()});
        const nlohmann::json j = {{"scenario", sc.name},
                                  {"time_s", a.time_s},
                                  {"plant_scaled", sc.plant.any()},
                                  {"ground_override", sc.ground.any()},
                                  {"states", L.states},
                                  {"inputs", std::vector<std::string>(jointNames().begin(), jointNames().end())},
                                  {"A", matrixJson(L.A)},
                                  {"B", matrixJson(L.B)},
                                  {"eigenvalues", eig},
                                  {"step_residual", L.step_residual},
                                  {"joints", joints}};
        std::cout << j.dump(1) << "\n";
        return 0;
    }
    std::printf("Linearization of %s at motion time %g s, held still: %d states, 14 valve inputs\n"
                "  (central differences of Simbody's derivatives; step residual %.1e)\n",
                sc.name.c_str(), a.time_s, int(L.A.rows()), L.step_residual);
    if (sc.plant.any() || sc.ground.any())
        std::printf("  the scenario's plant: its %s applied (the posture is the nominal model's)\n",
                    sc.plant.any() && sc.ground.any() ? "plant: and ground: blocks" : sc.plant.any() ? "plant: block" : "ground: block");
    std::printf("  %-14s %12s %12s %10s | %10s %10s %10s | %10s %9s\n", "joint", "dθ̈/dθ", "dθ̈/dθ̇",
                "dθ̈/dτ", "paper", "paper", "paper", "1/I locked", "-mgl/I");
    for (int i = 0; i < kNumJoints; ++i) {
        const JointCalibration& c = calibration[i];
        const JointModel& paper = model.paper_models.at(c.paper_model);
        std::printf("  %-14s %12.3f %12.3f %10.4f | %10.3f %10.3f %10.4f | %10.4f %9.3f\n", jointNames()[i].c_str(),
                    L.A(L.rate[i], L.angle[i]), L.A(L.rate[i], L.rate[i]), L.A(L.rate[i], L.torque[i]), paper.A(1, 0),
                    paper.A(1, 1), paper.A(1, 2), 1 / c.inertia, -c.gravity_stiffness / c.inertia);
    }
    // the coupling: how much of each joint's response to a torque comes from the other joints'
    double worst = 0;
    std::string at;
    for (int i = 0; i < kNumJoints; ++i)
        for (int j = 0; j < kNumJoints; ++j)
            if (i != j) {
                const double r = std::abs(L.A(L.rate[i], L.torque[j]) / L.A(L.rate[i], L.torque[i]));
                if (r > worst) worst = r, at = jointNames()[i] + " from " + jointNames()[j];
            }
    int unstable = 0;
    double fastest = 0;
    for (Eigen::Index k = 0; k < ev.size(); ++k) {
        unstable += ev(k).real() > 1e-9;
        fastest = std::max(fastest, std::abs(ev(k)));
    }
    std::printf("  largest off-diagonal |dθ̈_i/dτ_j| / |dθ̈_i/dτ_i|: %.3f (%s)\n", worst, at.c_str());
    std::printf("  open-loop eigenvalues: %d with a positive real part, fastest |λ| %.0f rad/s\n", unstable, fastest);
    return 0;
}

}  // namespace

Command addLinearizeCommand(CLI::App& app) {
    auto a = std::make_shared<LinearizeArgs>();
    auto* sub = app.add_subcommand("linearize", "The plant's linear model at a scenario's posture: A, B, eigenvalues, each joint beside eq. (1)");
    sub->add_option("scenario", a->scenario_path, "scenario YAML")->required();
    sub->add_option("--time", a->time_s, "motion time of the posture [s]")->check(finiteNumber(0, 1e4));
    sub->add_flag("--json", a->json, "print A, B, the state names, the eigenvalues and each joint as JSON");
    return {sub, [a] { return linearizeCommand(*a); }};
}

}  // namespace hydroleg::cli
