// hydroleg sweep SCENARIO...: the amplitude × frequency table of up-down / side-to-side trials.
#include "commands.h"

#include "hydroleg/analysis/sweep.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/util/interrupt.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace hydroleg::cli {
namespace {

struct SweepArgs {
    std::vector<std::string> paths;
    SweepOptions opts;
    std::string out;
    double duration = 0;
    bool json = false;
};

int sweepCommand(SweepArgs a) {
    if (a.duration > 0) a.opts.duration_s = a.duration;
    std::vector<Scenario> scenarios;
    for (const auto& p : a.paths) {
        scenarios.push_back(loadScenario(p));
        checkSweepable(scenarios.back());  // before anything is written
    }
    std::string out = a.out;
    if (out.empty()) out = (fs::path("renders") / ("sweep_" + scenarios.front().name)).string();
    std::error_code ec;
    fs::create_directories(out, ec);
    const std::string file = (fs::path(out) / "sweep.json").string();
    std::ofstream probe(file);
    if (!probe) throw InputError(file + ": cannot write");
    installInterruptHandlers();
    const auto cells = runSweep(scenarios, a.opts);
    const nlohmann::json j = sweepJson(cells);
    probe << j.dump(2) << "\n";
    if (const int sig = interruptSignal()) {  // the finished cells are kept, the rest marked not run
        std::cout << sweepTable(cells) << "  wrote " << file << "\n";
        std::cerr << "hydroleg: sweep interrupted by signal " << sig << "; finished cells kept in " << file << "\n";
        return 128 + sig;
    }
    if (a.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cout << sweepTable(cells) << "  wrote " << file << "\n";
    return 0;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
    auto a = std::make_shared<SweepArgs>();
    auto* sweep = app.add_subcommand("sweep", "Amplitude × frequency table of up-down / side-to-side scenarios");
    sweep->add_option("scenarios", a->paths, "scenario YAMLs (each becomes a column)")->required();
    sweep->add_option("--peak-to-peak", a->opts.peak_to_peak_m, "amplitudes, peak to peak [m]")
        ->check(positiveNumber())->capture_default_str();
    sweep->add_option("--frequencies", a->opts.frequency_hz, "frequencies [Hz]")
        ->check(positiveNumber())->capture_default_str();
    sweep->add_option("--duration", a->duration, "simulated seconds per run (default: the scenario's)")
        ->check(positiveNumber());
    sweep->add_option("--threads", a->opts.threads, "parallel runs")->check(CLI::Range(1, 64))->capture_default_str();
    sweep->add_option("--out", a->out, "folder for sweep.json (default renders/sweep_<first scenario>/)");
    sweep->add_flag("--json", a->json, "print JSON instead of the table");
    return {sweep, [a] { return sweepCommand(*a); }};
}

}  // namespace hydroleg::cli
