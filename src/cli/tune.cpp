// hydroleg tune SCENARIO...: refine one gain row by simulation (the paper's III.B, automated),
// and with --write record it in the model file with the command that found it.
#include "commands.h"

#include "hydroleg/analysis/tune.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/util/interrupt.h"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace hydroleg::cli {
namespace {

struct TuneArgs {
    std::vector<std::string> scenario_paths;
    std::string mode;
    bool write = false, around = false;
    double duration = 0, min_damping = 0.025, target_max = 0, target_mean = 0, min_stance = 0;
    int threads = 2;
    std::vector<std::string> only_groups, k4_from;
    std::vector<double> k1s, k2s, k3s;
    std::string vibration = "valve";
    double max_zmp_growth = 0;
};

TuneOptions tuneOptions(const TuneArgs& a) {
    TuneOptions opts;
    opts.duration_s = a.duration;
    opts.threads = a.threads;
    opts.min_damping_ratio = a.min_damping;
    if (a.min_stance > 0) opts.min_stance_damping = a.min_stance;
    if (!a.mode.empty()) opts.mode = parseGainMode(a.mode);
    opts.around_current = a.around;
    if (a.target_max > 0 && a.target_mean > 0) {
        opts.target_max_rad = a.target_max;
        opts.target_mean_rad = a.target_mean;
    } else if (a.target_max > 0 || a.target_mean > 0) {
        throw InputError("--target-max and --target-mean go together");
    }
    if (a.around) {  // a local grid around a row that already works
        opts.k1_scales = {1.0, 1.25, 1.6, 2.0};
        opts.k2_scales = {2.0, 1.0, 0.5};
        opts.k3_scales = {1.0, 0.75, 0.5};
    }
    // with a stance floor k2 is derived: s2 times the least k2 that damps the stance sway
    if (opts.min_stance_damping) opts.k2_scales = {1.0, 1.5};
    opts.only_groups = a.only_groups;
    opts.k4_from = a.k4_from;
    if (a.max_zmp_growth > 0) opts.max_zmp_swing_growth = a.max_zmp_growth;
    if (a.vibration == "motion") opts.vibration = TuneOptions::Vibration::Motion;
    if (!a.k1s.empty()) opts.k1_scales = a.k1s;
    if (!a.k2s.empty()) opts.k2_scales = a.k2s;
    if (!a.k3s.empty()) opts.k3_scales = a.k3s;
    return opts;
}

/// The command line that reproduces this tuning, recorded as the written rows' source.
std::string commandLine(const TuneArgs& a, const TuneOptions& opts) {
    std::string cmd = "hydroleg tune";
    for (const auto& p : a.scenario_paths) cmd += " " + p;
    if (!a.mode.empty()) cmd += " --mode " + a.mode;
    if (a.around) cmd += " --around-current";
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
    list("--groups", a.only_groups);
    list("--k1-scales", a.k1s);
    list("--k2-scales", a.k2s);
    list("--k3-scales", a.k3s);
    if (a.vibration == "motion") cmd += " --vibration motion";
    list("--k4-from", a.k4_from);
    if (a.max_zmp_growth > 0) {
        std::ostringstream s;
        s << " --max-zmp-growth " << a.max_zmp_growth;
        cmd += s.str();
    }
    if (opts.target_max_rad) {
        char t[96];
        std::snprintf(t, sizeof t, " --target-max %g --target-mean %g", a.target_max, a.target_mean);
        cmd += t;
    }
    return cmd;
}

int tuneCommand(const TuneArgs& a) {
    std::vector<Scenario> scenarios;
    for (const auto& p : a.scenario_paths) scenarios.push_back(loadScenario(p));
    for (const auto& sc : scenarios) {
        if (sc.model_file != scenarios.front().model_file)
            throw InputError(sc.file, "all tuned scenarios must use the same model file");
        if (a.write && sc.plant.any())
            refuseScenarioKey(sc, "plant", "tune --write keeps its gains in the model file; tuned on a plant: block they "
                                           "would be the mismatched plant's: tune without --write, or remove it");
    }
    const ModelFile model = loadModelFile(scenarios.front().model_file);
    const TuneOptions opts = tuneOptions(a);
    const std::string cmd = commandLine(a, opts);
    std::string names;
    for (std::size_t i = 0; i < scenarios.size(); ++i) names += (i ? " + " : "") + scenarios[i].name;

    const GainMode m = opts.mode.value_or(scenarios.front().controller.schedule.fixed_mode);
    std::fprintf(stderr, "hydroleg tune: refining the '%s' rows on %s\n", gainModeName(m),
                 names.c_str());
    installInterruptHandlers();  // Ctrl-C / SIGTERM: stop at the next run, write nothing
    const TuneResult r = tuneGains(scenarios, model, opts);
    if (r.interrupted)
        std::printf("Gain refinement (%s mode) on %s INTERRUPTED by signal %d after %d runs started: the rows\n"
                    "below are where the search stood, not a result, and nothing is written\n",
                    gainModeName(r.mode), names.c_str(), r.interrupt_signal, r.runs);
    else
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
    if (r.interrupted) {
        std::fflush(stdout);
        std::fprintf(stderr, "hydroleg: tune interrupted by signal %d; %s left as it was\n", r.interrupt_signal,
                     model.robot.file.c_str());
        return 128 + r.interrupt_signal;
    }
    if (a.write) {
        int written = 0;
        for (const auto& [g, gr] : r.groups) {
            if (!gr.exercised) continue;  // its row and provenance stay as they were
            char scales[320];
            if (opts.min_stance_damping)  // k2 is derived, not scaled from the base
                std::snprintf(scales, sizeof scales,
                              " --write: %s k1 %.6g x %.3g, k3 %.6g x %.3g by simulation; k2 %.3g x the "
                              "least giving the robot's sway on the joint zeta %.3g; k4 fitted (tune.h)",
                              a.around ? "previous row" : "LQR (eq. 6)", gr.base.k1, gr.k1_scale,
                              gr.base.k3, gr.k3_scale, gr.k2_scale, *opts.min_stance_damping);
            else
                std::snprintf(scales, sizeof scales,
                              " --write: %s [%.6g, %.6g, %.6g] x [%.3g, %.3g, %.3g] by "
                              "simulation, k4 fitted (tune.h)",
                              a.around ? "previous row" : "LQR (eq. 6)", gr.base.k1, gr.base.k2,
                              gr.base.k3, gr.k1_scale, gr.k2_scale, gr.k3_scale);
            writeGainRows(model.robot.file, r.mode, {{g, gr.chosen}}, cmd + scales);
            ++written;
        }
        std::printf("  wrote %d '%s' rows into %s\n", written, gainModeName(r.mode),
                    model.robot.file.c_str());
    }
    return 0;
}

}  // namespace

