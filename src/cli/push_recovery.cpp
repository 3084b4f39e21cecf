// hydroleg push-recovery SCENARIO: the largest pelvis impulse survived per heading and time, by
// bisection (analysis/push_recovery.h); a table, push_recovery.json and a polar figure.
#include "commands.h"

#include "hydroleg/analysis/push_recovery.h"
#include "hydroleg/analysis/sweep_plan.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/output_lock.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/control_config.h"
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
    std::string scenario_path, out, plan, collect;
    PushRecoveryOptions opts;
    int grid = 20;
    bool no_plot = false;
};

/// The options as plan.json keeps them, and back.
nlohmann::json optionsJson(const PushRecoveryOptions& o, int grid) {
    return {{"duration_s", o.duration_s}, {"horizon_s", o.horizon_s}, {"max_Ns", o.max_Ns}, {"grid", grid}};
}

/// --plan DIR: every (heading, time, impulse) of the grid a cell, for GNU parallel or Slurm.
int planCommand(const PushRecoveryArgs& a) {
    const Scenario sc = loadScenario(a.scenario_path);
    const std::string dir = fs::absolute(a.plan).lexically_normal().string();
    prepareSweepPlanDir(dir);
    const auto cells = planPushRecovery(a.scenario_path, sc, a.opts, a.grid, dir);
    SweepPlanOptions po;
    po.hydroleg = fs::canonical("/proc/self/exe").string();
    po.push_recovery = optionsJson(a.opts, a.grid);
    po.push_recovery["scenario"] = sc.name;
    po.push_recovery["scenario_file"] = sc.file;
    writeSweepPlan(dir, cells, po);
    std::cout << "planned " << cells.size() << " probes (" << a.grid << " impulses up to " << a.opts.max_Ns
              << " N·s per heading and time) in " << dir << "\n"
              << "  run them with GNU parallel:  parallel --jobs $(nproc) < " << dir << "/jobs.txt\n"
              << "  or on Slurm:                 sbatch " << dir << "/slurm.sbatch\n"
              << "  then:                        hydroleg push-recovery --collect " << dir << "\n";
    return 0;
}

/// --collect DIR: a plan's finished probes as the table, push_recovery.json and the figure.
int collectCommand(const PushRecoveryArgs& a) {
    const std::string dir = fs::absolute(a.collect).lexically_normal().string();
    const CollectedSweep c = collectSweepPlan(dir);
    if (c.push_recovery.is_null()) throw InputError(dir, "not a push-recovery plan (hydroleg push-recovery ... --plan)");
    const auto points = pushRecoveryFromCells(c.cells);
    PushRecoveryOptions o;
    o.duration_s = c.push_recovery.at("duration_s").get<double>();
    o.horizon_s = c.push_recovery.at("horizon_s").get<double>();
    o.max_Ns = c.push_recovery.at("max_Ns").get<double>();
    o.tolerance = 1.0 / c.push_recovery.at("grid").get<int>();  // the grid's step, of the maximum
    Scenario named;
    named.name = c.push_recovery.at("scenario").get<std::string>();
    named.file = c.push_recovery.at("scenario_file").get<std::string>();
    nlohmann::json j = pushRecoveryJson(named, o, points);
    j["grid"] = c.push_recovery.at("grid");
    const std::string file = (fs::path(dir) / "push_recovery.json").string();
    writeFileAtomic(file, j.dump(2) + "\n");
    std::cout << pushRecoveryTable(points, o) << "  wrote " << file << "\n";
    if (!a.no_plot && !points.empty()) std::cout << "  wrote " << plotPushRecovery(dir, j) << "\n";
    if (c.missing.empty()) return 0;
    std::cerr << "hydroleg: " << c.missing.size() << " of " << c.cells.size() << " probes have no result; the points "
              << "above count only the others\n" << rerunAdvice(dir, c.missing);
    return 1;
}

int pushRecoveryCommand(const PushRecoveryArgs& a) {
    if (!a.collect.empty()) {
        if (!a.scenario_path.empty() || !a.plan.empty()) throw InputError("--collect DIR takes no scenario or --plan");
        return collectCommand(a);
    }
    if (a.scenario_path.empty()) throw InputError("push-recovery: give a scenario (or --collect DIR)");
    if (!a.plan.empty()) return planCommand(a);
    const Scenario sc = loadScenario(a.scenario_path);
    const ModelFile model = loadModelFile(sc.model_file);
    const std::string out = a.out.empty() ? (fs::path("renders") / ("push_recovery_" + sc.name)).string() : a.out;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) throw InputError(out, "cannot create output directory (" + ec.message() + ")");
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
    cmd->add_option("scenario", a->scenario_path, "a scenario with support: ground");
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
    cmd->add_option("--horizon", a->opts.horizon_s, "how long each probe runs after its push [s] (default: to the scenario's end)")
        ->check(finiteNumber(0.1, 600));
    cmd->add_option("--threads", a->opts.threads, "parallel probes")->check(CLI::Range(1, 64))->capture_default_str();
    cmd->add_option("--out", a->out, "folder for push_recovery.json and the figure (default renders/push_recovery_<name>/)");
    cmd->add_flag("--no-plot", a->no_plot, "skip the polar figure (no gnuplot needed)");
    cmd->add_option("--plan", a->plan, "write the probes of an impulse grid as jobs for GNU parallel or Slurm; run nothing");
    cmd->add_option("--grid", a->grid, "with --plan: impulses per heading and time, evenly up to --max")
        ->check(CLI::Range(1, 10000))->capture_default_str();
    cmd->add_option("--collect", a->collect, "read a --plan folder's finished probes into the table, JSON and figure");
    return {cmd, [a] { return pushRecoveryCommand(*a); }};
}

}  // namespace hydroleg::cli
