// ZMP control on the simulated robot (paper IV.D): the pendulum identified from a pelvis step,
// and the controller following a reference step with the non-minimum-phase swing of Fig. 10.
#include "hydroleg/io/csv_table.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/analysis/zmp_identify.h"

#include "test_files.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

using namespace hydroleg;
namespace fs = std::filesystem;

namespace {
using hydroleg::test::kSource;
}  // namespace

TEST_CASE("zmp-identify: a 1 cm pelvis step gives a pendulum with a stiff spring and a lean mode") {
    const Scenario sc = loadScenario(kSource + "/scenarios/zmp_identify.yaml");
    const ModelFile model = loadModelFile(sc.model_file);
    const fs::path d = test::scratchDir("zmpc_ident");
    const ZmpIdentification id = identifyZmpPendulum(sc, model, d.string());
    const PendulumParams& p = id.fit.params;
    CHECK(p.mass_kg == doctest::Approx(model.robot.tree.totalMass()));
    CHECK(p.com_height_m > 0.6);
    CHECK(p.com_height_m < 0.95);
    CHECK(p.stiffness_Nm_per_rad > 3 * p.mass_kg * p.gravity_mps2 * p.com_height_m);
    CHECK(id.natural_frequency_hz > 1.0);
    CHECK(id.natural_frequency_hz < 5.0);
    CHECK(p.pelvis_share > 0.5);
    CHECK(p.pelvis_share < 1.2);
    // The measured ZMP swings ±6 cm in the sway mode after the step (docs/trials.md); the
    // pendulum must account for most of it.
    CHECK(id.fit.rms_error_m < 0.02);
    fs::remove_all(d);
}

TEST_CASE("rubber soles: the standing sway after a 1 cm pelvis step rings down, switching or fixed") {
    // the bounds: ζ ≥ 0.05 from the decay 0–0.5 s → 1.0–1.5 s after the step, and with
    // the gain switching ≤ 30 mm peak to peak 1.0–1.5 s after it (measured: switching ζ 0.071,
    // 24.5 mm; middle fixed ζ 0.070, 54.6 mm — fixed misses the 30 mm, docs/trials.md says why)
    for (const char* file : {"zmp_identify.yaml", "zmp_identify_fixed_gains.yaml"}) {
        CAPTURE(file);
        const Scenario sc = loadScenario(kSource + "/scenarios/" + file);
        const ModelFile model = loadModelFile(sc.model_file);
        const fs::path d = test::scratchDir("zmpc_ring");
        const ZmpIdentification id = identifyZmpPendulum(sc, model, d.string());
        CHECK(id.ringing.damping_ratio >= 0.05);
        CHECK(id.ringing.frequency_hz > 1.5);
        CHECK(id.ringing.frequency_hz < 4.0);
        if (sc.controller.schedule.switching) CHECK(id.ringing.late_peak_to_peak <= 0.030);
        CHECK(id.ringing.late_peak_to_peak < 0.6 * id.ringing.early_peak_to_peak);
        fs::remove_all(d);
    }
}

TEST_CASE("ZMP control: the ZMP follows a 4 cm step within 10 mm, swinging away first, fixed or switching") {
    for (const char* file : {"zmp_control_fixed_gains.yaml", "zmp_control.yaml"}) {
        CAPTURE(file);
        Scenario sc = loadScenario(kSource + "/scenarios/" + file);
        sc.output.render.enabled = false;
        sc.motion.zmp.reference.resize(1);  // the first step only: +4 cm at motion time 0.5 s
        const ModelFile model = loadModelFile(sc.model_file);
        REQUIRE(model.robot.zmp_pendulum.has_value());
        RunOptions o;
        o.progress = false;
        o.duration_override = sc.settle_s + 4.0;
        const fs::path d = test::scratchDir("zmpc_ctl");
        o.out_dir = d.string();
        const RunSummary s = runScenario(sc, model, o);
        CHECK_FALSE(s.fell);
        REQUIRE(s.zmp_steps.size() == 1);
        const ZmpStepStats& z = s.zmp_steps[0];
        CAPTURE(z.mean_abs_error_m);
        CHECK(z.mean_abs_error_m <= 0.010);  // the bound, over the last second
        CHECK(z.opposite_swing_m > 0.005);   // Fig. 10's non-minimum-phase initial swing
        const CsvTable csv = readCsv((d / "trajectory.csv").string());
        CHECK(csv.column("zmp_y_ref") >= 0);
        CHECK(csv.column("est_lean_rad") >= 0);
        CHECK(csv.at("pelvis_cmd_y").back() > 0.02);  // the pelvis moved left to carry the ZMP there
        if (sc.controller.schedule.switching) CHECK(csv.at("l_blend").back() > 0.2);  // the left leg stiffened
        fs::remove_all(d);
    }
}

TEST_CASE("hydroleg zmp-identify --json prints the fit and the ringing under the documented keys") {
    const fs::path d = test::scratchDir("zmpc_json");
    const std::string cmd = "cd " + d.string() + " && " + HYDROLEG_BINARY + " zmp-identify " + kSource +
                            "/scenarios/zmp_identify.yaml --json > out.json";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "out.json"));
    for (const char* k : {"stiffness_Nm_per_rad", "damping_Nms_per_rad", "alpha", "frequency_hz",
                          "damping_ratio", "fit_rms_m"})
        CHECK(j.at(k).is_number());
    CHECK(j.at("ringing").at("damping_ratio").get<double>() >= 0.05);
    CHECK(j.at("frequency_hz").get<double>() > 1.0);
    fs::remove_all(d);
}
