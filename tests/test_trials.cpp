// The shipped trials as regression tests: every scenario in scenarios/ run full length, each of
// its published figures (tests/published.yaml: worst errors, verdicts, ZMP range, blend
// crossings, the walks' touchdowns, distance, stance errors, ZMP share and slip, ZMP control's
// steps) held to a few percent; and the integrator claim (README, docs/performance.md) as a test:
// every trial's worst max and mean under our Heun at 1e-2 within 1 % of Runge–Kutta–Merson at 1e-6.
// `make test-sanitize` sets HYDROLEG_TEST_TRIAL_SECONDS: its convergence runs then cover each
// trial's settle phase and that many seconds of its motion only (the whole trials run in `make test`).
#include "test_files.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/sim/scenario.h"

#include "approx.h"
#include "published_figures.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>

using namespace hydroleg;

namespace {

using hydroleg::test::kSource;

RunSummary runTrial(const std::string& name, bool reference_integrator, double max_seconds = 0) {
    Scenario sc = loadScenario(kSource + "/scenarios/" + name + ".yaml");
    sc.output.render.enabled = false;
    if (reference_integrator) {
        sc.integrator.type = IntegratorType::RungeKuttaMerson;
        sc.integrator.accuracy = 1e-6;
    }
    RunOptions o;
    o.progress = false;
    if (max_seconds > 0) o.duration_override = std::min(sc.settle_s + max_seconds, sc.duration_s);
    return runScenario(sc, loadModelFile(sc.model_file), o);
}

/// HYDROLEG_TEST_TRIAL_SECONDS of motion, or 0 (the whole trial).
double convergenceSeconds() {
    const char* s = std::getenv("HYDROLEG_TEST_TRIAL_SECONDS");
    return s ? std::atof(s) : 0.0;
}

void checkPublished(const std::string& name) {
    const YAML::Node file = YAML::LoadFile(kSource + "/tests/published.yaml");
    const double tol = file["tolerance"].as<double>();
    const YAML::Node figures = file["trials"][name];
    REQUIRE_MESSAGE(figures.IsMap(), name << " has no figures in tests/published.yaml (scripts/update-published.py)");
    const nlohmann::json j = summaryJson(runTrial(name, false));
    CHECK_FALSE(j.at("diverged").get<bool>());
    test::checkFigures(name, figures, j, tol);
}

/// Heun at 1e-2 (every scenario's) against Runge–Kutta–Merson at 1e-6: the worst joint's max and
/// mean within 1 % (observed ≤ 0.6 %, docs/performance.md), and a fall at the same time.
void checkConvergence(const std::string& name) {
    const double seconds = convergenceSeconds();
    const RunSummary shipped = runTrial(name, false, seconds), reference = runTrial(name, true, seconds);
    CHECK(shipped.integrator == "heun");
    if (seconds == 0) CHECK(reference.steps > shipped.steps);  // over a few seconds the two can be level
    CHECK_REL(shipped.worst().max_rad, reference.worst().max_rad, 0.01);
    CHECK_REL(shipped.worst().mean_rad, reference.worst().mean_rad, 0.01);
    CHECK(shipped.fell == reference.fell);
    if (shipped.fell && reference.fell) CHECK_REL(*shipped.fall_time_s, *reference.fall_time_s, 0.01);
}

}  // namespace

#define HYDROLEG_TRIAL(name)                                                                              \
    TEST_CASE("shipped trial " name ": its published figures") { checkPublished(name); }                  \
    TEST_CASE("shipped trial " name ": Heun at 1e-2 within 1 % of RK-Merson at 1e-6") { checkConvergence(name); }

