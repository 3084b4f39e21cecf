// The amplitude × frequency table of pelvis-motion trials (issue 3's "variants"): every scenario
// given — say the switching and the fixed-gain side-to-side files — run at every peak-to-peak and
// frequency, the runs spread over threads, each cell summarized as the run table does.
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

struct SweepOptions {
    std::vector<double> peak_to_peak_m{0.08, 0.12};
    std::vector<double> frequency_hz{0.3, 0.5, 0.7};
    std::optional<double> duration_s;  ///< default: each scenario's
    int threads = 2;
    bool progress = true;
};

struct SweepCell {
    std::string scenario;
    double peak_to_peak_m = 0, frequency_hz = 0;
    bool fell = false;
    std::optional<double> fall_time_s;
    bool diverged = false;       ///< the integration failed (a Simbody error or a non-finite state)
    bool not_run = false;        ///< a SIGINT / SIGTERM came before the cell finished
    std::string diverge_reason;
    double worst_max_rad = 0, worst_mean_rad = 0;
    std::string worst_max_joint, worst_mean_joint;
    std::optional<double> zmp_y_min_m, zmp_y_max_m;
    double pelvis_peak_to_peak_m = 0;  ///< measured, along the motion (z up-down, y side to side)
    double foot_slip_m = 0;            ///< the larger of the two feet's
    double real_time_factor = 0;
};

/// Throws InputError unless the scenario's motion is up_down or side_to_side.
void checkSweepable(const Scenario& sc);

/// Runs every (scenario, peak to peak, frequency); cells in that order (scenario outermost).
/// Throws InputError for a scenario whose motion is not up_down or side_to_side.
std::vector<SweepCell> runSweep(const std::vector<Scenario>& scenarios, const SweepOptions& opts);

nlohmann::json sweepJson(const std::vector<SweepCell>& cells);

/// The table: one row per (peak to peak, frequency), one column per scenario, each cell
/// "max / mean (ZMP min … max)" or "fell at t s".
std::string sweepTable(const std::vector<SweepCell>& cells);

}  // namespace hydroleg
