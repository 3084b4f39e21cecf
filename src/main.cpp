// hydroleg command line: parse → load → build → simulate → write. Exit codes: 0 success,
// 2 bad input (scenario, model, arguments, unwritable output), 1 anything else.
#include "hydroleg/bode.h"
#include "hydroleg/external_tool.h"
#include "hydroleg/frequency_response.h"
#include "hydroleg/joint_report.h"
#include "hydroleg/plot.h"
#include "hydroleg/robot_model.h"
#include "hydroleg/scenario.h"
#include "hydroleg/simulation.h"
#include "hydroleg/summary.h"
#include "hydroleg/sweep.h"
#include "hydroleg/tune.h"
#include "hydroleg/zmp_identify.h"
#include "hydroleg/yaml_check.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using namespace hydroleg;

namespace {

const char* kDefaultModel = "models/hydroleg_humanoid.yaml";

int runCommand(const std::string& scenario_path, std::string out_dir, bool no_render,
               std::optional<double> duration, bool quiet, bool video) {
    Scenario sc = loadScenario(scenario_path);
    if (no_render) sc.output.render.enabled = false;
    if (video && !sc.output.render.enabled)
        throw InputError("--video needs rendered frames: this run has none (" +
                         std::string(no_render ? "--no-render" : "output.render.enabled is false") + ")");
    if (duration && *duration <= sc.settle_s)
        throw InputError("--duration " + std::to_string(*duration) + " must exceed settle_s = " +
                         std::to_string(sc.settle_s));
    if (video && !findExecutable("ffmpeg"))  // say so before the run, not after it
        throw std::runtime_error("--video needs ffmpeg, which is not on PATH: install it with "
                                 "`sudo apt-get install ffmpeg`, or run without --video");
    const RobotModel model = loadRobotModel(sc.model_file);
    std::optional<PaperTable> paper;
    if (!sc.compare_with.empty()) paper = loadPaperTable(model.paper_results_file, sc.compare_with);

    if (out_dir.empty()) out_dir = (fs::path("renders") / sc.name).string();
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec || !fs::is_directory(out_dir))
        throw InputError(out_dir + ": cannot create output directory (" + ec.message() + ")");
    const fs::path probe = fs::path(out_dir) / ".hydroleg_write_test";
    if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
        std::fclose(f);
        fs::remove(probe, ec);
    } else {
        throw InputError(out_dir + ": output directory is not writable");
    }

    if (!quiet) std::cerr << "hydroleg: running " << sc.name << " → " << out_dir << "\n";
    RunOptions opts;
    opts.out_dir = out_dir;
    opts.progress = !quiet;
    opts.duration_override = duration;
    const RunSummary summary = runScenario(sc, model, opts);
    writeSummaryJson((fs::path(out_dir) / "summary.json").string(), summary, paper);
    printTrackingTable(std::cout, summary, paper);
    std::cout << "  wrote " << (fs::path(out_dir) / "trajectory.csv").string() << " ("
              << summary.rows << " rows) and summary.json\n";
    if (summary.frames > 0) {
        std::printf("  rendered %d frames (%d x %d) in %.2f s: %.1f frames/s\n", summary.frames,
                    sc.output.render.width, sc.output.render.height, summary.render_wall_s,
                    summary.frames / std::max(summary.render_wall_s, 1e-9));
        std::fflush(stdout);
    }
    if (video) {
        const std::string mp4 = assembleVideo(out_dir, sc.output.render.fps);
        std::cout << "  wrote " << mp4 << "\n";
    }
    return 0;
}

