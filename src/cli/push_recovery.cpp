// hydroleg push-recovery SCENARIO: the largest pelvis impulse survived per heading and time, by
// bisection (analysis/push_recovery.h); a table, push_recovery.json and a polar figure.
#include "commands.h"

#include "hydroleg/analysis/push_recovery.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/output_lock.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/plot/sweep_plot.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/util/interrupt.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace fs = std::filesystem;

namespace hydroleg::cli {
namespace {

struct PushRecoveryArgs {
    std::string scenario_path, out;
    PushRecoveryOptions opts;
    bool no_plot = false;
};

int pushRecoveryCommand(const PushRecoveryArgs& a) {
    const Scenario sc = loadScenario(a.scenario_path);
    const RobotModel model = loadRobotModel(sc.model_file);
    const std::string out = a.out.empty() ? (fs::path("renders") / ("push_recovery_" + sc.name)).string() : a.out;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) throw InputError(out + ": cannot create output directory (" + ec.message() + ")");
    const OutputLock lock(out);
    installInterruptHandlers();
    const auto points = pushRecovery(sc, model, a.opts);
    const nlohmann::json j = pushRecoveryJson(sc, a.opts, points);
    const std::string file = (fs::path(out) / "push_recovery.json").string();
    writeFileAtomic(file, j.dump(2) + "\n");
    std::cout << pushRecoveryTable(points, a.opts) << "  wrote " << file << "\n";
    if (const int sig = interruptSignal()) {
        std::cerr << "hydroleg: push-recovery interrupted by signal " << sig
                  << "; the brackets reached so far are in " << file << "\n";
        return 128 + sig;
    }
    if (!a.no_plot) std::cout << "  wrote " << plotPushRecovery(out, j) << "\n";
    return 0;
}

}  // namespace

Command addPushRecoveryCommand(CLI::App& app) {
    auto a = std::make_shared<PushRecoveryArgs>();
    auto* cmd = app.add_subcommand("push-recovery",
                                   "The largest pelvis impulse a ground scenario survives, per heading and push time "
                                   "(bisection; docs/robustness.md)");
    cmd->add_option("scenario", a->scenario_path, "a scenario with support: ground")->required();
    cmd->add_option("--directions", a->opts.directions, "headings, evenly spaced from +x (forward) towards +y (left)")
        ->check(CLI::Range(1, 360))->capture_default_str();
    cmd->add_option("--at", a->opts.at_s, "run times of the push [s] (default: the middle of the run)")
        ->check(finiteNumber(0, 3600));
    cmd->add_option("--duration", a->opts.duration_s, "each push's duration [s]")->check(finiteNumber(1e-3, 10))
        ->capture_default_str();
    cmd->add_option("--first", a->opts.first_Ns, "the first impulse probed [N·s]")->check(positiveNumber())
        ->capture_default_str();
    cmd->add_option("--max", a->opts.max_Ns, "the largest impulse tried [N·s]")->check(positiveNumber())
        ->capture_default_str();
    cmd->add_option("--tolerance", a->opts.tolerance, "the bracket's final width, relative")
        ->check(finiteNumber(1e-4, 0.5))->capture_default_str();
    cmd->add_option("--horizon", a->opts.horizon_s, "how long each probe runs after its push [s]")
        ->check(finiteNumber(0.1, 600))->capture_default_str();
    cmd->add_option("--threads", a->opts.threads, "parallel probes")->check(CLI::Range(1, 64))->capture_default_str();
    cmd->add_option("--out", a->out, "folder for push_recovery.json and the figure (default renders/push_recovery_<name>/)");
    cmd->add_flag("--no-plot", a->no_plot, "skip the polar figure (no gnuplot needed)");
    return {cmd, [a] { return pushRecoveryCommand(*a); }};
}

}  // namespace hydroleg::cli
