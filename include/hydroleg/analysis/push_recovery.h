// `hydroleg push-recovery`: the largest pelvis push a scenario survives, per direction and time.
// Each probe is the scenario with one more push (disturbance/push.h) — horizontal, on the pelvis
// origin, `duration_s` long — run as `hydroleg run` runs it, to the scenario's end (or
// `horizon_s` after the push); it survives if it neither falls nor diverges. The impulse is found by bisection on that outcome,
// taken to be monotone: doubling from `first_Ns` until a fall brackets it, then halving the
// bracket to `tolerance` of its upper end. The (direction, time) points run in parallel on the
// sweep's threads.
#pragma once

#include "hydroleg/analysis/sweep.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hydroleg {

struct Bisection {
    double survived = 0;      ///< the largest value probed that survived [N·s]
    double fell = 0;          ///< the smallest that fell (0: none up to the maximum)
    bool bracketed = false;   ///< a fall was found below the maximum
    std::vector<std::pair<double, bool>> probes;  ///< every value probed and whether it survived
};

/// The threshold of a survive/fall outcome, monotone in x ≥ 0: probes `first`, doubles until a
/// fall or `max` (probed last), then bisects until fell − survived ≤ rel_tol·fell (or ≤ rel_tol·first,
/// for a threshold near 0). Stops early
/// when `stop()` says so (an interrupt), with what it has.
Bisection bisectSurvival(const std::function<bool(double)>& survives, double first, double max, double rel_tol,
                         const std::function<bool()>& stop = [] { return false; });

struct PushRecoveryOptions {
    int directions = 8;            ///< headings evenly spaced from 0° (world +x) towards +y
    std::vector<double> at_s;      ///< run times of the push (default: the middle of the motion)
    double duration_s = 0.1;       ///< each push's duration [s]
    double first_Ns = 20, max_Ns = 400;  ///< the first probe and the largest impulse tried [N·s]
    double tolerance = 0.02;       ///< the bracket's relative width at the end
    /// How long after the push a probe runs; 0: to the scenario's end. A walk can fall long after
    /// it caught a push: with 3 s, the tilt walk's fall 3.16 s after one counted as survived [s]
    double horizon_s = 0;
    int threads = 2;
    bool progress = true;
};

/// Where a probe pushed at at_s ends: the scenario's end, or horizon_s after the push if sooner [s].
double probeEnd(double scenario_duration_s, double at_s, const PushRecoveryOptions& o);

struct PushRecoveryPoint {
    double heading_deg = 0, at_s = 0;
    Bisection result;
};

/// Every (direction, time) point's bisection. InputError if the scenario is not on the ground, or
/// already falls without a push.
std::vector<PushRecoveryPoint> pushRecovery(const Scenario& sc, const ModelFile& model, const PushRecoveryOptions& o);

/// push_recovery.json: the options and each point (heading, time, largest survived and smallest
/// fallen impulse, the probes).
nlohmann::json pushRecoveryJson(const Scenario& sc, const PushRecoveryOptions& o,
                                const std::vector<PushRecoveryPoint>& points);

/// The probes as a plan for GNU parallel or Slurm (sweep_plan.h) instead of a bisection: for each
/// (heading, time) the impulses max·i/grid, i = 1 … grid, each a cell file (the scenario with the
/// push appended and its duration cut to the horizon) in `dir`/cells. `dir` must be absolute.
std::vector<SweepPlanCell> planPushRecovery(const std::string& scenario_path, const Scenario& sc,
                                            const PushRecoveryOptions& o, int grid, const std::string& dir);

/// A collected plan's cells (sweep_plan.h collectSweepPlan) as points: per (heading, time) the
/// largest impulse that stood below the smallest that fell (the outcome taken as monotone), the
/// grid's probes recorded. Cells not run are left out of their point.
std::vector<PushRecoveryPoint> pushRecoveryFromCells(const std::vector<SweepCell>& cells);

/// The table: one row per heading, one column per time, the largest survived impulse [N·s].
std::string pushRecoveryTable(const std::vector<PushRecoveryPoint>& points, const PushRecoveryOptions& o);

}  // namespace hydroleg
