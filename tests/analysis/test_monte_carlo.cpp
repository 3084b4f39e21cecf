// Monte Carlo: each distribution's mean and variance from 1e5 draws within a few standard
// errors, samples that reproduce bit for bit, the Wilson interval against Newcombe (1998)'s
// published values, percentiles, and a sweep whose plan and in-process runs agree, its cells
// rerunnable alone.
#include "hydroleg/analysis/monte_carlo.h"
#include "hydroleg/io/yaml_check.h"

#include "test_files.h"

#include "approx.h"
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

using namespace hydroleg;
using hydroleg::test::shell;

namespace {

/// Mean and variance of n draws, and their standard errors (the variance's from the sample's
/// fourth central moment).
struct Moments {
    double mean, var, se_mean, se_var;
};
Moments moments(const Distribution& d, int n) {
    SensorNoise s(11, 3);
    std::vector<double> x(n);
    double m = 0;
    for (double& v : x) v = drawFrom(d, s), m += v;
    m /= n;
    double m2 = 0, m4 = 0;
    for (double v : x) m2 += (v - m) * (v - m), m4 += std::pow(v - m, 4);
    m2 /= n - 1, m4 /= n;
    return {m, m2, std::sqrt(m2 / n), std::sqrt((m4 - m2 * m2) / n)};
}

}  // namespace

TEST_CASE("normal, uniform and lognormal draws: mean and variance within 3 standard errors of 1e5 draws") {
    for (const std::string arg : {"k=normal:2:0.5", "k=uniform:-1:3", "k=lognormal:0:0.25"}) {
        const Distribution d = parseVary(arg).dist;
        const Moments m = moments(d, 100000);
        INFO(arg << ": mean " << m.mean << " (" << d.mean() << "), variance " << m.var << " (" << d.variance() << ")");
        MESSAGE(arg << ": mean off by " << std::abs(m.mean - d.mean()) / m.se_mean << " SE, variance by "
                    << std::abs(m.var - d.variance()) / m.se_var << " SE");
        CHECK(std::abs(m.mean - d.mean()) < 3 * m.se_mean);
        CHECK(std::abs(m.var - d.variance()) < 3 * m.se_var);
    }
    // a 5 % error in the mean would be hundreds of standard errors away
    CHECK(0.05 * 2.0 > 50 * moments(parseVary("k=normal:2:0.5").dist, 100000).se_mean);
}

TEST_CASE("a sample's draws reproduce bit for bit, differ between samples, and read back exactly") {
    const std::vector<VariedKey> vary = {parseVary("plant.mass_scale=normal:1:0.05"),
                                         parseVary("plant.actuator_c_scale=uniform:0.8:1.2")};
    std::uint64_t s1 = 0, s2 = 0, s3 = 0;
    const KeyValues a = drawSample(vary, 42, 7, s1), b = drawSample(vary, 42, 7, s2), c = drawSample(vary, 42, 8, s3);
    CHECK(a == b);
    CHECK(s1 == s2);
    CHECK(a != c);
    CHECK(s1 != s3);
    REQUIRE(a.size() == 3);
    CHECK(a[2].first == "sensors.seed");
    CHECK(a[2].second == std::to_string(s1));
    // 17 significant digits: the text reads back as the double drawn
    SensorNoise stream(42, 0x4D43'0000'0000ULL + 7);
    CHECK(std::strtod(a[0].second.c_str(), nullptr) == 1 + 0.05 * stream.normal());
    CHECK(drawSample(vary, 43, 7, s2) != a);  // another seed, other robots
}

TEST_CASE("bad --vary arguments are named") {
    CHECK_THROWS_WITH_AS(parseVary("k=gauss:1:2"), "--vary k=gauss:1:2: unknown distribution 'gauss' (normal, uniform, lognormal)",
                         InputError);
    CHECK_THROWS_WITH_AS(parseVary("k=uniform:2:1"), "--vary k=uniform:2:1: uniform needs LO < HI", InputError);
    CHECK_THROWS_WITH_AS(parseVary("k=normal:1:-1"), "--vary k=normal:1:-1: the standard deviation must be >= 0", InputError);
    CHECK_THROWS_AS(parseVary("normal:1:2"), InputError);
    CHECK_THROWS_AS(parseVary("k=normal:1:x"), InputError);
}

