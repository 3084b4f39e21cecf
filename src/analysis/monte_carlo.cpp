#include "hydroleg/analysis/monte_carlo.h"

#include "hydroleg/io/yaml_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace hydroleg {

namespace {

std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

double parseNumber(const std::string& text, const std::string& arg) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || !std::isfinite(v)) throw InputError("--vary " + arg + ": '" + text + "' is not a number");
    return v;
}

std::optional<double> numberOf(const KeyValues& set, const std::string& key) {
    for (const auto& [k, v] : set)
        if (k == key) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (!v.empty() && !*end) return x;
        }
    return std::nullopt;
}

}  // namespace

double Distribution::mean() const {
    switch (kind) {
        case DistributionKind::Normal: return a;
        case DistributionKind::Uniform: return 0.5 * (a + b);
        case DistributionKind::LogNormal: return std::exp(a + 0.5 * b * b);
    }
    return 0;
}

double Distribution::variance() const {
    switch (kind) {
        case DistributionKind::Normal: return b * b;
        case DistributionKind::Uniform: return (b - a) * (b - a) / 12;
        case DistributionKind::LogNormal: return (std::exp(b * b) - 1) * std::exp(2 * a + b * b);
    }
    return 0;
}

VariedKey parseVary(const std::string& arg) {
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--vary " + arg + ": expected KEY=normal:MEAN:SD, KEY=uniform:LO:HI or KEY=lognormal:MU:SIGMA");
    VariedKey v;
    v.key = trimmed(arg.substr(0, eq));
    std::vector<std::string> parts;
    std::stringstream ss(arg.substr(eq + 1));
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(trimmed(p));
    if (parts.size() != 3)
        throw InputError("--vary " + arg + ": expected DIST:A:B (normal:MEAN:SD, uniform:LO:HI, lognormal:MU:SIGMA)");
    v.dist.a = parseNumber(parts[1], arg);
    v.dist.b = parseNumber(parts[2], arg);
    if (parts[0] == "normal" || parts[0] == "lognormal") {
        v.dist.kind = parts[0] == "normal" ? DistributionKind::Normal : DistributionKind::LogNormal;
        if (v.dist.b < 0) throw InputError("--vary " + arg + ": the standard deviation must be >= 0");
    } else if (parts[0] == "uniform") {
        v.dist.kind = DistributionKind::Uniform;
        if (!(v.dist.b > v.dist.a)) throw InputError("--vary " + arg + ": uniform needs LO < HI");
    } else {
        throw InputError("--vary " + arg + ": unknown distribution '" + parts[0] + "' (normal, uniform, lognormal)");
    }
    return v;
}

double drawFrom(const Distribution& d, SensorNoise& stream) {
    switch (d.kind) {
        case DistributionKind::Normal: return d.a + d.b * stream.normal();
        case DistributionKind::Uniform: return d.a + (d.b - d.a) * stream.uniform();
        case DistributionKind::LogNormal: return std::exp(d.a + d.b * stream.normal());
    }
    return 0;
}

KeyValues drawSample(const std::vector<VariedKey>& vary, std::uint64_t seed, std::size_t sample,
                     std::uint64_t& cell_seed) {
    SensorNoise stream(seed, 0x4D43'0000'0000ULL + sample);  // "MC": apart from the sensors' streams
    KeyValues set;
    for (const VariedKey& v : vary) set.emplace_back(v.key, exact(drawFrom(v.dist, stream)));
    // the cell's own noise seed: 53 random bits (a YAML integer every reader keeps exactly)
    cell_seed = static_cast<std::uint64_t>(stream.uniform() * 9007199254740992.0);
    set.emplace_back("sensors.seed", std::to_string(cell_seed));
    return set;
}

