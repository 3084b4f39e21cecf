#include "hydroleg/analysis/tune.h"
#include "hydroleg/io/file_write.h"

#include "hydroleg/analysis/joint_report.h"
#include "hydroleg/util/parallel.h"
#include "hydroleg/analysis/servo_analysis.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/interrupt.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <limits>
#include <regex>
#include <sstream>

#include <unistd.h>

namespace hydroleg {

namespace {

/// One gain combination under test, run on every tuning scenario.
struct Trial {
    std::map<std::string, GainRow> rows;  ///< group → row under test
    std::vector<RunSummary> runs;         ///< one per scenario
    bool ok = false;                      ///< stood (and did not diverge) in every scenario
};

GainRow scaled(const GainRow& base, double s1, double s2, double s3) {
    return {base.k1 * s1, base.k2 * s2, base.k3 * s3, base.k4 * s1};
}

/// Runs every trial on every scenario. Returns false if a signal stopped it (SIGINT/SIGTERM):
/// the runs not started are skipped and the trials are not a result.
bool runTrials(const std::vector<Scenario>& scenarios, const ModelFile& model, GainMode mode,
               double duration, int threads, std::vector<Trial>& trials, bool progress) {
    const std::size_t per = scenarios.size(), jobs = trials.size() * per;
    for (auto& t : trials) {
        t.runs.assign(per, RunSummary{});
        t.ok = true;
    }
    std::vector<char> stood(jobs, 0);
    auto run = [&](std::size_t job) {
        if (interruptSignal()) return;  // stopped: the runs not started are not run
        Trial& t = trials[job / per];
        const Scenario& sc = scenarios[job % per];
        ModelFile m = model;
        for (const auto& [g, row] : t.rows) m.control.groups[g].table.row(mode) = row;
        RunOptions opts;
        opts.progress = false;
        if (duration > 0) opts.duration_override = duration;
        t.runs[job % per] = runScenario(sc, m, opts);
        stood[job] = !t.runs[job % per].fell && !t.runs[job % per].diverged;
    };
    auto report = [&](std::size_t d) {
        if (progress && (isatty(STDERR_FILENO) || d % 20 == 0 || d == jobs))
            std::fprintf(stderr, isatty(STDERR_FILENO) ? "\r  tune: %zu / %zu runs"
                                                       : "  tune: %zu / %zu runs\n",
                         d, jobs);
    };
    parallelFor(jobs, threads, run, report);
    if (progress && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    for (std::size_t job = 0; job < jobs; ++job)
        if (!stood[job]) trials[job / per].ok = false;
    return interruptSignal() == 0;
}

/// Worst max and mean |error| over the group's joints (both legs), over every scenario.
std::pair<double, double> groupError(const Trial& t, const std::string& group,
                                     const std::vector<std::string>& only = {}) {
    double worst_max = 0, worst_mean = 0;
    for (const RunSummary& s : t.runs)
        for (int i = 0; i < kNumJoints; ++i) {
            if (!only.empty() && std::find(only.begin(), only.end(), s.scenario) == only.end()) break;
            if (jointGroup(jointNames()[i]) != group) continue;
            worst_max = std::max(worst_max, s.joints[i].max_abs_error);
            worst_mean = std::max(worst_mean, s.joints[i].meanAbsError());
        }
    return {worst_max, worst_mean};
}

/// Every accepted row must survive its k1 raised by this factor (a gain margin).
constexpr double kGainMargin = 1.3;

/// A group is exercised if some scenario moves its desired angle by more than this [rad];
/// a group the scenarios hold still cannot be tuned by them and keeps its row.
constexpr double kExercisedRad = 1e-3;

double desiredSpan(const Trial& t, const std::string& group) {
    double span = 0;
    for (const RunSummary& s : t.runs)
        for (int i = 0; i < kNumJoints; ++i)
            if (jointGroup(jointNames()[i]) == group && s.joints[i].samples > 0)
                span = std::max(span, s.joints[i].des_max - s.joints[i].des_min);
    return span;
}

// A valve command whose tick-to-tick second difference is a sizeable share of its first is
// ringing near the sampling rate: the paper's "vibration", to be cured by k2, not kept
// (JointStats::valveChatters). The group's roughness is its worst chattering joint's (0 if none).
double groupChatter(const Trial& t, const std::string& group, TuneOptions::Vibration v) {
    double worst = 0;
    for (const RunSummary& s : t.runs)
        for (int i = 0; i < kNumJoints; ++i) {
            if (jointGroup(jointNames()[i]) != group) continue;
            const JointStats& j = s.joints[i];
            if (v == TuneOptions::Vibration::Valve && j.valveChatters())
                worst = std::max(worst, j.valveRoughness());
            if (v == TuneOptions::Vibration::Motion && j.motionChatters())
                worst = std::max(worst, j.motionRoughness());
        }
    return worst;
}

/// Smooth: no chatter, or (where the rows the tuner starts from already chatter — a switching
/// trial whose load moves from sole edge to sole edge) no more than those rows.
bool groupSmooth(const Trial& t, const Trial& start, const std::string& group,
                 TuneOptions::Vibration v) {
    const double c = groupChatter(t, group, v);
    return c == 0 || c <= 1.05 * groupChatter(start, group, v);
}

/// The result of a tuning a signal stopped: no row is a finding, so none may be written.
TuneResult interrupted(TuneResult r) {
    r.interrupted = true;
    r.interrupt_signal = interruptSignal();
    return r;
}

double score(const std::pair<double, double>& e) { return e.first + 1e-3 * e.second; }

/// Rank of a candidate: with a target, the paper's "increase k1 until the tracking error is
/// small" — the least k1 that meets the target wins, then the smaller error; without one (or
/// when nothing meets it) the smallest error wins.
double rank(const std::pair<double, double>& e, double k1_scale, const TuneOptions& o) {
    const bool met = o.target_max_rad && o.target_mean_rad && e.first <= *o.target_max_rad &&
                     e.second <= *o.target_mean_rad;
    return met ? -1e6 + 1e3 * k1_scale + score(e) : score(e);
}

}  // namespace

double k4Correction(const std::vector<RunSummary>& runs, const std::string& group, GainMode mode) {
    double ex = 0, xx = 0;
    const int m = static_cast<int>(mode);
    for (const RunSummary& s : runs)
        for (int i = 0; i < kNumJoints; ++i) {
            if (jointGroup(jointNames()[i]) != group) continue;
            ex += s.joints[i].k4_fit_ex[m];
            xx += s.joints[i].k4_fit_xx[m];
        }
    // e ≈ e0 − x·Δk4 with x = w·θd/k1 (JointStats) → least squares Δk4 = Σe·x / Σx².
    return xx > 0 ? ex / xx : 0.0;
}

TuneResult tuneGains(const std::vector<Scenario>& scenarios, const ModelFile& file,
                     const TuneOptions& opts) {
    const RobotModel& model = file.robot;
    if (scenarios.empty()) throw std::invalid_argument("tune: no scenario");
    TuneResult result;
    result.mode = opts.mode.value_or(scenarios.front().controller.schedule.fixed_mode);
    std::vector<std::string> groups;
    std::map<std::string, JointModel> own;  // each group's linear model, from its left joint
    const auto calibration = calibrateJoints(model);
    for (const auto& g : opts.only_groups)
        if (!file.control.groups.count(g)) throw InputError("tune: no joint group '" + g + "' in " + model.file);
    for (const auto& n : opts.k4_from)
        if (std::none_of(scenarios.begin(), scenarios.end(), [&](const Scenario& s) { return s.name == n; }))
            throw InputError("tune: --k4-from " + n + " is none of the tuned scenarios");
    for (const auto& [name, cfg] : file.control.groups) {
        if (!opts.only_groups.empty() &&
            std::find(opts.only_groups.begin(), opts.only_groups.end(), name) == opts.only_groups.end())
            continue;
        const LqrResult lqr = designLqr(file, model.groups.at(name).paper_model);
        result.groups[name].lqr = {lqr.K(0, 0), lqr.K(0, 1), lqr.K(0, 2), 0.0};
        result.groups[name].chosen = cfg.table.row(result.mode);
        result.groups[name].base = opts.around_current ? cfg.table.row(result.mode)
                                                       : result.groups[name].lqr;
        groups.push_back(name);
        for (const auto& c : calibration)
            if (c.name == "l_" + name)
                own[name] = ownJointModel(c, model.joint_damping, model.actuator(c.name));
    }
    const double period = 1.0 / scenarios.front().controller.rate_hz;
    if (opts.min_stance_damping && !model.zmp_pendulum)
        throw InputError(model.file, "--min-stance-damping needs the zmp_pendulum block");
    auto stanceModel = [&](const std::string& g) {
        return stanceJointModel(*model.zmp_pendulum, model.joint_damping, model.actuator("l_" + g));
    };
    auto damped = [&](const std::string& g, const GainRow& row) {
        if (minDampingRatio(closedLoopPoles(own.at(g), row)) < opts.min_damping_ratio) return false;
        return !opts.min_stance_damping ||
               minDampingRatio(sampledClosedLoopPoles(stanceModel(g), row, period)) >=
                   *opts.min_stance_damping * 0.999;
    };
    // The rows the tuner starts from, run once: the smoothness a candidate must keep.
    std::vector<Trial> start(1);
    for (const auto& g : groups) start[0].rows[g] = result.groups[g].chosen;
    if (!runTrials(scenarios, file, result.mode, opts.duration_s, opts.threads, start, false))
        return interrupted(result);
    result.runs += static_cast<int>(scenarios.size());
    // --max-zmp-growth: did a trial widen the measured ZMP swing beyond the starting rows'?
    auto zmpGrew = [&](const Trial& t) {
        if (!opts.max_zmp_swing_growth) return false;
        for (std::size_t k = 0; k < t.runs.size(); ++k) {
            const RunSummary &c = t.runs[k], &s0 = start[0].runs[k];
            if (c.zmp_seen && s0.zmp_seen &&
                c.zmp_y_max - c.zmp_y_min > (1 + *opts.max_zmp_swing_growth) * (s0.zmp_y_max - s0.zmp_y_min))
                return true;
        }
        return false;
    };
    // Why a point is rejected for a group (nullptr: admissible).
    auto rejection = [&](const Trial& nominal, const Trial& raised, const std::string& g) -> const char* {
        if (!nominal.ok) return "fell";
        if (zmpGrew(nominal)) return "ZMP swing grew";
        if (!damped(g, nominal.rows.at(g))) return "under-damped (own or stance model)";
        if (!groupSmooth(nominal, start[0], g, opts.vibration)) return "chatter";
        if (!groupSmooth(raised, start[0], g, opts.vibration)) return "chatter with k1 raised 30%";
        if (groupError(raised, g).first > 2 * groupError(nominal, g).first)
            return "error doubled with k1 raised 30%";
        return nullptr;
    };
    auto admissible = [&](const Trial& nominal, const Trial& raised, const std::string& g) {
        return rejection(nominal, raised, g) == nullptr;
    };

    // Pass 1: the grid, all groups scaled alike in each run, each point with its gain-margin twin.
    std::vector<Trial> grid;
    std::vector<std::array<double, 3>> points;
    for (double s1 : opts.k1_scales)
        for (double s2 : opts.k2_scales)
            for (double s3 : opts.k3_scales) {
                Trial t, raised;
                for (const auto& g : groups) {
                    t.rows[g] = scaled(result.groups[g].base, s1, s2, s3);
                    raised.rows[g] = scaled(result.groups[g].base, s1 * kGainMargin, s2, s3);
                    if (opts.min_stance_damping) {  // k2 against vibration: s2 × the least that damps the stance
                        const GainRow r = scaled(result.groups[g].base, s1, 1.0, s3);
                        const auto k2 = leastK2ForDamping(stanceModel(g), r, period, *opts.min_stance_damping);
                        t.rows[g].k2 = raised.rows[g].k2 = s2 * (k2 ? *k2 : r.k2);
                    }
                }
                grid.push_back(t);
                grid.push_back(raised);
                points.push_back({s1, s2, s3});
            }
    result.runs += static_cast<int>(grid.size() * scenarios.size());
    if (!runTrials(scenarios, file, result.mode, opts.duration_s, opts.threads, grid, opts.progress))
        return interrupted(result);

    // A point counts for a group if its nominal run stands and is smooth and damped, and the
    // run with every k1 raised by kGainMargin keeps the group smooth and within twice its error.
    std::map<std::string, std::vector<std::pair<double, std::size_t>>> ranked;
    std::map<std::string, double> largest;
    for (std::size_t p = 0; p < points.size(); ++p) {
        for (const auto& g : groups) {
            largest[g] = std::max(largest[g], desiredSpan(grid[2 * p], g));
            if (admissible(grid[2 * p], grid[2 * p + 1], g))
                ranked[g].push_back({rank(groupError(grid[2 * p], g), points[p][0], opts), 2 * p});
        }
    }
    std::vector<std::string> exercised;
    for (const auto& g : groups) {
        if (largest[g] < kExercisedRad) continue;  // keeps its current row
        result.groups[g].exercised = true;
        exercised.push_back(g);
        auto& list = ranked[g];
        if (list.empty()) {
            std::map<std::string, int> why;
            for (std::size_t p = 0; p < points.size(); ++p)
                ++why[rejection(grid[2 * p], grid[2 * p + 1], g)];
            std::string reasons;
            for (const auto& [r, n] : why)
                reasons += (reasons.empty() ? "" : ", ") + std::to_string(n) + " " + r;
            throw std::runtime_error("tune: no grid point keeps group " + g +
                                     " smooth, damped and standing (" + reasons + "); widen the grid");
        }
        std::sort(list.begin(), list.end());
        auto& r = result.groups[g];
        const std::size_t i = list.front().second;
        r.chosen = grid[i].rows[g];
        r.k1_scale = points[i / 2][0];
        r.k2_scale = points[i / 2][1];
        r.k3_scale = points[i / 2][2];
    }

    // Pass 2: coordinate refinement. The groups couple through the dynamics, so each group's
    // best few candidates are re-run with the other groups at their current choices.
    constexpr std::size_t kCandidates = 6;
    for (const auto& g : exercised) {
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
        result.runs += static_cast<int>(trials.size() * scenarios.size());
        if (!runTrials(scenarios, file, result.mode, opts.duration_s, opts.threads, trials, false))
            return interrupted(result);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < cands.size(); ++c) {
            if (!admissible(trials[2 * c], trials[2 * c + 1], g)) continue;
            const double sc = rank(groupError(trials[2 * c], g), points[cands[c] / 2][0], opts);
            if (sc < best) {
                best = sc;
                auto& r = result.groups[g];
                r.chosen = trials[2 * c].rows.at(g);
                r.k1_scale = points[cands[c] / 2][0];
                r.k2_scale = points[cands[c] / 2][1];
                r.k3_scale = points[cands[c] / 2][2];
            }
        }
    }