HYDROLEG_TRIAL("in_air_walking")
HYDROLEG_TRIAL("in_air_walking_paper_gains")
HYDROLEG_TRIAL("up_down")
HYDROLEG_TRIAL("side_to_side_switching")
HYDROLEG_TRIAL("side_to_side_fixed")
HYDROLEG_TRIAL("side_to_side_switching_soft_ground")
HYDROLEG_TRIAL("side_to_side_fixed_soft_ground")
HYDROLEG_TRIAL("side_to_side_switching_fast")
HYDROLEG_TRIAL("side_to_side_switching_slow")
HYDROLEG_TRIAL("side_to_side_switching_lossless_soles")
HYDROLEG_TRIAL("side_to_side_double_support")
HYDROLEG_TRIAL("zmp_identify")
HYDROLEG_TRIAL("zmp_identify_fixed_gains")
HYDROLEG_TRIAL("zmp_identify_lossless_soles")
HYDROLEG_TRIAL("zmp_control")
HYDROLEG_TRIAL("zmp_control_fixed_gains")
HYDROLEG_TRIAL("walking_ground")
HYDROLEG_TRIAL("walking_ground_fixed")
HYDROLEG_TRIAL("walking_ground_eq5")
HYDROLEG_TRIAL("walking_ground_eq5_fixed")
HYDROLEG_TRIAL("walking_adaptive")
HYDROLEG_TRIAL("walking_sidestep")
HYDROLEG_TRIAL("walking_turn")
HYDROLEG_TRIAL("walking_turn_arc")
// the adaptive walk with its swing leg undoing the pelvis's tilt (docs/robustness.md): its figures
// only (the integrator's accuracy is held on walking_adaptive, the same walk but for two keys)
TEST_CASE("shipped trial walking_adaptive_tilt: its published figures") { checkPublished("walking_adaptive_tilt"); }

// the MIMO trials (issue 24): their published figures (docs/trials.md), not the integrator claim
#define HYDROLEG_MIMO_TRIAL(name) \
    TEST_CASE("shipped trial mimo/" name ": its published figures") { checkPublished("mimo/" name); }
HYDROLEG_MIMO_TRIAL("in_air_walking")
HYDROLEG_MIMO_TRIAL("up_down")
HYDROLEG_MIMO_TRIAL("side_to_side_switching")
HYDROLEG_MIMO_TRIAL("zmp_control")
HYDROLEG_MIMO_TRIAL("walking_ground")

#define HYDROLEG_ROBUSTNESS_TRIAL(name) \
    TEST_CASE("shipped trial robustness/" name ": its published figures") { checkPublished("robustness/" name); }
HYDROLEG_ROBUSTNESS_TRIAL("walk_push_lateral")
HYDROLEG_ROBUSTNESS_TRIAL("walk_step_down")
HYDROLEG_ROBUSTNESS_TRIAL("walk_step_up")
HYDROLEG_ROBUSTNESS_TRIAL("walk_slope")
HYDROLEG_ROBUSTNESS_TRIAL("walk_push_stance")
HYDROLEG_ROBUSTNESS_TRIAL("walk_push_forward")
HYDROLEG_ROBUSTNESS_TRIAL("walk_push_backward")
HYDROLEG_ROBUSTNESS_TRIAL("walk_step_down_3cm")
HYDROLEG_ROBUSTNESS_TRIAL("walk_step_up_3cm")
HYDROLEG_ROBUSTNESS_TRIAL("walk_slope_5_up")
HYDROLEG_ROBUSTNESS_TRIAL("walk_slope_5_down")
HYDROLEG_ROBUSTNESS_TRIAL("side_to_side_mismatch")
HYDROLEG_ROBUSTNESS_TRIAL("standing_switching")
HYDROLEG_ROBUSTNESS_TRIAL("standing_fixed")
HYDROLEG_ROBUSTNESS_TRIAL("standing_mimo")
HYDROLEG_ROBUSTNESS_TRIAL("standing_push_switching")
HYDROLEG_ROBUSTNESS_TRIAL("standing_push_fixed")
HYDROLEG_ROBUSTNESS_TRIAL("walk_uneven")

// the adaptive twins of every disturbed walk (motion.footsteps: adaptive, docs/robustness.md)
#define HYDROLEG_ADAPTIVE_TRIAL(name)                                   \
    TEST_CASE("shipped trial robustness/adaptive/" name ": its published figures") { \
        checkPublished("robustness/adaptive/" name);                    \
    }
