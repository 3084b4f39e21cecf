#include "hydroleg/tune.h"

#include "hydroleg/joint_report.h"
#include "hydroleg/simulation.h"
#include "hydroleg/yaml_check.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace hydroleg {

namespace {

struct Trial {
    std::map<std::string, GainRow> rows;  ///< group → row under test
    RunSummary summary;
    bool ok = false;
};

GainRow scaled(const GainRow& lqr, double s1, double s2, double s3) {
    return {lqr.k1 * s1, lqr.k2 * s2, lqr.k3 * s3, 0.0};
}

void runTrials(const Scenario& sc, const RobotModel& model, GainMode mode, double duration,
               int threads, std::vector<Trial>& trials, bool progress) {
    std::atomic<std::size_t> next{0}, done{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < trials.size(); i = next++) {
            RobotModel m = model;
            for (const auto& [g, row] : trials[i].rows) m.groups[g].gains.row(mode) = row;
            RunOptions opts;
            opts.progress = false;
            opts.duration_override = duration;
            try {
                trials[i].summary = runScenario(sc, m, opts);
                trials[i].ok = !trials[i].summary.fell;
            } catch (const SimulationDiverged&) {
                trials[i].ok = false;
            }
            const std::size_t d = ++done;
            if (progress && (isatty(STDERR_FILENO) || d % 10 == 0 || d == trials.size()))
                std::fprintf(stderr, isatty(STDERR_FILENO) ? "\r  tune: %zu / %zu runs"
                                                           : "  tune: %zu / %zu runs\n",
                             d, trials.size());
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (progress && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
}

/// Worst max and mean |error| over the group's joints (both legs).
std::pair<double, double> groupError(const RunSummary& s, const std::string& group) {
    double worst_max = 0, worst_mean = 0;
    for (int i = 0; i < kNumJoints; ++i) {
        if (jointGroup(jointNames()[i]) != group) continue;
        worst_max = std::max(worst_max, s.joints[i].max_abs_error);
        worst_mean = std::max(worst_mean, s.joints[i].meanAbsError());
    }
    return {worst_max, worst_mean};
}

/// A valve command whose tick-to-tick second difference is a sizeable share of its first is
/// ringing near the sampling rate: the paper's "vibration", to be cured by k2, not kept.
constexpr double kMaxValveRoughness = 0.25;

/// Every accepted row must survive its k1 raised by this factor (a gain margin).
constexpr double kGainMargin = 1.3;

bool groupSmooth(const RunSummary& s, const std::string& group) {
    for (int i = 0; i < kNumJoints; ++i)
        if (jointGroup(jointNames()[i]) == group &&
            s.joints[i].valveRoughness() > kMaxValveRoughness)
            return false;
    return true;
}

}  // namespace

TuneResult tuneGains(const Scenario& sc, const RobotModel& model, const TuneOptions& opts) {
    TuneResult result;
    result.mode = sc.controller.fixed_mode;
    std::vector<std::string> groups;
    std::map<std::string, JointModel> own;  // each group's linear model, from its left joint
    const auto calibration = calibrateJoints(model);
    for (const auto& [name, cfg] : model.groups) {
        const LqrResult lqr = designLqr(model, cfg.paper_model);
        result.groups[name].lqr = {lqr.K(0, 0), lqr.K(0, 1), lqr.K(0, 2), 0.0};
        groups.push_back(name);
        for (const auto& c : calibration)
            if (c.name == "l_" + name)
                own[name] = ownJointModel(c, model.joint_damping, model.actuator(c.name));
    }
    auto damped = [&](const std::string& g, const GainRow& row) {
        return minDampingRatio(closedLoopPoles(own.at(g), row)) >= opts.min_damping_ratio;
    };

    // Pass 1: the grid, all groups scaled alike in each run.
    std::vector<Trial> grid;
    std::vector<std::array<double, 3>> points;
    for (double s1 : opts.k1_scales)
        for (double s2 : opts.k2_scales)
            for (double s3 : opts.k3_scales) {
                Trial t, raised;
                for (const auto& g : groups) {
                    t.rows[g] = scaled(result.groups[g].lqr, s1, s2, s3);
                    raised.rows[g] = scaled(result.groups[g].lqr, s1 * kGainMargin, s2, s3);
                }
                grid.push_back(t);
                grid.push_back(raised);
                points.push_back({s1, s2, s3});
            }
    runTrials(sc, model, result.mode, opts.duration_s, opts.threads, grid, opts.progress);
    result.runs += static_cast<int>(grid.size());

    // Each group's usable grid points, best first.
    // A point counts for a group if its nominal run stands and is smooth, and the run with every
    // k1 raised by kGainMargin keeps that group smooth and within twice its nominal error.
    std::map<std::string, std::vector<std::pair<double, std::size_t>>> ranked;
    for (std::size_t p = 0; p < points.size(); ++p) {
        const Trial& nominal = grid[2 * p];
        const Trial& raised = grid[2 * p + 1];
        if (!nominal.ok) continue;
        for (const auto& g : groups) {
            if (!damped(g, nominal.rows.at(g))) continue;
            if (!groupSmooth(nominal.summary, g) || !groupSmooth(raised.summary, g)) continue;
            const auto [mx, mean] = groupError(nominal.summary, g);
            if (groupError(raised.summary, g).first > 2 * mx) continue;
            ranked[g].push_back({mx + 1e-3 * mean, 2 * p});  // max error first, mean breaks ties
        }
    }
    for (auto& [g, list] : ranked) std::sort(list.begin(), list.end());
    auto choose = [&](const std::string& g) {
        if (ranked[g].empty())
            throw std::runtime_error("tune: no grid point keeps group " + g +
                                     " smooth and standing; widen the grid");
        const std::size_t i = ranked[g].front().second;
        auto& r = result.groups[g];
        r.chosen = grid[i].rows[g];
        r.k1_scale = points[i / 2][0];
        r.k2_scale = points[i / 2][1];
        r.k3_scale = points[i / 2][2];
    };
    for (const auto& g : groups) choose(g);

    // Pass 2: coordinate refinement. The groups couple through the dynamics, so each group's
    // best few candidates are re-run with the other groups at their current choices.
    constexpr std::size_t kCandidates = 6;
    for (const auto& g : groups) {
        std::vector<Trial> trials;
        std::vector<std::size_t> cands;
        for (std::size_t c = 0; c < std::min(kCandidates, ranked[g].size()); ++c) {
            Trial nominal, raised;
            for (const auto& h : groups) nominal.rows[h] = result.groups[h].chosen;
            nominal.rows[g] = grid[ranked[g][c].second].rows[g];
            raised.rows = nominal.rows;
            for (auto& [h, row] : raised.rows) row.k1 *= kGainMargin;
            trials.push_back(nominal);
            trials.push_back(raised);
            cands.push_back(ranked[g][c].second);
        }
        runTrials(sc, model, result.mode, opts.duration_s, opts.threads, trials, false);
        result.runs += static_cast<int>(trials.size());
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < cands.size(); ++c) {
            const Trial& nominal = trials[2 * c];
            const Trial& raised = trials[2 * c + 1];
            if (!nominal.ok || !groupSmooth(nominal.summary, g) || !groupSmooth(raised.summary, g))
                continue;
            const auto [mx, mean] = groupError(nominal.summary, g);
            if (groupError(raised.summary, g).first > 2 * mx) continue;
            if (mx + 1e-3 * mean < best) {
                best = mx + 1e-3 * mean;
                auto& r = result.groups[g];
                r.chosen = nominal.rows.at(g);
                r.k1_scale = points[cands[c] / 2][0];
                r.k2_scale = points[cands[c] / 2][1];
                r.k3_scale = points[cands[c] / 2][2];
            }
        }
    }

    // Pass 3: the combination, then k4 from its steady-state error.
    std::vector<Trial> check(1);
    for (const auto& g : groups) check[0].rows[g] = result.groups[g].chosen;
    runTrials(sc, model, result.mode, opts.duration_s, 1, check, false);
    if (!check[0].ok) throw std::runtime_error("tune: the combined gains fell; refine the grid");
    std::vector<Trial> with_k4(1);
    with_k4[0].rows = check[0].rows;
    for (const auto& g : groups) {
        double num = 0, den = 0;
        for (int i = 0; i < kNumJoints; ++i) {
            if (jointGroup(jointNames()[i]) != g) continue;
            num += check[0].summary.joints[i].sum_error_des;
            den += check[0].summary.joints[i].sum_des_sq;
        }
        // e ≈ e0 − Δk4·θd/k1 → least-squares Δk4 = k1·Σeθd/Σθd².
        if (den > 0) with_k4[0].rows[g].k4 = with_k4[0].rows[g].k1 * num / den;
    }
    runTrials(sc, model, result.mode, opts.duration_s, 1, with_k4, false);
    result.runs += 2;
    for (const auto& g : groups) {
        auto& r = result.groups[g];
        const auto before = groupError(check[0].summary, g);
        if (with_k4[0].ok) {
            const auto after = groupError(with_k4[0].summary, g);
            if (after.first + 1e-3 * after.second < before.first + 1e-3 * before.second) {
                r.chosen = with_k4[0].rows[g];
                r.worst_max_error = after.first;
                r.worst_mean_error = after.second;
                continue;
            }
        }
        r.worst_max_error = before.first;
        r.worst_mean_error = before.second;
    }
    for (const auto& g : groups)
        result.groups[g].damping_ratio = minDampingRatio(closedLoopPoles(own.at(g), result.groups[g].chosen));
    return result;
}

void writeGainRows(const std::string& model_file, GainMode mode,
                   const std::map<std::string, GainRow>& rows, const std::string& source) {
    std::ifstream in(model_file);
    if (!in) throw InputError(model_file + ": cannot read");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    const std::string key = gainModeName(mode);
    const std::regex group_re("^  ([a-z_]+):\\s*$");
    const std::regex row_re("^(\\s+)" + key + ":(\\s*)\\[.*\\](.*)$");
    const std::regex source_re("^(\\s+)" + key + ":\\s*\".*\"\\s*$");
    bool in_groups = false;
    std::string group;
    std::size_t replaced = 0;
    for (auto& l : lines) {
        if (!l.empty() && l[0] != ' ' && l[0] != '#') in_groups = l.rfind("joint_groups:", 0) == 0;
        if (!in_groups) continue;
        std::smatch m;
        if (std::regex_match(l, m, group_re)) group = m[1];
        if (!rows.count(group)) continue;
        const GainRow& r = rows.at(group);
        if (std::regex_match(l, m, row_re)) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "%s%s:%s[%.6g, %.6g, %.6g, %.6g]%s", m[1].str().c_str(),
                          key.c_str(), m[2].str().c_str(), r.k1, r.k2, r.k3, r.k4,
                          m[3].str().c_str());
            l = buf;
            ++replaced;
        } else if (std::regex_match(l, m, source_re)) {
            l = m[1].str() + key + ": \"" + source + "\"";
        }
    }
    if (replaced != rows.size())
        throw std::runtime_error(model_file + ": found " + std::to_string(replaced) + " of " +
                                 std::to_string(rows.size()) + " '" + key + "' rows to rewrite");
    std::ofstream out(model_file);
    for (const auto& l : lines) out << l << "\n";
}

}  // namespace hydroleg