    // Pass 3: the combination, then k4 from its steady-state error.
    std::vector<Trial> check(1);
    for (const auto& g : groups) check[0].rows[g] = result.groups[g].chosen;
    if (!runTrials(scenarios, file, result.mode, opts.duration_s, opts.threads, check, false))
        return interrupted(result);
    if (!check[0].ok) throw std::runtime_error("tune: the combined gains fell; refine the grid");
    std::vector<Trial> with_k4(1);
    with_k4[0].rows = check[0].rows;
    std::vector<RunSummary> fit;  // the runs k4 is fitted on (--k4-from)
    for (const RunSummary& s : check[0].runs)
        if (opts.k4_from.empty() ||
            std::find(opts.k4_from.begin(), opts.k4_from.end(), s.scenario) != opts.k4_from.end())
            fit.push_back(s);
    for (const auto& g : exercised) {
        with_k4[0].rows[g].k4 += k4Correction(fit, g, result.mode);
    }
    result.runs += static_cast<int>(2 * scenarios.size());
    if (!runTrials(scenarios, file, result.mode, opts.duration_s, opts.threads, with_k4, false))
        return interrupted(result);
    for (const auto& g : groups) {
        auto& r = result.groups[g];
        const auto before = groupError(check[0], g);
        if (r.exercised && with_k4[0].ok && !zmpGrew(with_k4[0])) {
            const auto after = groupError(with_k4[0], g);
            // With --k4-from the fit is judged where it was fitted (the others only had to stand).
            const bool better = opts.k4_from.empty()
                                    ? score(after) < score(before)
                                    : score(groupError(with_k4[0], g, opts.k4_from)) <
                                          score(groupError(check[0], g, opts.k4_from));
            if (better) {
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
    if (!in) throw InputError(model_file, "cannot read");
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
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    writeFileAtomic(model_file, text);  // the model stays whole if the write fails
}

}  // namespace hydroleg
