#include "hydroleg/analysis/sweep_plan.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/read_file.h"

#include "hydroleg/io/yaml_check.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace hydroleg {

namespace {

/// Single-quoted for the shell.
std::string shellQuoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}


std::string relativeToDir(const std::string& dir, const std::string& file) {
    return fs::relative(fs::absolute(file), dir).string();
}

std::string lastLine(const fs::path& p) {
    std::ifstream in(p);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

}  // namespace

std::string sweepJobCommand(const std::string& dir, const SweepPlanCell& cell, const SweepPlanOptions& opts) {
    const std::string out = sweepRunFolder(cell);
    std::string cmd = "cd " + shellQuoted(dir) + " && " + shellQuoted(opts.hydroleg) + " run " +
                      shellQuoted(relativeToDir(dir, cell.file)) + " --no-render --quiet --out " + out;
    if (opts.duration_s) {
        char d[40];
        std::snprintf(d, sizeof d, " --duration %.17g", *opts.duration_s);
        cmd += d;
    }
    return cmd + " > " + out + ".log 2>&1";
}

void prepareSweepPlanDir(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) throw InputError(dir, "cannot create the plan folder");
    const bool earlier_plan = fs::exists(fs::path(dir) / "plan.json");
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        const bool ours = n == "cells" || n == "runs" || n == "slurm" || n == "plan.json" || n == "jobs.txt" ||
                          n == "slurm.sbatch" || n == "sweep.json" || n == "push_recovery.json" ||
                          n == "fig_push_recovery.png" || n == "plots";
        if (!ours || !earlier_plan)
            throw InputError(dir, "not empty and not an earlier plan (holds " + n + "); plan into a new folder");
    }
    for (const char* sub : {"cells", "runs", "slurm"}) fs::remove_all(fs::path(dir) / sub);
    for (const char* f : {"sweep.json", "push_recovery.json", "fig_push_recovery.png"}) fs::remove(fs::path(dir) / f, ec);
}

void writeSweepPlan(const std::string& dir, const std::vector<SweepPlanCell>& cells, const SweepPlanOptions& opts) {
    const fs::path d(dir);
    fs::create_directories(d / "runs");
    fs::create_directories(d / "slurm");
    std::ostringstream jobs;
    nlohmann::json list = nlohmann::json::array();
    for (const SweepPlanCell& c : cells) {
        jobs << sweepJobCommand(dir, c, opts) << "\n";
        nlohmann::json set = nlohmann::json::array();
        for (const auto& [k, v] : c.set) set.push_back({k, v});
        list.push_back({{"index", c.index}, {"source", c.source}, {"set", set},
                        {"file", relativeToDir(dir, c.file)}, {"out", sweepRunFolder(c)}});
        if (c.sample) list.back()["sample"] = *c.sample, list.back()["seed"] = *c.seed;
    }
    writeFileAtomic((d / "jobs.txt").string(), jobs.str());
    writeFileAtomic((d / "plan.json").string(), nlohmann::json({{"hydroleg", opts.hydroleg},
                                                      {"duration_s", opts.duration_s ? nlohmann::json(*opts.duration_s)
                                                                                     : nlohmann::json(nullptr)},
                                                      {"monte_carlo", opts.monte_carlo},
                                                      {"push_recovery", opts.push_recovery},
                                                      {"cells", list}})
                                          .dump(2) + "\n");
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# hydroleg sweep plan: " << cells.size() << " cells, one array task each; task i runs line i + 1 of\n"
      << "# jobs.txt. Submit with `sbatch " << (d / "slurm.sbatch").string() << "` (add --partition, --time,\n"
      << "# --account as your cluster asks), then `hydroleg sweep --collect " << dir << "`.\n"
      << "#SBATCH --job-name=hydroleg-sweep\n"
      << "#SBATCH --array=0-" << (cells.empty() ? 0 : cells.size() - 1) << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --output=" << (d / "slurm" / "%A_%a.out").string() << "\n"
      << "set -eu\n"
      << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shellQuoted((d / "jobs.txt").string()) << ")\n"
      << "exec bash -c \"$line\"\n";
    writeFileAtomic((d / "slurm.sbatch").string(), s.str());
}

CollectedSweep collectSweepPlan(const std::string& dir) {
    const fs::path d(dir), plan_file = d / "plan.json";
    if (!fs::is_regular_file(plan_file))
        throw InputError(dir, "no plan.json (make one with hydroleg sweep ... --plan " + dir + ")");
    nlohmann::json plan;
    try {
        plan = nlohmann::json::parse(readWholeFile(plan_file));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(plan_file.string(), e.what());
    }
    CollectedSweep out;
    if (plan.contains("monte_carlo")) out.monte_carlo = plan.at("monte_carlo");
    if (plan.contains("push_recovery")) out.push_recovery = plan.at("push_recovery");
    for (const nlohmann::json& pc : plan.at("cells")) {
        SweepPlanCell cell;
        cell.index = pc.at("index").get<std::size_t>();
        cell.source = pc.at("source").get<std::string>();
        for (const nlohmann::json& kv : pc.at("set")) cell.set.emplace_back(kv[0].get<std::string>(), kv[1].get<std::string>());
        cell.file = (d / pc.at("file").get<std::string>()).string();
        if (pc.contains("sample")) cell.sample = pc.at("sample").get<std::size_t>(), cell.seed = pc.at("seed").get<std::uint64_t>();
        cell.scenario = loadScenario(cell.file);
        const fs::path run = d / pc.at("out").get<std::string>();
        const fs::path summary = run / "summary.json";
        std::string why;
        if (fs::is_regular_file(summary)) {
            try {
                const nlohmann::json j = nlohmann::json::parse(readWholeFile(summary));
                SweepCell c = sweepCellFromSummary(cell, j);
                if (!c.not_run) {
                    out.cells.push_back(std::move(c));
                    continue;
                }
                why = "interrupted at t = " + std::to_string(j.value("duration_s", 0.0)) + " s";
            } catch (const nlohmann::json::exception& e) {
                why = "unreadable summary.json (" + std::string(e.what()) + ")";
            } catch (const InputError&) {
                why = "unreadable summary.json (cannot open)";
            }
        } else {
            const std::string last = fs::exists(run.string() + ".log") ? lastLine(run.string() + ".log") : "";
            why = last.empty() ? "not run yet" : "failed: " + last;
        }
        out.cells.push_back(notRunCell(cell));
        out.missing.push_back(cell.index);
        out.why.push_back(why);
    }
    return out;
}

std::string rerunAdvice(const std::string& dir, const std::vector<std::size_t>& missing) {
    std::string lines, array;
    for (std::size_t i : missing) {
        lines += std::to_string(i + 1) + "p;";
        array += (array.empty() ? "" : ",") + std::to_string(i);
    }
    return "  rerun only those with GNU parallel:  sed -n " + shellQuoted(lines) + " " + shellQuoted((fs::path(dir) / "jobs.txt").string()) +
           " | parallel\n  or on Slurm:                        sbatch --array=" + array + " " +
           shellQuoted((fs::path(dir) / "slurm.sbatch").string()) + "\n";
}

std::string sweepRunFolder(const SweepPlanCell& cell) {
    const std::string stem = fs::path(cell.file).stem().string();
    return "runs/" + stem.substr(0, stem.find('_'));
}

}  // namespace hydroleg
