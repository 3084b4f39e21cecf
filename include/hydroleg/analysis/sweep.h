// Sweeps: every scenario given run at every combination of values of any scenario keys
// (`--set KEY=V1,V2,...`, `KEY=START:STOP:N`; `--peak-to-peak` and `--frequencies` are the keys
// motion.peak_to_peak_m and motion.frequency_hz). Each cell is a resolved scenario file — the
// scenario with those values written in and its model path made absolute — checked by the
// strict loader before anything runs, and run exactly as `hydroleg run` runs that file: in
// process, spread over threads, or as a plan of jobs for GNU parallel or a Slurm array
// (sweep_plan.h). A cell's result is read from the run's summary.json either way, so the two
// give the same sweep.json.
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hydroleg {

/// One swept key and its values, as YAML scalar text.
struct SweepAxis {
    std::string key;
    std::vector<std::string> values;
};

/// Parses "KEY=V1,V2,..." or "KEY=START:STOP:N" (N ≥ 2 evenly spaced values, ends included,
/// written with 10 significant digits), or linked keys that move together, one axis:
/// "KEY1|KEY2=V1|W1,V2|W2,..." (a walk's period with the duration it needs). Throws InputError
/// naming the argument.
SweepAxis parseSweepAxis(const std::string& arg);

/// The text without its leading and trailing spaces and tabs.
std::string trimmed(const std::string& s);

/// "a|b" → {"a", "b"} (trimmed); a plain key or value → itself alone.
std::vector<std::string> splitLinked(const std::string& text);

/// The axes of numbers, e.g. {"motion.frequency_hz", {0.3, 0.5}}.
SweepAxis numberAxis(const std::string& key, const std::vector<double>& values);

using KeyValues = std::vector<std::pair<std::string, std::string>>;  ///< key → YAML value, in axis order

/// One Monte Carlo sample (analysis/monte_carlo.h): its drawn values and its seed.
struct SweepSample {
    KeyValues set;
    std::uint64_t seed = 0;
};

/// One cell of a sweep: which scenario, with which values, in which resolved file.
struct SweepPlanCell {
    std::size_t index = 0;
    std::string source;  ///< the scenario file as given
    KeyValues set;
    std::optional<std::size_t> sample;  ///< Monte Carlo: which sample, and its seed
    std::optional<std::uint64_t> seed;
    std::string file;    ///< the resolved scenario file
    Scenario scenario;   ///< that file, loaded
};

/// The scenario file's YAML with `set` written in and `model` made absolute (resolved against
/// the scenario's folder). Throws InputError for an unreadable file or an unsettable key.
std::string resolvedScenarioYaml(const std::string& scenario_path, const KeyValues& set);

/// Writes one resolved file per (scenario × cartesian product of the axes) into `cells_dir`
/// (cells/NNNN_<name>.yaml; scenario outermost, the last axis fastest) and loads each with the
/// strict loader; a bad key or value is an InputError naming the cell and its values. With no
/// axes each scenario is one cell. With `samples` (Monte Carlo) every grid point is run once per
/// sample, its values after the axes' (the sample fastest).
std::vector<SweepPlanCell> planSweepCells(const std::vector<std::string>& scenario_paths,
                                          const std::vector<SweepAxis>& axes, const std::string& cells_dir,
                                          const std::vector<SweepSample>& samples = {});

/// Throws InputError unless the scenario's motion is up_down or side_to_side.
void checkSweepable(const Scenario& sc);

struct SweepCell {
    std::size_t index = 0;
    std::string scenario;
    KeyValues set;
    std::optional<std::size_t> sample;  ///< Monte Carlo cells: the sample and its seed
    std::optional<std::uint64_t> seed;
    std::optional<double> peak_to_peak_m, frequency_hz;  ///< pelvis motions only
    bool fell = false;
    std::optional<double> fall_time_s;
    bool diverged = false;       ///< the integration failed (a Simbody error or a non-finite state)
    bool not_run = false;        ///< not finished: interrupted, or (collected) no summary yet
    std::string diverge_reason;
    double worst_max_rad = 0, worst_mean_rad = 0;
    std::string worst_max_joint, worst_mean_joint;
    std::optional<double> zmp_y_min_m, zmp_y_max_m;
    std::optional<double> pelvis_peak_to_peak_m;  ///< pelvis motions: measured along the motion
    double foot_slip_m = 0;                       ///< the larger of the two feet's
    double real_time_factor = 0;
    std::string error;           ///< the run itself failed (bad input found at a tick): the reason
    bool bad_input = false;      ///< that failure was bad input (the sweep exits 2, else 1)
    nlohmann::json walking;      ///< summary.json's "walking" block (ground walks), null otherwise
};

/// A cell's result from its run's summary.json (the keys summaryJson writes). A summary that
/// says interrupted gives a not-run cell.
SweepCell sweepCellFromSummary(const SweepPlanCell& cell, const nlohmann::json& summary);
/// A cell that has no result (yet).
SweepCell notRunCell(const SweepPlanCell& cell);

struct SweepRunOptions {
    std::optional<double> duration_s;  ///< default: each scenario's
    int threads = 2;
    bool progress = true;
    /// Non-empty: each cell's run folder (trajectory.csv, summary.json, the replay's record) is
    /// kept under this folder as runs/NNNN, as a plan's are (`sweep --keep-runs`).
    std::string keep_runs_dir;
};

/// runs/NNNN, the folder a plan's (or a kept) run of cells/NNNN_<scenario>.yaml goes to.
std::string sweepRunFolder(const SweepPlanCell& cell);

/// Runs every cell in process (frames off, as `--no-render`), spread over threads. A SIGINT or
/// SIGTERM leaves the cells not finished marked not run; a cell whose run throws is marked not
/// run with its `error`, and the others still run.
std::vector<SweepCell> runSweep(const std::vector<SweepPlanCell>& cells, const SweepRunOptions& opts);

/// {"cells": [...]}: each cell's keys plus "set": {key: value} (values as in the YAML).
nlohmann::json sweepJson(const std::vector<SweepCell>& cells);

/// The table: one row per combination of values, one column per scenario, each cell
/// "max / mean (ZMP min … max)", "fell at t s", "diverged" or "not run".
std::string sweepTable(const std::vector<SweepCell>& cells);

}  // namespace hydroleg
