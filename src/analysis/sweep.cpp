#include "hydroleg/analysis/sweep.h"

#include "hydroleg/util/parallel.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/interrupt.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <unistd.h>

namespace hydroleg {

void checkSweepable(const Scenario& sc) {
    if (sc.motion != MotionKind::PelvisMotion)
        throw InputError(sc.file + ": sweep needs an up_down or side_to_side motion");
}

std::vector<SweepCell> runSweep(const std::vector<Scenario>& scenarios, const SweepOptions& opts) {
    if (scenarios.empty()) throw std::invalid_argument("sweep: no scenario");
    if (opts.peak_to_peak_m.empty() || opts.frequency_hz.empty())
        throw std::invalid_argument("sweep: no amplitude or no frequency");
    std::vector<Scenario> jobs;
    std::vector<RobotModel> models;  // one per scenario; job i runs models[i / cells per scenario]
    for (const Scenario& sc : scenarios) {
        checkSweepable(sc);
        models.push_back(loadRobotModel(sc.model_file));
        for (double pp : opts.peak_to_peak_m)
            for (double f : opts.frequency_hz) {
                Scenario v = sc;
                v.pelvis.peak_to_peak_m = pp;
                v.pelvis.frequency_hz = f;
                try {
                    validate(v.pelvis);
                } catch (const std::invalid_argument& e) {  // a bad --peak-to-peak / --frequencies
                    throw InputError(sc.file + ": sweep cell " + std::to_string(pp) + " m, " +
                                     std::to_string(f) + " Hz: " + e.what());
                }
                v.output.render.enabled = false;
                jobs.push_back(v);
            }
    }
    const std::size_t per_scenario = opts.peak_to_peak_m.size() * opts.frequency_hz.size();
    std::vector<SweepCell> cells(jobs.size());
    auto run = [&](std::size_t i) {
        const Scenario& sc = jobs[i];
        RunOptions ro;
        ro.progress = false;
        ro.duration_override = opts.duration_s;
        SweepCell& c = cells[i];
        c.scenario = sc.name;
        c.peak_to_peak_m = sc.pelvis.peak_to_peak_m;
        c.frequency_hz = sc.pelvis.frequency_hz;
        RunSummary s;
        if (interruptSignal()) {  // stopped: the cells not started are not run
            c.not_run = true;
            return;
        }
        s = runScenario(sc, models[i / per_scenario], ro);
        if (s.interrupted) {  // a cell cut short is not a result
            c.not_run = true;
            return;
        }
        if (s.diverged) {  // reported as a failed cell, not a crash of the table
            c.diverged = true;
            c.diverge_reason = s.diverge_reason;
            return;
        }
        c.fell = s.fell;
        c.fall_time_s = s.fall_time_s;
        const WorstJoints w = s.worst();
        c.worst_max_rad = w.max_rad;
        c.worst_max_joint = jointNames()[w.max_joint];
        c.worst_mean_rad = w.mean_rad;
        c.worst_mean_joint = jointNames()[w.mean_joint];
        if (s.zmp_seen) {
            c.zmp_y_min_m = s.zmp_y_min;
            c.zmp_y_max_m = s.zmp_y_max;
        }
        const int axis = sc.pelvis.type == PelvisMotionType::UpDown ? 2 : 1;
        c.pelvis_peak_to_peak_m = s.pelvis_max[axis] - s.pelvis_min[axis];
        c.foot_slip_m = std::max(s.foot_slip_m[0], s.foot_slip_m[1]);
        c.real_time_factor = s.real_time_factor;
    };
    auto report = [&](std::size_t d) {
        if (opts.progress && (isatty(STDERR_FILENO) || d == jobs.size()))
            std::fprintf(stderr, isatty(STDERR_FILENO) ? "\r  sweep: %zu / %zu runs"
                                                       : "  sweep: %zu / %zu runs\n",
                         d, jobs.size());
    };
    parallelFor(jobs.size(), opts.threads, run, report);
    if (opts.progress && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    return cells;
}

nlohmann::json sweepJson(const std::vector<SweepCell>& cells) {
    nlohmann::json out = nlohmann::json::array();
    auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    for (const SweepCell& c : cells)
        out.push_back({{"scenario", c.scenario},
                       {"peak_to_peak_m", c.peak_to_peak_m},
                       {"frequency_hz", c.frequency_hz},
                       {"fell", c.fell},
                       {"diverged", c.diverged},
                       {"not_run", c.not_run},
                       {"fall_time_s", opt(c.fall_time_s)},
                       {"worst_max_abs_error_rad", c.worst_max_rad},
                       {"worst_max_joint", c.worst_max_joint},
                       {"worst_mean_abs_error_rad", c.worst_mean_rad},
                       {"worst_mean_joint", c.worst_mean_joint},
                       {"zmp_y_range_m", c.zmp_y_min_m ? nlohmann::json({*c.zmp_y_min_m, *c.zmp_y_max_m})
                                                       : nlohmann::json(nullptr)},
                       {"pelvis_peak_to_peak_m", c.pelvis_peak_to_peak_m},
                       {"foot_slip_m", c.foot_slip_m},
                       {"real_time_factor", c.real_time_factor}});
    return out;
}

std::string sweepTable(const std::vector<SweepCell>& cells) {
    std::vector<std::string> names;
    std::vector<std::pair<double, double>> points;
    std::map<std::pair<std::string, std::pair<double, double>>, const SweepCell*> at;
    for (const SweepCell& c : cells) {
        if (std::find(names.begin(), names.end(), c.scenario) == names.end()) names.push_back(c.scenario);
        const std::pair<double, double> p{c.peak_to_peak_m, c.frequency_hz};
        if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
        at[{c.scenario, p}] = &c;
    }
    std::string out = "Worst joint over the motion phase, max / mean [rad] (measured ZMP y range [m]):\n";
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %-18s", "p-p, frequency");
    out += buf;
    for (const auto& n : names) {
        std::snprintf(buf, sizeof buf, " | %-34s", n.c_str());
        out += buf;
    }
    out += "\n";
    for (const auto& p : points) {
        std::snprintf(buf, sizeof buf, "  %.3g m, %.3g Hz%*s", p.first, p.second, 4, "");
        std::string row = buf;
        row.resize(20, ' ');
        for (const auto& n : names) {
            const auto it = at.find({n, p});
            std::string cell;
            if (it == at.end()) {
                cell = "-";
            } else if (it->second->not_run) {
                cell = "not run (interrupted)";
            } else if (it->second->diverged) {
                cell = "diverged";
            } else if (it->second->fell) {
                const SweepCell& c = *it->second;
                if (c.fall_time_s)
                    std::snprintf(buf, sizeof buf, "fell at %.2f s", *c.fall_time_s);
                else
                    std::snprintf(buf, sizeof buf, "diverged");
                cell = buf;
            } else {
                const SweepCell& c = *it->second;
                if (c.zmp_y_min_m)
                    std::snprintf(buf, sizeof buf, "%.4f / %.4f (%+.3f to %+.3f)", c.worst_max_rad,
                                  c.worst_mean_rad, *c.zmp_y_min_m, *c.zmp_y_max_m);
                else
                    std::snprintf(buf, sizeof buf, "%.4f / %.4f", c.worst_max_rad, c.worst_mean_rad);
                cell = buf;
            }
            std::snprintf(buf, sizeof buf, " | %-34s", cell.c_str());
            row += buf;
        }
        out += row + "\n";
    }
    return out;
}

}  // namespace hydroleg
