#include "hydroleg/analysis/push_recovery.h"

#include "hydroleg/disturbance/push.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/util/interrupt.h"
#include "hydroleg/util/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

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
bool stands(const Scenario& base, const RobotModel& model, const std::optional<Push>& push, double end_s) {
    Scenario sc = base;
    sc.output.render.enabled = false;
    if (push) sc.pushes.push_back(*push);
    RunOptions ro;
    ro.progress = false;
    ro.duration_override = end_s;
    const RunSummary s = runScenario(sc, model, ro);
    return !s.fell && !s.diverged && !s.interrupted;
}

}  // namespace

std::vector<PushRecoveryPoint> pushRecovery(const Scenario& sc, const RobotModel& model, const PushRecoveryOptions& o) {
    if (sc.support != Support::Ground) throw InputError(sc.file + ": push-recovery needs support: ground");
    std::vector<double> at = o.at_s;
    if (at.empty()) at.push_back(0.5 * (sc.settle_s + sc.duration_s));
    for (double t : at)
        if (t < 0 || t + o.duration_s > sc.duration_s)
            throw InputError("push-recovery: --at " + std::to_string(t) + " s is outside the scenario's " +
                             std::to_string(sc.duration_s) + " s");
    double last_end = 0;
    for (double t : at) last_end = std::max(last_end, std::min(sc.duration_s, t + o.duration_s + o.horizon_s));
    if (!stands(sc, model, std::nullopt, last_end))
        throw InputError(sc.file + ": falls (or diverges) without a push by t = " + std::to_string(last_end) + " s");

    std::vector<PushRecoveryPoint> points;
    for (int d = 0; d < o.directions; ++d)
        for (double t : at) points.push_back({360.0 * d / o.directions, t, {}});
    auto job = [&](std::size_t i) {
        PushRecoveryPoint& p = points[i];
        const double end = std::min(sc.duration_s, p.at_s + o.duration_s + o.horizon_s);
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