Interval wilsonInterval(long k, long n, double z) {
    if (n <= 0) return {0, 1};
    const double p = double(k) / double(n), z2 = z * z, nn = double(n);
    const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
    const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const double pos = p / 100 * double(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

nlohmann::json monteCarloSummary(const std::vector<SweepCell>& cells, const std::vector<VariedKey>& vary) {
    std::vector<std::string> names;
    for (const SweepCell& c : cells)
        if (std::find(names.begin(), names.end(), c.scenario) == names.end()) names.push_back(c.scenario);
    const auto pct = [](const std::vector<double>& v) {
        return nlohmann::json{{"p5", percentile(v, 5)}, {"p50", percentile(v, 50)}, {"p95", percentile(v, 95)}};
    };
    nlohmann::json out = nlohmann::json::array();
    for (const std::string& name : names) {
        long n = 0, falls = 0, missing = 0;
        std::vector<double> worst_max, worst_mean;
        std::map<std::string, std::vector<double>> walk;
        std::vector<const SweepCell*> ran;
        for (const SweepCell& c : cells) {
            if (c.scenario != name) continue;
            if (c.not_run || !c.error.empty()) {
                ++missing;
                continue;
            }
            ++n;
            ran.push_back(&c);
            const bool fell = c.fell || c.diverged;
            falls += fell;
            if (fell) continue;
            worst_max.push_back(c.worst_max_rad);
            worst_mean.push_back(c.worst_mean_rad);
            if (c.walking.is_object())
                for (const char* k : {"distance_m", "stance_max_abs_error_rad", "min_zmp_margin_m", "max_foot_slip_m"})
                    if (c.walking.contains(k) && c.walking.at(k).is_number()) walk[k].push_back(c.walking.at(k).get<double>());
        }
        const Interval w = wilsonInterval(falls, n);
        nlohmann::json s = {{"scenario", name},
                            {"samples", n},
                            {"not_run", missing},
                            {"falls", falls},
                            {"fall_rate", n ? double(falls) / double(n) : 0.0},
                            {"fall_rate_wilson95", {w.lo, w.hi}},
                            {"worst_max_abs_error_rad", pct(worst_max)},
                            {"worst_mean_abs_error_rad", pct(worst_mean)}};
        if (!walk.empty()) {
            nlohmann::json wj = nlohmann::json::object();
            for (const auto& [k, v] : walk) wj[k] = pct(v);
            s["walking"] = wj;
        }
        // which varied key the falls follow: the point-biserial correlation of the key's value with
        // falling, and the fall rate on either side of the key's median
        nlohmann::json follows = nlohmann::json::array();
        for (const VariedKey& vk : vary) {
            std::vector<double> x, y;
            for (const SweepCell* c : ran)
                if (const auto v = numberOf(c->set, vk.key)) x.push_back(*v), y.push_back(c->fell || c->diverged ? 1 : 0);
            if (x.size() < 2) continue;
            const double mx = percentile(x, 50);
            long below = 0, below_f = 0, above = 0, above_f = 0;
            double sx = 0, sy = 0;
            for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
            sx /= double(x.size()), sy /= double(x.size());
            double sxy = 0, sxx = 0, syy = 0;
            for (std::size_t i = 0; i < x.size(); ++i) {
                sxy += (x[i] - sx) * (y[i] - sy), sxx += (x[i] - sx) * (x[i] - sx), syy += (y[i] - sy) * (y[i] - sy);
                if (x[i] <= mx) ++below, below_f += y[i] > 0;
                else ++above, above_f += y[i] > 0;
            }
            const double r = sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
            follows.push_back({{"key", vk.key},
                               {"correlation_with_falling", r},
                               {"median", mx},
                               {"fall_rate_at_or_below_median", below ? double(below_f) / double(below) : 0.0},
                               {"fall_rate_above_median", above ? double(above_f) / double(above) : 0.0}});
        }
        s["falls_follow"] = follows;
        out.push_back(s);
    }
    return out;
}

std::string monteCarloTable(const nlohmann::json& summary) {
    std::string out = "Monte Carlo: fall rate [95 % Wilson interval]; over the runs that stood, worst max error "
                      "p5 / p50 / p95 [rad]:\n";
    char buf[400];
    for (const nlohmann::json& s : summary) {
        const auto& w = s.at("fall_rate_wilson95");
        const auto& e = s.at("worst_max_abs_error_rad");
        const auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
        std::snprintf(buf, sizeof buf, "  %-34s %ld/%ld fell = %5.1f %% [%5.1f, %5.1f]   %.4f / %.4f / %.4f\n",
                      s.at("scenario").get<std::string>().c_str(), s.at("falls").get<long>(), s.at("samples").get<long>(),
                      100 * s.at("fall_rate").get<double>(), 100 * w[0].get<double>(), 100 * w[1].get<double>(),
                      num(e.at("p5")), num(e.at("p50")), num(e.at("p95")));
        out += buf;
        for (const nlohmann::json& f : s.at("falls_follow")) {
            std::snprintf(buf, sizeof buf, "      %-30s r = %+.2f; fall rate %5.1f %% at or below its median %.4g, %5.1f %% above\n",
                          f.at("key").get<std::string>().c_str(), f.at("correlation_with_falling").get<double>(),
                          100 * f.at("fall_rate_at_or_below_median").get<double>(), f.at("median").get<double>(),
                          100 * f.at("fall_rate_above_median").get<double>());
            out += buf;
        }
    }
    return out;
}

}  // namespace hydroleg
