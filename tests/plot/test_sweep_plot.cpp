// Robustness maps from sweep.json: which keys were swept, the heatmap for two, the line plot
// for one, and bad sweeps refused.
#include "hydroleg/plot/sweep_plot.h"
#include "hydroleg/io/yaml_check.h"

#include "test_files.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

using namespace hydroleg;
namespace fs = std::filesystem;

namespace {
nlohmann::json cell(const std::string& scenario, double k, double f, double err, bool fell = false) {
    return {{"scenario", scenario},
            {"set", {{"ground.stiffness_N_per_m", k}, {"motion.frequency_hz", f}, {"controller.rate_hz", 1000}}},
            {"fell", fell}, {"diverged", false}, {"not_run", false},
            {"fall_time_s", fell ? nlohmann::json(4.2) : nlohmann::json(nullptr)},
            {"worst_max_abs_error_rad", err}, {"worst_mean_abs_error_rad", err / 3}};
}
}  // namespace

TEST_CASE("sweep maps: a heatmap per scenario over two keys, a line plot over one") {
    const fs::path d = test::scratchDir("sweep_plot");
    nlohmann::json cells = nlohmann::json::array();
    for (const char* s : {"switching", "fixed"})
        for (double k : {5e4, 2e5})
            for (double f : {0.3, 0.5, 0.7}) cells.push_back(cell(s, k, f, 1e-3 * k / 5e4 * f, f == 0.7 && k == 5e4));
    const nlohmann::json two = {{"cells", cells}};
    CHECK(sweptKeys(two) == std::vector<std::string>{"ground.stiffness_N_per_m", "motion.frequency_hz"});
    std::ofstream(d / "sweep.json") << two.dump();
    const auto pngs = plotSweep(d.string());
    REQUIRE(pngs.size() == 1);
    CHECK(fs::path(pngs[0]).filename() == "fig_sweep_map.png");
    CHECK(fs::file_size(pngs[0]) > 10000);
    const std::string data = test::slurp(d / "plots/sweep_map_0.dat");
    CHECK(test::slurp(d / "plots/sweep_map_0_failed.dat").find("0 2 \"fell 4.2 s\"") != std::string::npos);  // k 5e4 (x 0), f 0.7 (y 2)
    CHECK(data.find("1 1 2 \"2.0\"") != std::string::npos);           // k 2e5, f 0.5: 4 · 0.5 mrad

    nlohmann::json one = nlohmann::json::array();
    for (double f : {0.3, 0.5, 0.7}) one.push_back(cell("switching", 2e5, f, 1e-3 * f));
    std::ofstream(d / "sweep.json") << nlohmann::json({{"cells", one}}).dump();
    const auto line = plotSweep(d.string());
    REQUIRE(line.size() == 1);
    CHECK(fs::path(line[0]).filename() == "fig_sweep_line.png");

    nlohmann::json three = cells;
    three[0]["set"]["controller.rate_hz"] = 500;
    std::ofstream(d / "sweep.json") << nlohmann::json({{"cells", three}}).dump();
    CHECK_THROWS_AS(plotSweep(d.string()), InputError);  // three swept keys
    fs::remove(d / "sweep.json");
    CHECK_THROWS_AS(plotSweep(d.string()), InputError);
    fs::remove_all(d);
}