HYDROLEG_ADAPTIVE_TRIAL("walk_push_lateral")
HYDROLEG_ADAPTIVE_TRIAL("walk_push_stance")
HYDROLEG_ADAPTIVE_TRIAL("walk_push_forward")
HYDROLEG_ADAPTIVE_TRIAL("walk_push_backward")
HYDROLEG_ADAPTIVE_TRIAL("walk_step_down")
HYDROLEG_ADAPTIVE_TRIAL("walk_step_up")
HYDROLEG_ADAPTIVE_TRIAL("walk_step_down_3cm")
HYDROLEG_ADAPTIVE_TRIAL("walk_step_up_3cm")
HYDROLEG_ADAPTIVE_TRIAL("walk_slope")
HYDROLEG_ADAPTIVE_TRIAL("walk_slope_5_up")
HYDROLEG_ADAPTIVE_TRIAL("walk_slope_5_down")
HYDROLEG_ADAPTIVE_TRIAL("walk_uneven")

// the classic hydraulic servo baseline (controller.type pid, docs/trials.md)
#define HYDROLEG_PID_TRIAL(name) \
    TEST_CASE("shipped trial pid/" name ": its published figures") { checkPublished("pid/" name); }
HYDROLEG_PID_TRIAL("in_air_walking")
HYDROLEG_PID_TRIAL("side_to_side")

// the trials with the robot's sensors (sensors: {preset: realistic}, docs/sensors.md): their
// published figures, falls included
#define HYDROLEG_REALISTIC_TRIAL(name) \
    TEST_CASE("shipped trial realistic/" name ": its published figures") { checkPublished("realistic/" name); }
HYDROLEG_REALISTIC_TRIAL("in_air_walking")
HYDROLEG_REALISTIC_TRIAL("in_air_walking_paper_gains")
HYDROLEG_REALISTIC_TRIAL("side_to_side_double_support")
HYDROLEG_REALISTIC_TRIAL("side_to_side_fixed")
HYDROLEG_REALISTIC_TRIAL("side_to_side_fixed_soft_ground")
HYDROLEG_REALISTIC_TRIAL("side_to_side_switching")
HYDROLEG_REALISTIC_TRIAL("side_to_side_switching_fast")
HYDROLEG_REALISTIC_TRIAL("side_to_side_switching_lossless_soles")
HYDROLEG_REALISTIC_TRIAL("side_to_side_switching_slow")
HYDROLEG_REALISTIC_TRIAL("side_to_side_switching_soft_ground")
HYDROLEG_REALISTIC_TRIAL("up_down")
HYDROLEG_REALISTIC_TRIAL("walking_adaptive")
HYDROLEG_REALISTIC_TRIAL("walking_ground")
HYDROLEG_REALISTIC_TRIAL("walking_ground_eq5")
HYDROLEG_REALISTIC_TRIAL("walking_ground_eq5_fixed")
HYDROLEG_REALISTIC_TRIAL("walking_ground_fixed")
HYDROLEG_REALISTIC_TRIAL("zmp_control")
HYDROLEG_REALISTIC_TRIAL("zmp_control_fixed_gains")
HYDROLEG_REALISTIC_TRIAL("zmp_identify")
HYDROLEG_REALISTIC_TRIAL("zmp_identify_fixed_gains")
HYDROLEG_REALISTIC_TRIAL("zmp_identify_lossless_soles")

namespace {
/// A realistic trial (integrator.error_states: multibody, docs/sensors.md's Speed) against
/// Runge–Kutta–Merson at 1e-6, whose step control measures every state. The means within 1 %
/// (observed ≤ 0.22 %); the worst max within 2 % in the air (observed 0.21 %) and 5 % on the
/// ground, where it is one noise-driven extreme: the reference itself moves 5.5 % from 1e-6 to
/// 1e-7 side to side; observed 1.6 % side to side and 3.3 % walking, where Heun measuring every
/// state is 6.1 % and 8.6 % away.
void checkRealisticConvergence(const std::string& name, double max_tolerance) {
    const RunSummary shipped = runTrial("realistic/" + name, false), reference = runTrial("realistic/" + name, true);
    CHECK(shipped.error_states == "multibody");
    CHECK(reference.steps > shipped.steps);
    CHECK_REL(shipped.worst().max_rad, reference.worst().max_rad, max_tolerance);
    CHECK_REL(shipped.worst().mean_rad, reference.worst().mean_rad, 0.01);
    CHECK(shipped.fell == reference.fell);
}
}  // namespace

