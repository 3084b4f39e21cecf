#include "hydroleg/analysis/push_recovery.h"

#include "hydroleg/disturbance/push.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/io/yaml_override.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/util/interrupt.h"
#include "hydroleg/util/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include <filesystem>
#include <map>

namespace hydroleg {

Bisection bisectSurvival(const std::function<bool(double)>& survives, double first, double max, double rel_tol,
                         const std::function<bool()>& stop) {
    Bisection b;
    const auto probe = [&](double x) {
        const bool ok = survives(x);
        b.probes.emplace_back(x, ok);
        if (ok) {
            b.survived = std::max(b.survived, x);
        } else {
            b.fell = b.bracketed ? std::min(b.fell, x) : x;
            b.bracketed = true;
        }
        return ok;
    };
    for (double x = std::min(first, max);; x = std::min(2 * x, max)) {
        if (stop() || !probe(x) || x >= max) break;
    }
    // to rel_tol of the upper end, but no finer than rel_tol of the first probe: a robot that falls
    // at any impulse is bracketed near 0 in a few halvings, not chased to the smallest double
    const double floor = rel_tol * std::min(first, max);
    while (b.bracketed && !stop() && b.fell - b.survived > std::max(rel_tol * b.fell, floor))
        probe(0.5 * (b.survived + b.fell));
    return b;
}

namespace {

/// Whether the scenario, with `push` added, stands to `end_s`.
bool stands(const Scenario& base, const ModelFile& model, const std::optional<Push>& push, double end_s) {
    Scenario sc = base;
    sc.output.render.enabled = false;
    if (push) sc.disturbances.pushes.push_back(*push);
    RunOptions ro;
    ro.progress = false;
    ro.duration_override = end_s;
    const RunSummary s = runScenario(sc, model, ro);
    return !s.fell && !s.diverged && !s.interrupted;
}

}  // namespace

double probeEnd(double scenario_duration_s, double at_s, const PushRecoveryOptions& o) {
    return o.horizon_s > 0 ? std::min(scenario_duration_s, at_s + o.duration_s + o.horizon_s) : scenario_duration_s;
}

std::vector<PushRecoveryPoint> pushRecovery(const Scenario& sc, const ModelFile& model, const PushRecoveryOptions& o) {
    if (sc.support != Support::Ground) throw InputError(sc.file, "push-recovery needs support: ground");
    std::vector<double> at = o.at_s;
    if (at.empty()) at.push_back(0.5 * (sc.settle_s + sc.duration_s));
    for (double t : at)
        if (t < 0 || t + o.duration_s > sc.duration_s)
            throw InputError("push-recovery: --at " + std::to_string(t) + " s is outside the scenario's " +
                             std::to_string(sc.duration_s) + " s");
    double last_end = 0;
    for (double t : at) last_end = std::max(last_end, probeEnd(sc.duration_s, t, o));
    if (!stands(sc, model, std::nullopt, last_end))
        throw InputError(sc.file, "falls (or diverges) without a push by t = " + std::to_string(last_end) + " s");

    std::vector<PushRecoveryPoint> points;
    for (int d = 0; d < o.directions; ++d)
        for (double t : at) points.push_back({360.0 * d / o.directions, t, {}});
    auto job = [&](std::size_t i) {
        PushRecoveryPoint& p = points[i];
        const double end = probeEnd(sc.duration_s, p.at_s, o);
        const double heading = p.heading_deg * M_PI / 180;
        p.result = bisectSurvival(
            [&](double J) { return stands(sc, model, horizontalPush(J, heading, p.at_s, o.duration_s), end); },
            o.first_Ns, o.max_Ns, o.tolerance, [] { return interruptSignal() != 0; });
    };
    auto report = [&](std::size_t done) {
        if (o.progress)
            std::fprintf(stderr, isatty(STDERR_FILENO) ? "\r  push-recovery: %zu / %zu points" : "  push-recovery: %zu / %zu points\n",
                         done, points.size());
    };
    parallelFor(points.size(), o.threads, job, report);
    if (o.progress && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    return points;
}

std::vector<SweepPlanCell> planPushRecovery(const std::string& path, const Scenario& sc, const PushRecoveryOptions& o,
                                            int grid, const std::string& dir) {
    namespace fs = std::filesystem;
    if (sc.support != Support::Ground) throw InputError(sc.file, "push-recovery needs support: ground");
    if (grid < 1) throw InputError("push-recovery: --grid must be at least 1");
    std::vector<double> at = o.at_s;
    if (at.empty()) at.push_back(0.5 * (sc.settle_s + sc.duration_s));
    const fs::path cells_dir = fs::path(dir) / "cells";
    fs::create_directories(cells_dir);
    const std::string base = resolvedScenarioYaml(path, {});
    std::vector<SweepPlanCell> cells;
    char buf[64];
    const auto text = [&](double v) { std::snprintf(buf, sizeof buf, "%.17g", v); return std::string(buf); };
    for (int d = 0; d < o.directions; ++d)
        for (double t : at)
            for (int i = 1; i <= grid; ++i) {
                const double heading = 360.0 * d / o.directions, J = o.max_Ns * i / grid;
                const Push p = horizontalPush(J, heading * M_PI / 180, t, o.duration_s);
                YAML::Node root = YAML::Load(base);
                YAML::Node push;
                push["type"] = "push";
                push["body"] = p.body;
                for (int k = 0; k < 3; ++k) push["force_N"].push_back(p.force_N[k]);
                push["start_s"] = p.start_s;
                push["duration_s"] = p.duration_s;
                root["disturbances"].push_back(push);
                root["duration_s"] = probeEnd(sc.duration_s, t, o);
                SweepPlanCell cell;
                cell.index = cells.size();
                cell.source = path;
                cell.set = {{"push.heading_deg", text(heading)}, {"push.at_s", text(t)}, {"push.impulse_Ns", text(J)}};
                std::snprintf(buf, sizeof buf, "%04zu_", cell.index);
                cell.file = (cells_dir / (buf + sc.name + ".yaml")).string();
                writeFileAtomic(cell.file, yamlText(root));
                cell.scenario = loadScenario(cell.file);
                cells.push_back(std::move(cell));
            }
    return cells;
}

std::vector<PushRecoveryPoint> pushRecoveryFromCells(const std::vector<SweepCell>& cells) {
    std::map<std::pair<double, double>, std::vector<std::pair<double, bool>>> probes;
    const auto value = [](const SweepCell& c, const std::string& key) {
        for (const auto& [k, v] : c.set)
            if (k == key) return std::strtod(v.c_str(), nullptr);
        throw InputError("push-recovery --collect: cell " + std::to_string(c.index) + " has no " + key);
    };
    for (const SweepCell& c : cells) {
        if (c.not_run || !c.error.empty()) continue;
        probes[{value(c, "push.heading_deg"), value(c, "push.at_s")}].emplace_back(value(c, "push.impulse_Ns"),
                                                                                  !c.fell && !c.diverged);
    }
    std::vector<PushRecoveryPoint> out;
    for (auto& [key, list] : probes) {
        std::sort(list.begin(), list.end());
        PushRecoveryPoint p{key.first, key.second, {}};
        p.result.probes = list;
        for (const auto& [J, ok] : list) {
            if (!ok) {
                p.result.fell = J, p.result.bracketed = true;
                break;
            }
            p.result.survived = J;
        }
        out.push_back(p);
    }
    return out;
}

nlohmann::json pushRecoveryJson(const Scenario& sc, const PushRecoveryOptions& o,
                                const std::vector<PushRecoveryPoint>& points) {
    nlohmann::json list = nlohmann::json::array();
    for (const PushRecoveryPoint& p : points) {
        nlohmann::json probes = nlohmann::json::array();
        for (const auto& [x, ok] : p.result.probes) probes.push_back({{"impulse_Ns", x}, {"survived", ok}});
        list.push_back({{"heading_deg", p.heading_deg},
                        {"at_s", p.at_s},
                        {"largest_survived_Ns", p.result.survived},
                        {"smallest_fell_Ns", p.result.bracketed ? nlohmann::json(p.result.fell) : nlohmann::json(nullptr)},
                        {"probes", probes}});
    }
    return {{"scenario", sc.name},
            {"scenario_file", sc.file},
            {"duration_s", o.duration_s},
            {"tolerance", o.tolerance},
            {"horizon_s", o.horizon_s},
            {"max_Ns", o.max_Ns},
            {"heading_convention", "degrees from world +x (forward) towards +y (left)"},
            {"points", list}};
}

std::string pushRecoveryTable(const std::vector<PushRecoveryPoint>& points, const PushRecoveryOptions& o) {
    std::vector<double> times;
    for (const auto& p : points)
        if (std::find(times.begin(), times.end(), p.at_s) == times.end()) times.push_back(p.at_s);
    char buf[200];
    std::snprintf(buf, sizeof buf, "Largest pelvis impulse survived [N·s] (push %.2f s long; bracket to %.0f %%; "
                                   "'>' survived the largest tried):\n  heading",
                  o.duration_s, 100 * o.tolerance);
    std::string out = buf;
    for (double t : times) std::snprintf(buf, sizeof buf, " | t = %6.3f s", t), out += buf;
    out += "\n";
    std::vector<double> headings;
    for (const auto& p : points)
        if (std::find(headings.begin(), headings.end(), p.heading_deg) == headings.end()) headings.push_back(p.heading_deg);
    for (double h : headings) {
        std::snprintf(buf, sizeof buf, "  %5.1f°  ", h);
        out += buf;
        for (double t : times)
            for (const auto& p : points)
                if (p.heading_deg == h && p.at_s == t) {
                    std::snprintf(buf, sizeof buf, " | %s%9.1f", p.result.bracketed ? " " : ">", p.result.survived);
                    out += buf;
                }
        out += "\n";
    }
    return out;
}

}  // namespace hydroleg
