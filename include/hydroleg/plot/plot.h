// `hydroleg plot RUN_DIR`: the paper's figures from a run's trajectory.csv, drawn by gnuplot
// (Debian's gnuplot, pngcairo terminal) into PNGs next to the run:
//   fig_joints_left.png, fig_joints_right.png — desired vs actual angle of every joint of a leg
//     with the error magnified ×10 (Figs. 7–9);
//   fig_zmp.png — the measured ZMP y with the three gain-switching boundaries, and each leg's
//     gain blend (Fig. 9, lower panel), for runs on the ground;
//   fig_errors.png — max and mean tracking error per joint next to the paper's Table III/IV.
// summary.json, when present, adds the motion's start, the boundaries and the paper's table;
// without it the figures use the whole CSV (and boundaries inferred from the blends).
// The gnuplot script and its data stay in RUN_DIR/plots/ for a researcher to restyle.
#pragma once

#include "hydroleg/io/csv_table.h"

#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

struct JointError {
    std::string joint;
    double max_abs = 0, mean_abs = 0;  ///< over t ≥ settle_s [rad]
    std::optional<double> paper_max, paper_mean;
};

/// Joints present in the CSV (columns <name>_des and <name>_pos), in column order.
std::vector<std::string> csvJoints(const CsvTable& csv);

/// |θd − θ| statistics per joint over rows with time ≥ settle_s.
std::vector<JointError> trackingErrors(const CsvTable& csv, double settle_s);

/// The scheduler's outer boundary 0.8·D from rows where a blend is strictly between 0 and ±1
/// (blend = y / (0.8·D) there), or nullopt when the blends never leave −1, 0, +1.
std::optional<double> inferZmpBoundary(const CsvTable& csv);

/// Writes the figures; returns the PNG paths. InputError for a missing or malformed run,
/// std::runtime_error (with how to install it) when gnuplot is missing or fails.
std::vector<std::string> plotRun(const std::string& run_dir);

}  // namespace hydroleg