TEST_CASE("realistic convergence: in_air_walking, error_states multibody against RK-Merson at 1e-6") {
    checkRealisticConvergence("in_air_walking", 0.02);
}
TEST_CASE("realistic convergence: side_to_side_switching, error_states multibody against RK-Merson at 1e-6") {
    checkRealisticConvergence("side_to_side_switching", 0.05);
}
TEST_CASE("realistic convergence: walking_ground, error_states multibody against RK-Merson at 1e-6") {
    checkRealisticConvergence("walking_ground", 0.05);
}

namespace {
/// How many scenario files `folder` (under scenarios/) holds, each checked to be a trial of
/// published.yaml under `prefix` + its stem.
int publishedIn(const YAML::Node& trials, const std::string& folder, const std::string& prefix) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(kSource + "/scenarios" + folder)) {
        if (e.path().extension() != ".yaml") continue;
        INFO(e.path().string());
        CHECK(trials[prefix + e.path().stem().string()].IsMap());
        ++n;
    }
    return n;
}
}  // namespace

TEST_CASE("every scenario in scenarios/, scenarios/mimo/, scenarios/robustness/ (adaptive/ too), scenarios/pid/ and scenarios/realistic/ is a shipped trial here and in tests/published.yaml") {
    const YAML::Node trials = YAML::LoadFile(kSource + "/tests/published.yaml")["trials"];
    CHECK(publishedIn(trials, "", "") == 25);  // the HYDROLEG_TRIAL list above and walking_adaptive_tilt; a new scenario adds a line there
    CHECK(publishedIn(trials, "/mimo", "mimo/") == 5);  // the HYDROLEG_MIMO_TRIAL list
    CHECK(publishedIn(trials, "/robustness", "robustness/") == 18);  // the HYDROLEG_ROBUSTNESS_TRIAL list
    CHECK(publishedIn(trials, "/robustness/adaptive", "robustness/adaptive/") == 12);  // HYDROLEG_ADAPTIVE_TRIAL
    CHECK(publishedIn(trials, "/pid", "pid/") == 2);  // the HYDROLEG_PID_TRIAL list
    CHECK(publishedIn(trials, "/realistic", "realistic/") == 21);  // the HYDROLEG_REALISTIC_TRIAL list
    CHECK(trials.size() == 83);
}

TEST_CASE("in the air against Table III joint by joint (README): every row met but the knees' mean, missed by 36-43 %") {
    // models/paper_results.yaml's Table III gives the left leg; the right leg is held to the same
    // rows. Measured: the knees' mean 0.0019 (left) and 0.0020 (right) against 0.0014; everything
    // else within its row (the nearest, the right hip pitch's mean, 0.0024 against 0.0025)
    const YAML::Node rows = YAML::LoadFile(kSource + "/models/paper_results.yaml")["table_iii"]["joints"];
    const nlohmann::json j = summaryJson(runTrial("in_air_walking", false));
    int met = 0, missed = 0;
    for (const std::string& name : jointNames()) {
        const std::string row = "l" + name.substr(1);  // the left leg's row for either leg
        CAPTURE(name);
        const double max = j.at("joints").at(name).at("max_abs_error_rad").get<double>();
        const double mean = j.at("joints").at(name).at("mean_abs_error_rad").get<double>();
        CHECK(max <= rows[row]["max"].as<double>());
        const double paper_mean = rows[row]["mean"].as<double>();
        if (name.find("knee") != std::string::npos) {
            CHECK(mean > 1.3 * paper_mean);  // missed, as README says
            CHECK(mean < 1.5 * paper_mean);
            ++missed;
        } else {
            CHECK(mean <= paper_mean);
            ++met;
        }
    }
    CHECK(met == 12);
    CHECK(missed == 2);
}