TEST_CASE("the Wilson interval: Newcombe (1998) Table I's score intervals, to their 4 decimals") {
    struct Case { long k, n; double lo, hi; };
    for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                          Case{1, 29, 0.0061, 0.1718}}) {
        const Interval w = wilsonInterval(c.k, c.n);
        CAPTURE(c.k);
        CHECK_ABS(w.lo, c.lo, 5e-5);
        CHECK_ABS(w.hi, c.hi, 5e-5);
    }
    // 0 of 20 in closed form: z² / (n + z²)
    const double z2 = 1.959963984540054 * 1.959963984540054;
    CHECK_REL(wilsonInterval(0, 20).hi, z2 / (20 + z2), 1e-14);
}

TEST_CASE("percentiles interpolate between order statistics, as numpy's default") {
    CHECK(percentile({4, 1, 3, 2}, 50) == 2.5);
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(i);
    CHECK(percentile(v, 5) == 5);
    CHECK_REL(percentile({10, 20}, 95), 19.5, 1e-15);
    CHECK(std::isnan(percentile({}, 50)));
}

TEST_CASE("a Monte Carlo sweep: the same seed gives the same sweep.json in process and by plan, a cell reruns alone") {
    const std::filesystem::path d = test::scratchDir("monte_carlo");
    const std::string exe = HYDROLEG_BINARY, src = HYDROLEG_SOURCE_DIR;
    const std::string args = " " + src + "/scenarios/side_to_side_switching.yaml --samples 3 --seed 5 --duration 2.5 "
                             "--vary plant.mass_scale=normal:1:0.05 --vary plant.actuator_c_scale=uniform:0.8:1.2";
    REQUIRE(shell(exe + " sweep" + args + " --out " + (d / "a").string() + " > /dev/null 2>&1") == 0);
    REQUIRE(shell(exe + " sweep" + args + " --plan " + (d / "plan").string() + " > /dev/null") == 0);
    REQUIRE(shell("parallel --jobs 2 < " + (d / "plan/jobs.txt").string()) == 0);
    REQUIRE(shell(exe + " sweep --collect " + (d / "plan").string() + " > /dev/null") == 0);
    auto load = [](const std::filesystem::path& p) {
        nlohmann::json j = nlohmann::json::parse(test::slurp(p));
        for (auto& c : j.at("cells")) c.erase("real_time_factor");
        return j;
    };
    const nlohmann::json a = load(d / "a/sweep.json"), plan = load(d / "plan/sweep.json");
    CHECK(a == plan);
    REQUIRE(a.at("cells").size() == 3);
    CHECK(a["monte_carlo"]["seed"] == 5);
    CHECK(a["monte_carlo"]["scenarios"][0]["samples"] == 3);
    const nlohmann::json& c1 = a["cells"][1];
    CHECK(c1["sample"] == 1);
    CHECK(c1["set"]["plant.mass_scale"] != a["cells"][0]["set"]["plant.mass_scale"]);
    // cell 1 alone, from its file: the same figures, bit for bit
    REQUIRE(shell(exe + " run " + (d / "a/cells/0001_side_to_side_switching.yaml").string() +
                  " --no-render --quiet --duration 2.5 --out " + (d / "one").string()) == 0);
    const nlohmann::json one = nlohmann::json::parse(test::slurp(d / "one/summary.json"));
    CHECK(one["worst_max_abs_error_rad"] == c1["worst_max_abs_error_rad"]);
    CHECK(one["worst_mean_abs_error_rad"] == c1["worst_mean_abs_error_rad"]);
    CHECK(one["plant"]["mass_scale"] == c1["set"]["plant.mass_scale"]);
    std::filesystem::remove_all(d);
}

