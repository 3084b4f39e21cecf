// hydroleg sweep SCENARIO... [--set KEY=...]: every scenario at every combination of key values,
// in process (sweep.json and a table), as a plan for GNU parallel / Slurm (--plan DIR), or the
// plan's finished runs collected (--collect DIR).
#include "commands.h"
#include "hydroleg/io/file_write.h"

#include "hydroleg/analysis/monte_carlo.h"
#include "hydroleg/analysis/sweep.h"
#include "hydroleg/analysis/sweep_plan.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/output_lock.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/util/interrupt.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace hydroleg::cli {
namespace {

struct SweepArgs {
    std::vector<std::string> paths, sets;
    std::vector<double> peak_to_peak{0.08, 0.12}, frequencies{0.3, 0.5, 0.7};
    bool peak_to_peak_given = false, frequencies_given = false;
    SweepRunOptions opts;
    std::string out, plan, collect;
    double duration = 0;
    bool json = false, keep_runs = false;
    // Monte Carlo (analysis/monte_carlo.h)
    std::size_t samples = 0;
    std::uint64_t seed = 0;
    std::vector<std::string> vary;
};

/// The Monte Carlo block of sweep.json and plan.json: what drew the samples.
nlohmann::json monteCarloBlock(std::size_t samples, std::uint64_t seed, const std::vector<std::string>& vary) {
    return {{"samples", samples}, {"seed", seed}, {"vary", vary}};
}

/// sweep.json: the cells, and for a Monte Carlo sweep its block with the per-scenario statistics.
nlohmann::json sweepFile(const std::vector<SweepCell>& cells, const nlohmann::json& mc, std::string& table) {
    nlohmann::json j = sweepJson(cells);
    table = sweepTable(cells);
    if (mc.is_null()) return j;
    std::vector<VariedKey> vary;
    for (const auto& v : mc.at("vary")) vary.push_back(parseVary(v.get<std::string>()));
    nlohmann::json block = mc;
    block["scenarios"] = monteCarloSummary(cells, vary);
    table = monteCarloTable(block["scenarios"]);
    j["monte_carlo"] = block;
    return j;
}

void writeJson(const std::string& file, const nlohmann::json& j) {
    writeFileAtomic(file, j.dump(2) + "\n");
}

int collectCommand(const SweepArgs& a) {
    const std::string dir = fs::absolute(a.collect).lexically_normal().string();
    const CollectedSweep c = collectSweepPlan(dir);
    const std::string file = (fs::path(dir) / "sweep.json").string();
    std::string table;
    const nlohmann::json j = sweepFile(c.cells, c.monte_carlo, table);
    writeJson(file, j);
    if (a.json)
        std::cout << j.dump(2) << "\n";
    else
        std::cout << table << "  wrote " << file << "\n";
    if (c.missing.empty()) return 0;
    std::cerr << "hydroleg: " << c.missing.size() << " of " << c.cells.size() << " cells have no result:\n";
    for (std::size_t k = 0; k < c.missing.size(); ++k)
        std::cerr << "  cell " << c.missing[k] << ": " << c.why[k] << "\n";
    std::cerr << rerunAdvice(dir, c.missing);
    return 1;
}

int sweepCommand(SweepArgs a) {
    if (!a.collect.empty()) {
        if (!a.paths.empty() || !a.plan.empty() || !a.sets.empty() || a.samples || !a.vary.empty())
            throw InputError("--collect DIR takes no scenarios, --set or --plan: the plan holds them");
        return collectCommand(a);
    }
    if (a.paths.empty()) throw InputError("sweep: give scenario files (or --collect DIR)");
    if (a.duration > 0) a.opts.duration_s = a.duration;

    // Each file itself is sound, before anything is written.
    std::vector<Scenario> scenarios;
    for (const auto& p : a.paths) scenarios.push_back(loadScenario(p));
    // The axes: --peak-to-peak / --frequencies (the default grid when nothing else is swept),
    // then every --set in the order given.
    std::vector<SweepAxis> axes;
    // Monte Carlo: the samples' draws, made once here so the plan and the in-process sweep agree
    if (!a.vary.empty() && a.samples == 0) throw InputError("--vary needs --samples N");
    std::vector<VariedKey> vary;
    for (const std::string& v : a.vary) vary.push_back(parseVary(v));
    std::vector<SweepSample> samples;
    for (std::size_t k = 0; k < a.samples; ++k) {
        SweepSample s;
        s.set = drawSample(vary, a.seed, k, s.seed);
        samples.push_back(std::move(s));
    }
    const nlohmann::json mc = a.samples ? monteCarloBlock(a.samples, a.seed, a.vary) : nlohmann::json(nullptr);
    const bool pelvis_grid = a.peak_to_peak_given || a.frequencies_given || (a.sets.empty() && a.samples == 0);
    if (pelvis_grid) {
        for (const Scenario& sc : scenarios) checkSweepable(sc);
        const bool defaults = a.sets.empty() && a.samples == 0;
        if (a.peak_to_peak_given || defaults) axes.push_back(numberAxis("motion.peak_to_peak_m", a.peak_to_peak));
        if (a.frequencies_given || defaults) axes.push_back(numberAxis("motion.frequency_hz", a.frequencies));
    }
    for (const auto& s : a.sets) axes.push_back(parseSweepAxis(s));

    if (!a.plan.empty()) {
        const std::string dir = fs::absolute(a.plan).lexically_normal().string();
        prepareSweepPlanDir(dir);
        const auto cells = planSweepCells(a.paths, axes, (fs::path(dir) / "cells").string(), samples);
        SweepPlanOptions po;
        po.hydroleg = fs::canonical("/proc/self/exe").string();
        po.duration_s = a.opts.duration_s;
        po.monte_carlo = mc;
        writeSweepPlan(dir, cells, po);
        std::cout << "planned " << cells.size() << " cells in " << dir << "\n"
                  << "  run them with GNU parallel:  parallel --jobs $(nproc) < " << dir << "/jobs.txt\n"
                  << "  or on Slurm:                 sbatch " << dir << "/slurm.sbatch\n"
                  << "  then:                        hydroleg sweep --collect " << dir << "\n";
        return 0;
    }

    std::string out = a.out;
    if (out.empty()) out = (fs::path("renders") / ("sweep_" + scenarios.front().name)).string();
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out))
        throw InputError(out, "cannot create output directory (" + ec.message() + ")");
    const OutputLock lock(out);  // one sweep (or run) per folder
    const std::string file = (fs::path(out) / "sweep.json").string();
    fs::remove_all(fs::path(out) / "cells", ec);
    fs::remove_all(fs::path(out) / "runs", ec);  // an earlier sweep's kept runs never pass for this one's
    if (a.keep_runs) a.opts.keep_runs_dir = out;
    const auto plan = planSweepCells(a.paths, axes, (fs::path(out) / "cells").string(), samples);
    installInterruptHandlers();
    const auto cells = runSweep(plan, a.opts);
    std::string table;
    const nlohmann::json j = sweepFile(cells, mc, table);
    writeFileAtomic(file, j.dump(2) + "\n");  // only now, whole: an earlier sweep.json stays until then
    std::size_t failed = 0;
    bool bad_input = false;
    for (const SweepCell& c : cells) failed += !c.error.empty(), bad_input = bad_input || c.bad_input;
    if (const int sig = interruptSignal()) {  // the finished cells are kept, the rest marked not run
        std::cout << table << "  wrote " << file << "\n";
        std::cerr << "hydroleg: sweep interrupted by signal " << sig << "; finished cells kept in " << file << "\n";
        return 128 + sig;
    }
    if (a.json)
        std::cout << j.dump(2) << "\n";
    else
        std::cout << table << "  wrote " << file << " (each cell's scenario in " << out << "/cells/)\n";
    if (failed == 0) return 0;
    std::cerr << "hydroleg: " << failed << " of " << cells.size() << " cells failed; the others are kept in " << file
              << ":\n";
    for (const SweepCell& c : cells)
        if (!c.error.empty()) std::cerr << "  cell " << c.index << ": " << c.error << "\n";
    return bad_input ? 2 : 1;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
    auto a = std::make_shared<SweepArgs>();
    auto* sweep = app.add_subcommand(
        "sweep", "Every scenario at every combination of scenario key values: in process, as a plan for GNU "
                 "parallel or Slurm (--plan), or a plan's runs collected (--collect)");
    sweep->add_option("scenarios", a->paths, "scenario YAMLs (each becomes a column)");
    sweep->add_option("--set", a->sets,
                      "KEY=V1,V2,... or KEY=START:STOP:N: sweep any scenario key by its dotted path "
                      "(e.g. ground.stiffness_N_per_m=5e4:2e5:4); repeat for a cartesian product");
    auto* pp = sweep->add_option("--peak-to-peak", a->peak_to_peak, "amplitudes, peak to peak [m] (motion.peak_to_peak_m)")
                   ->check(positiveNumber())->capture_default_str();
    auto* fr = sweep->add_option("--frequencies", a->frequencies, "frequencies [Hz] (motion.frequency_hz)")
                   ->check(positiveNumber())->capture_default_str();
    sweep->add_option("--duration", a->duration, "simulated seconds per run (default: the scenario's)")
        ->check(positiveNumber());
    sweep->add_option("--threads", a->opts.threads, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
    sweep->add_option("--out", a->out, "folder for sweep.json and cells/ (default renders/sweep_<first scenario>/)");
    sweep->add_option("--plan", a->plan, "write the cells, jobs.txt and slurm.sbatch into this folder; run nothing");
    sweep->add_option("--collect", a->collect, "merge a plan's finished runs into its sweep.json (exit 1 while any is missing)");
    sweep->add_flag("--json", a->json, "print JSON instead of the table");
    sweep->add_flag("--keep-runs", a->keep_runs,
                    "keep each cell's run (trajectory.csv, summary.json, replay record) in OUT/runs/NNNN, "
                    "for `hydroleg view OUT`");
    sweep->add_option("--samples", a->samples, "Monte Carlo: run every scenario (and grid point) this many times, "
                                               "the --vary keys drawn afresh each time (docs/robustness.md)")
        ->check(CLI::Range(1, 1000000));
    sweep->add_option("--seed", a->seed, "Monte Carlo: the seed every sample's stream derives from")->capture_default_str();
    sweep->add_option("--vary", a->vary,
                      "KEY=normal:MEAN:SD, KEY=uniform:LO:HI or KEY=lognormal:MU:SIGMA: a key drawn per sample "
                      "(e.g. plant.mass_scale=normal:1:0.05); repeat for more");
    return {sweep, [a, pp, fr] {
                a->peak_to_peak_given = pp->count() > 0;
                a->frequencies_given = fr->count() > 0;
                return sweepCommand(*a);
            }};
}

}  // namespace hydroleg::cli