int sweepCommand(const std::vector<std::string>& paths, const SweepOptions& opts, std::string out,
                 bool json) {
    std::vector<Scenario> scenarios;
    for (const auto& p : paths) {
        scenarios.push_back(loadScenario(p));
        checkSweepable(scenarios.back());  // before anything is written
    }
    if (out.empty()) out = (fs::path("renders") / ("sweep_" + scenarios.front().name)).string();
    std::error_code ec;
    fs::create_directories(out, ec);
    const std::string file = (fs::path(out) / "sweep.json").string();
    std::ofstream probe(file);
    if (!probe) throw InputError(file + ": cannot write");
    const auto cells = runSweep(scenarios, opts);
    const nlohmann::json j = sweepJson(cells);
    probe << j.dump(2) << "\n";
    if (json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cout << sweepTable(cells) << "  wrote " << file << "\n";
    return 0;
}

int zmpIdentifyCommand(const std::string& scenario_path, bool write) {
    const Scenario sc = loadScenario(scenario_path);
    const RobotModel model = loadRobotModel(sc.model_file);
    const std::string out = (fs::path("renders") / sc.name).string();
    fs::create_directories(out);
    const ZmpIdentification id = identifyZmpPendulum(sc, model, out);
    const PendulumParams& p = id.fit.params;
    std::printf("Pendulum of the ZMP controller, fitted to the ZMP's response to a %.3f m pelvis step\n",
                sc.pelvis_step.step_y_m);
    std::printf("  mass %.3f kg, mass-centre height %.4f m (Simbody, standing)\n", p.mass_kg, p.com_height_m);
    std::printf("  spring K = %.6g N·m/rad (m·g·h = %.1f), damper c = %.4g N·m·s/rad, pelvis share α = %.4f\n",
                p.stiffness_Nm_per_rad, p.mass_kg * p.gravity_mps2 * p.com_height_m, p.damping_Nms_per_rad,
                p.pelvis_share);
    std::printf("  lean mode %.3f Hz, damping ratio %.3f; fit rms %.3g m over %d samples (%s/trajectory.csv)\n",
                id.natural_frequency_hz, id.damping_ratio, id.fit.rms_error_m, id.samples, out.c_str());
    if (write) {
        char src[256];
        std::snprintf(src, sizeof src, "hydroleg zmp-identify %s --write: fit rms %.3g m, lean mode %.3f Hz, damping ratio %.3f",
                      scenario_path.c_str(), id.fit.rms_error_m, id.natural_frequency_hz, id.damping_ratio);
        writeZmpPendulum(model.file, p, src);
        std::printf("  wrote zmp_pendulum into %s\n", model.file.c_str());
    }
    return 0;
}

int bodeCommand(const std::string& model_path, const BodeOptions& opts, std::string out_dir, bool json) {
    const RobotModel model = loadRobotModel(model_path);
    const BodeResult r = runBode(model, opts);
    if (out_dir.empty()) out_dir = (fs::path("renders") / ("bode_" + opts.joint)).string();
    const auto files = writeBodeOutputs(r, out_dir);
    if (json) {
        std::cout << bodeJson(r).dump(2) << "\n";
        return 0;
    }
    const Bode m = toBode(r.measured), p = toBode(r.paper), w = toBode(r.own);
    std::printf("Torque per valve command of %s (pelvis fixed, other joints held), vs the paper's %s model\n",
                r.joint.c_str(), r.paper_model.c_str());
    std::printf("  %9s  %9s %9s  %9s %9s  %7s %7s  %9s %9s  %9s\n", "f [Hz]", "sim dB", "sim deg",
                "paper dB", "paper deg", "d dB", "d deg", "own dB", "own deg", "|dθ| rad");
    for (size_t i = 0; i < r.frequency_hz.size(); ++i)
        std::printf("  %9.3f  %9.2f %9.1f  %9.2f %9.1f  %+7.2f %+7.1f  %9.2f %9.1f  %9.4f\n",
                    r.frequency_hz[i], m.magnitude_db[i], m.phase_deg[i], p.magnitude_db[i],
                    p.phase_deg[i], m.magnitude_db[i] - p.magnitude_db[i],
                    phaseDifferenceDeg(m.phase_deg[i], p.phase_deg[i]), w.magnitude_db[i],
                    w.phase_deg[i], r.excursion_rad[i]);
    for (const auto& f : files) std::printf("  wrote %s\n", f.c_str());
    return 0;
}

int jointsCommand(const std::string& model_path, bool json) {
    const RobotModel model = loadRobotModel(model_path);
    const auto joints = calibrateJoints(model);
    if (json) {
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

int gainsCommand(const std::string& model_path, double rate_hz, bool json) {
    const RobotModel model = loadRobotModel(model_path);
    const nlohmann::json j = gainsJson(model, rate_hz);
    if (json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    const PendulumParams& body = *model.zmp_pendulum;
    std::printf("Gain rows against their physics (eq. 5 through the actuator; DESIGN, servo_analysis.h)\n"
                "  K = c·k1/(b + c·k3) holds a load with error τ/K; lag = (a/c + k2)/k1 is the error per rad/s;\n"
                "  bias = −k4/k1 the error per rad of θd; D the servo's low-frequency damping. zeta own: the\n"
                "  joint's own model; stance: the robot (%.0f kg at %.3f m) swaying on the joint, sampled at %g Hz.\n",
                body.mass_kg, body.com_height_m, rate_hz);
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

int lqrCommand(const std::string& model_path, bool json) {
    const RobotModel model = loadRobotModel(model_path);
    const nlohmann::json j = lqrJson(model);
    if (json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("LQR on the paper's joint models, Q = diag(%g, %g, %g), R = %g\n",
                model.lqr_Q(0, 0), model.lqr_Q(1, 1), model.lqr_Q(2, 2), model.lqr_R);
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

int tuneCommand(const std::vector<std::string>& scenario_paths, const std::string& mode,
                bool write, double duration, int threads, double min_damping, bool around,
                double target_max, double target_mean, double min_stance,
                const std::vector<std::string>& only_groups, const std::vector<double>& k1s,
                const std::vector<double>& k2s, const std::vector<double>& k3s,
                const std::string& vibration, const std::vector<std::string>& k4_from,
                double max_zmp_growth) {
    std::vector<Scenario> scenarios;
    for (const auto& p : scenario_paths) scenarios.push_back(loadScenario(p));
    for (const auto& sc : scenarios)
        if (sc.model_file != scenarios.front().model_file)
            throw InputError(sc.file + ": all tuned scenarios must use the same model file");
    const RobotModel model = loadRobotModel(scenarios.front().model_file);
    TuneOptions opts;
    opts.duration_s = duration;
    opts.threads = threads;
    opts.min_damping_ratio = min_damping;
    if (min_stance > 0) opts.min_stance_damping = min_stance;
    if (!mode.empty()) opts.mode = parseGainMode(mode);
    opts.around_current = around;
    if (target_max > 0 && target_mean > 0) {
        opts.target_max_rad = target_max;
        opts.target_mean_rad = target_mean;
    } else if (target_max > 0 || target_mean > 0) {
        throw InputError("--target-max and --target-mean go together");
    }
    if (around) {  // a local grid around a row that already works
        opts.k1_scales = {1.0, 1.25, 1.6, 2.0};
        opts.k2_scales = {2.0, 1.0, 0.5};
        opts.k3_scales = {1.0, 0.75, 0.5};
    }
    // with a stance floor k2 is derived: s2 times the least k2 that damps the stance sway
    if (opts.min_stance_damping) opts.k2_scales = {1.0, 1.5};
    opts.only_groups = only_groups;
    opts.k4_from = k4_from;
    if (max_zmp_growth > 0) opts.max_zmp_swing_growth = max_zmp_growth;
    if (vibration == "motion") opts.vibration = TuneOptions::Vibration::Motion;
    if (!k1s.empty()) opts.k1_scales = k1s;
    if (!k2s.empty()) opts.k2_scales = k2s;
    if (!k3s.empty()) opts.k3_scales = k3s;
    std::string names, cmd = "hydroleg tune";
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        names += (i ? " + " : "") + scenarios[i].name;
        cmd += " " + scenario_paths[i];
    }
    if (!mode.empty()) cmd += " --mode " + mode;
    if (around) cmd += " --around-current";
    if (opts.min_stance_damping) cmd += " --min-stance-damping " + std::to_string(*opts.min_stance_damping).substr(0, 5);
    auto list = [&](const char* flag, const auto& v) {
        if (v.empty()) return;
        cmd += std::string(" ") + flag;
        for (const auto& x : v) {
            std::ostringstream s;
            s << x;
            cmd += " " + s.str();
        }
    };
    list("--groups", only_groups);
    list("--k1-scales", k1s);
    list("--k2-scales", k2s);
    list("--k3-scales", k3s);
    if (vibration == "motion") cmd += " --vibration motion";
    list("--k4-from", k4_from);
    if (max_zmp_growth > 0) {
        std::ostringstream s;
        s << " --max-zmp-growth " << max_zmp_growth;
        cmd += s.str();
    }
    if (opts.target_max_rad) {
        char t[96];
        std::snprintf(t, sizeof t, " --target-max %g --target-mean %g", target_max, target_mean);
        cmd += t;
    }
    const GainMode m = opts.mode.value_or(scenarios.front().controller.fixed_mode);
    std::fprintf(stderr, "hydroleg tune: refining the '%s' rows on %s\n", gainModeName(m),
                 names.c_str());
    const TuneResult r = tuneGains(scenarios, model, opts);
    std::printf("Gain refinement (%s mode) on %s, %d simulation runs\n", gainModeName(r.mode),
                names.c_str(), r.runs);
    std::printf("  %-12s %12s %10s %9s %11s   %-15s %9s %9s %6s\n", "group", "k1", "k2", "k3",
                "k4", "scales k1/k2/k3", "max err", "mean err", "zeta");
    for (const auto& [g, gr] : r.groups) {
        char scales[32] = "not exercised";
        if (gr.exercised)
            std::snprintf(scales, sizeof scales, "%4.2f/%4.2f/%4.2f", gr.k1_scale, gr.k2_scale,
                          gr.k3_scale);
        std::printf("  %-12s %12.1f %10.2f %9.3f %11.2f   %-15s %9.4f %9.4f %6.3f\n", g.c_str(),
                    gr.chosen.k1, gr.chosen.k2, gr.chosen.k3, gr.chosen.k4, scales,
                    gr.worst_max_error, gr.worst_mean_error, gr.damping_ratio);
    }
    if (write) {
        int written = 0;
        for (const auto& [g, gr] : r.groups) {
            if (!gr.exercised) continue;  // its row and provenance stay as they were
            char scales[320];
            if (opts.min_stance_damping)  // k2 is derived, not scaled from the base
                std::snprintf(scales, sizeof scales,
                              " --write: %s k1 %.6g x %.3g, k3 %.6g x %.3g by simulation; k2 %.3g x the "
                              "least giving the robot's sway on the joint zeta %.3g; k4 fitted (tune.h)",
                              around ? "previous row" : "LQR (eq. 6)", gr.base.k1, gr.k1_scale,
                              gr.base.k3, gr.k3_scale, gr.k2_scale, *opts.min_stance_damping);
            else
                std::snprintf(scales, sizeof scales,
                              " --write: %s [%.6g, %.6g, %.6g] x [%.3g, %.3g, %.3g] by "
                              "simulation, k4 fitted (tune.h)",
                              around ? "previous row" : "LQR (eq. 6)", gr.base.k1, gr.base.k2,
                              gr.base.k3, gr.k1_scale, gr.k2_scale, gr.k3_scale);
            writeGainRows(model.file, r.mode, {{g, gr.chosen}}, cmd + scales);
            ++written;
        }
        std::printf("  wrote %d '%s' rows into %s\n", written, gainModeName(r.mode),
                    model.file.c_str());
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"hydroleg: joint position control of a hydraulic humanoid's legs (Simbody)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", HYDROLEG_VERSION);

    std::string scenario_path, out_dir, model_path = kDefaultModel;
    bool no_render = false, quiet = false, json = false, video = false;
    double duration = 0;
    auto* run = app.add_subcommand("run", "Run a scenario: trajectory.csv, summary.json, table");
    run->add_option("scenario", scenario_path, "scenario YAML")->required();
    run->add_option("--out", out_dir, "output folder (default renders/<name>/)");
    run->add_flag("--no-render", no_render, "do not render frames");
    auto* dur = run->add_option("--duration", duration, "simulated seconds (overrides the file)")
                    ->check(CLI::PositiveNumber);
    run->add_flag("--quiet", quiet, "no progress on stderr");
    run->add_flag("--video", video, "also assemble the frames into run.mp4 (needs ffmpeg)");

    auto* joints = app.add_subcommand("joints", "Each joint's inertia and gravity stiffness vs the paper");
    joints->add_option("--model", model_path, "model YAML")->capture_default_str();
    joints->add_flag("--json", json, "print JSON");

    auto* lqr = app.add_subcommand("lqr", "LQR gains on the paper's five joint models");
    lqr->add_option("--model", model_path, "model YAML")->capture_default_str();
    lqr->add_flag("--json", json, "print JSON");

    SweepOptions sweep_opts;
    std::vector<std::string> sweep_paths;
    std::string sweep_out;
    double sweep_duration = 0;
    auto* sweep = app.add_subcommand("sweep", "Amplitude × frequency table of up-down / side-to-side scenarios");
    sweep->add_option("scenarios", sweep_paths, "scenario YAMLs (each becomes a column)")->required();
    sweep->add_option("--peak-to-peak", sweep_opts.peak_to_peak_m, "amplitudes, peak to peak [m]")
        ->check(CLI::PositiveNumber)->capture_default_str();
    sweep->add_option("--frequencies", sweep_opts.frequency_hz, "frequencies [Hz]")
        ->check(CLI::PositiveNumber)->capture_default_str();
    sweep->add_option("--duration", sweep_duration, "simulated seconds per run (default: the scenario's)")
        ->check(CLI::PositiveNumber);
    sweep->add_option("--threads", sweep_opts.threads, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
    sweep->add_option("--out", sweep_out, "folder for sweep.json (default renders/sweep_<first scenario>/)");
    sweep->add_flag("--json", json, "print JSON instead of the table");

    double gains_rate = 1000;
    auto* gains = app.add_subcommand("gains", "Each gain row's stiffness, lag, bias and damping (stance and own)");
    gains->add_option("--model", model_path, "model YAML")->capture_default_str();
    gains->add_option("--rate", gains_rate, "controller rate [Hz] of the sampled stance loop")
        ->check(CLI::PositiveNumber)->capture_default_str();
    gains->add_flag("--json", json, "print JSON");

    bool write = false;
    int threads = 2;
    double tune_duration = 0, min_damping = 0.025;
    auto* tune = app.add_subcommand("tune", "Refine the scenario's gain row by simulation (III.B)");
    std::vector<std::string> tune_paths;
    std::string tune_mode;
    tune->add_option("scenarios", tune_paths, "scenario YAMLs to tune on (worst case over all)")
        ->required();
    bool around = false;
    double target_max = 0, target_mean = 0;
    tune->add_option("--target-max", target_max, "tracking target, worst max [rad]: least k1 meeting it")
        ->check(CLI::PositiveNumber);
    tune->add_option("--target-mean", target_mean, "tracking target, worst mean [rad]")
        ->check(CLI::PositiveNumber);
    tune->add_flag("--around-current", around,
                   "scale the row's current gains (a local refinement) instead of the LQR design");
    tune->add_option("--mode", tune_mode, "row to refine (default: the first scenario's fixed_mode)")
        ->check(CLI::IsMember({"low", "middle", "high"}));
    tune->add_flag("--write", write, "write the result into the model YAML");
    tune->add_option("--duration", tune_duration, "simulated seconds per run (default: the scenario's)")
        ->check(CLI::PositiveNumber);
    tune->add_option("--min-damping", min_damping,
                     "least closed-loop damping ratio on the joint's own linear model")
        ->check(CLI::Range(0.0, 1.0))->capture_default_str();
    double min_stance = 0;
    std::vector<std::string> tune_groups;
    std::vector<double> tune_k1s, tune_k2s, tune_k3s;
    tune->add_option("--groups", tune_groups, "tune only these joint groups (e.g. hip_roll knee_pitch)");
    tune->add_option("--k1-scales", tune_k1s, "k1 scales of the grid (default: by --around-current)")
        ->check(CLI::PositiveNumber);
    tune->add_option("--k2-scales", tune_k2s, "k2 scales of the grid")->check(CLI::PositiveNumber);
    tune->add_option("--k3-scales", tune_k3s, "k3 scales of the grid")->check(CLI::PositiveNumber);
    std::string tune_vibration = "valve";
    std::vector<std::string> tune_k4_from;
    tune->add_option("--vibration", tune_vibration, "what may not chatter: the valve command or the joint's motion")
        ->check(CLI::IsMember({"valve", "motion"}))->capture_default_str();
    tune->add_option("--k4-from", tune_k4_from, "fit k4 on these scenarios (names) only");
    double tune_zmp_growth = 0;
    tune->add_option("--max-zmp-growth", tune_zmp_growth,
                     "reject candidates widening the measured ZMP swing by more than this share (0.1 = 10%)")
        ->check(CLI::PositiveNumber);
    tune->add_option("--min-stance-damping", min_stance,
                     "least damping ratio of the robot swaying on the joint (hydroleg gains' stance column)")
        ->check(CLI::Range(0.0, 1.0));
    tune->add_option("--threads", threads, "parallel runs")->check(CLI::Range(1, 64))
        ->capture_default_str();

    BodeOptions bode_opts;
    std::string bode_out;
    auto* bode = app.add_subcommand("bode", "The paper's Fig. 2: a joint's torque response to a sine valve command");
    bode->add_option("--joint", bode_opts.joint, "joint name, e.g. l_hip_pitch")->required();
    bode->add_option("--model", model_path, "model YAML")->capture_default_str();
    bode->add_option("--frequencies", bode_opts.frequencies_hz, "frequencies [Hz] (default: 24 from 0.2 to 60, log-spaced)")
        ->check(CLI::PositiveNumber);
    bode->add_option("--amplitude", bode_opts.amplitude, "valve sine amplitude [D/A units]")
        ->check(CLI::PositiveNumber)->capture_default_str();
    bode->add_option("--rate", bode_opts.rate_hz, "valve update rate [Hz]")->check(CLI::Range(100.0, 100000.0))
        ->capture_default_str();
    bode->add_option("--threads", bode_opts.threads, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
    bode->add_option("--out", bode_out, "folder for bode.json and fig_bode.png (default renders/bode_<joint>/)");
    bode->add_flag("--json", json, "print JSON instead of the table");

    std::string ident_path;
    bool ident_write = false;
    auto* ident = app.add_subcommand("zmp-identify", "Identify the ZMP controller's pendulum from a pelvis_step scenario");
    ident->add_option("scenario", ident_path, "a scenario with motion type pelvis_step")->required();
    ident->add_flag("--write", ident_write, "write the zmp_pendulum block into the model YAML");

    std::string plot_dir;
    auto* plot = app.add_subcommand("plot", "Draw the paper's figures from a run's trajectory.csv (gnuplot)");
    plot->add_option("run_dir", plot_dir, "a run's output folder (holds trajectory.csv)")->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }

    try {
        if (*run)
            return runCommand(scenario_path, out_dir, no_render,
                              dur->count() ? std::optional<double>(duration) : std::nullopt, quiet,
                              video);
        if (*plot) {
            for (const std::string& png : plotRun(plot_dir)) std::cout << "  wrote " << png << "\n";
            return 0;
        }
        if (*ident) return zmpIdentifyCommand(ident_path, ident_write);
        if (*bode) return bodeCommand(model_path, bode_opts, bode_out, json);
        if (*joints) return jointsCommand(model_path, json);
        if (*lqr) return lqrCommand(model_path, json);
        if (*gains) return gainsCommand(model_path, gains_rate, json);
        if (*sweep) {
            if (sweep_duration > 0) sweep_opts.duration_s = sweep_duration;
            return sweepCommand(sweep_paths, sweep_opts, sweep_out, json);
        }
        if (*tune)
            return tuneCommand(tune_paths, tune_mode, write, tune_duration, threads, min_damping,
                               around, target_max, target_mean, min_stance, tune_groups, tune_k1s,
                               tune_k2s, tune_k3s, tune_vibration, tune_k4_from, tune_zmp_growth);
    } catch (const InputError& e) {
        std::cerr << "hydroleg: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "hydroleg: error: " << e.what() << "\n";
        return 1;
    }
    return 1;
}