TEST_CASE("the Monte Carlo summary on hand-made cells with falls: against scipy and numpy") {
    // Ten cells that ran, one that did not and one whose run failed (both left out of the rates);
    // a diverged run counts as a fall. The expected figures are scipy 1.10 / numpy 1.24's:
    //   x = [0.80, 0.85, …, 1.25]; y = [0,0,0,0,0,0,1,0,1,1]
    //   scipy.stats.binomtest(3, 10).proportion_ci(method='wilson') = (0.10779126740630102, 0.6032218525388546)
    //   np.percentile(stood worst max, [5, 50, 95]) = 0.0103, 0.013, 0.0185
    //   np.percentile(stood distance_m, [5, 50, 95]) = 1.915, 2.05, 2.185
    //   np.corrcoef(x, y)[0, 1] = 0.7217503175777074 (scipy.stats.pointbiserialr: the same); np.median(x) = 1.025
    const double xs[] = {0.80, 0.85, 0.90, 0.95, 1.00, 1.05, 1.10, 1.15, 1.20, 1.25};
    const double stood_max[] = {0.010, 0.012, 0.011, 0.013, 0.015, 0.014, 0.020};
    const double stood_distance[] = {2.0, 2.1, 1.9, 2.05, 2.2, 1.95, 2.15};
    std::vector<SweepCell> cells;
    int stood = 0;
    for (int i = 0; i < 10; ++i) {
        SweepCell c;
        c.scenario = "walk";
        c.set = {{"plant.c_scale", std::to_string(xs[i])}};
        c.fell = i == 6 || i == 9;
        c.diverged = i == 8;
        if (!c.fell && !c.diverged) {
            c.worst_max_rad = stood_max[stood];
            c.walking = {{"distance_m", stood_distance[stood]}};
            ++stood;
        } else {
            c.worst_max_rad = 0.3;  // a fall's error: not in the percentiles
            c.walking = {{"distance_m", 0.5}};
        }
        cells.push_back(c);
    }
    SweepCell skipped;
    skipped.scenario = "walk", skipped.not_run = true, skipped.fell = true, skipped.set = {{"plant.c_scale", "0.5"}};
    SweepCell failed;
    failed.scenario = "walk", failed.error = "bad input at a tick", failed.fell = true, failed.set = {{"plant.c_scale", "2.0"}};
    cells.push_back(skipped);
    cells.push_back(failed);
    SweepCell other;  // another scenario's cell stays in its own block
    other.scenario = "stand", other.fell = true, other.set = {{"plant.c_scale", "1.0"}};
    cells.push_back(other);

    const nlohmann::json s = monteCarloSummary(cells, {parseVary("plant.c_scale=uniform:0.8:1.2")});
    REQUIRE(s.size() == 2);
    const nlohmann::json& w = s[0];
    CHECK(w.at("samples").get<long>() == 10);
    CHECK(w.at("not_run").get<long>() == 2);
    CHECK(w.at("falls").get<long>() == 3);
    CHECK_REL(w.at("fall_rate").get<double>(), 0.3, 1e-15);
    CHECK_REL(w.at("fall_rate_wilson95")[0].get<double>(), 0.10779126740630102, 1e-12);
    CHECK_REL(w.at("fall_rate_wilson95")[1].get<double>(), 0.6032218525388546, 1e-12);
    const nlohmann::json& e = w.at("worst_max_abs_error_rad");
    CHECK_REL(e.at("p5").get<double>(), 0.0103, 1e-12);
    CHECK_REL(e.at("p50").get<double>(), 0.013, 1e-12);
    CHECK_REL(e.at("p95").get<double>(), 0.0185, 1e-12);
    const nlohmann::json& d = w.at("walking").at("distance_m");
    CHECK_REL(d.at("p5").get<double>(), 1.915, 1e-12);
    CHECK_REL(d.at("p50").get<double>(), 2.05, 1e-12);
    CHECK_REL(d.at("p95").get<double>(), 2.185, 1e-12);
    REQUIRE(w.at("falls_follow").size() == 1);
    const nlohmann::json& f = w.at("falls_follow")[0];
    CHECK(f.at("key").get<std::string>() == "plant.c_scale");
    CHECK_REL(f.at("correlation_with_falling").get<double>(), 0.7217503175777074, 1e-12);
    CHECK_REL(f.at("median").get<double>(), 1.025, 1e-12);
    CHECK_ABS(f.at("fall_rate_at_or_below_median").get<double>(), 0.0, 1e-15);  // 0 of the 5 at or below
    CHECK_REL(f.at("fall_rate_above_median").get<double>(), 0.6, 1e-15);        // 3 of the 5 above
    CHECK(s[1].at("scenario").get<std::string>() == "stand");
    CHECK(s[1].at("falls").get<long>() == 1);
    // the table prints what the summary holds
    const std::string table = monteCarloTable(s);
    CHECK(table.find("3/10 fell =  30.0 % [ 10.8,  60.3]") != std::string::npos);
    CHECK(table.find("r = +0.72") != std::string::npos);
}
