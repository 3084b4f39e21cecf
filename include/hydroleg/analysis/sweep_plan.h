// A sweep handed to the engines clusters already run. `hydroleg sweep ... --plan DIR` writes
//   DIR/cells/NNNN_<scenario>.yaml  each cell's resolved scenario (sweep.h)
//   DIR/jobs.txt                    one shell command per cell (`hydroleg run` of that file into
//                                   DIR/runs/NNNN), runnable as is by GNU parallel
//   DIR/slurm.sbatch                a Slurm array job: task i runs line i + 1 of jobs.txt
//   DIR/plan.json                   what --collect reads back
// and `hydroleg sweep --collect DIR` reads every finished run's summary.json into the same
// sweep.json and table as the in-process sweep. Paths inside the commands are absolute (the
// hydroleg binary, DIR), so the plan works from any working directory of a shared file system.
#pragma once

#include "hydroleg/analysis/sweep.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

struct SweepPlanOptions {
    std::string hydroleg;              ///< the binary the jobs run (absolute)
    std::optional<double> duration_s;  ///< --duration for every run, else each scenario's
    nlohmann::json monte_carlo;        ///< a Monte Carlo sweep's samples, seed and --vary arguments (else null)
    nlohmann::json push_recovery;      ///< a push-recovery plan's options (else null)
};

/// The shell command of one cell: cd DIR, `hydroleg run` its file into runs/NNNN, log beside it.
std::string sweepJobCommand(const std::string& dir, const SweepPlanCell& cell, const SweepPlanOptions& opts);

/// Writes jobs.txt, slurm.sbatch and plan.json into `dir` (the cells are already in dir/cells),
/// and empties dir/runs. `dir` must be absolute.
void writeSweepPlan(const std::string& dir, const std::vector<SweepPlanCell>& cells, const SweepPlanOptions& opts);

/// Prepares `dir` for a new plan: creates it, or clears the cells/, runs/ and slurm/ of an
/// earlier plan there. Refuses (InputError) a folder that holds anything else.
void prepareSweepPlanDir(const std::string& dir);

struct CollectedSweep {
    std::vector<SweepCell> cells;        ///< every cell; the missing ones not run
    std::vector<std::size_t> missing;    ///< indices without a finished summary.json
    std::vector<std::string> why;        ///< per missing cell: no summary yet, interrupted, the log's last line
    nlohmann::json monte_carlo;          ///< the plan's Monte Carlo block (null for a grid)
    nlohmann::json push_recovery;        ///< a push-recovery plan's options (null otherwise)
};

/// Reads plan.json and each cell's runs/NNNN/summary.json. Throws InputError if `dir` is not a plan.
CollectedSweep collectSweepPlan(const std::string& dir);

/// How to rerun only the missing cells: a GNU parallel line and an sbatch line.
std::string rerunAdvice(const std::string& dir, const std::vector<std::size_t>& missing);

}  // namespace hydroleg