Command addTuneCommand(CLI::App& app) {
    auto a = std::make_shared<TuneArgs>();
    auto* tune = app.add_subcommand("tune", "Refine the scenario's gain row by simulation (III.B)");
    tune->add_option("scenarios", a->scenario_paths, "scenario YAMLs to tune on (worst case over all)")
        ->required();
    tune->add_option("--target-max", a->target_max, "tracking target, worst max [rad]: least k1 meeting it")
        ->check(positiveNumber());
    tune->add_option("--target-mean", a->target_mean, "tracking target, worst mean [rad]")
        ->check(positiveNumber());
    tune->add_flag("--around-current", a->around,
                   "scale the row's current gains (a local refinement) instead of the LQR design");
    tune->add_option("--mode", a->mode, "row to refine (default: the first scenario's fixed_mode)")
        ->check(CLI::IsMember({"low", "middle", "high"}));
    tune->add_flag("--write", a->write, "write the result into the model YAML");
    tune->add_option("--duration", a->duration, "simulated seconds per run (default: the scenario's)")
        ->check(positiveNumber());
    tune->add_option("--min-damping", a->min_damping,
                     "least closed-loop damping ratio on the joint's own linear model")
        ->check(finiteNumber(0.0, 1.0))->capture_default_str();
    tune->add_option("--groups", a->only_groups, "tune only these joint groups (e.g. hip_roll knee_pitch)");
    tune->add_option("--k1-scales", a->k1s, "k1 scales of the grid (default: by --around-current)")
        ->check(positiveNumber());
    tune->add_option("--k2-scales", a->k2s, "k2 scales of the grid")->check(positiveNumber());
    tune->add_option("--k3-scales", a->k3s, "k3 scales of the grid")->check(positiveNumber());
    tune->add_option("--vibration", a->vibration, "what may not chatter: the valve command or the joint's motion")
        ->check(CLI::IsMember({"valve", "motion"}))->capture_default_str();
    tune->add_option("--k4-from", a->k4_from, "fit k4 on these scenarios (names) only");
    tune->add_option("--max-zmp-growth", a->max_zmp_growth,
                     "reject candidates widening the measured ZMP swing by more than this share (0.1 = 10%)")
        ->check(positiveNumber());
    tune->add_option("--min-stance-damping", a->min_stance,
                     "least damping ratio of the robot swaying on the joint (hydroleg gains' stance column)")
        ->check(finiteNumber(0.0, 1.0));
    tune->add_option("--threads", a->threads, "parallel runs")->check(CLI::Range(1, 64))
        ->capture_default_str();
    return {tune, [a] { return tuneCommand(*a); }};
}

}  // namespace hydroleg::cli
