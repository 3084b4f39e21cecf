// What watches a run's ticks, one job each (RunRecorder calls them in a fixed order):
//   - CsvRows: trajectory.csv's rows, every log_every-th tick, by the column table;
//   - StopRules: the run's wall limit and SIGINT / SIGTERM;
//   - FallRule: the verdict "fell" (docs/architecture.md);
//   - TrackingStats: each joint's errors, desired range, valve roughness and k4 fits, the blends'
//     crossings, the pelvis's range, the feet's slip and the ZMP's range over the motion phase;
//   - EstimatorErrors: the base-state estimate against the truth;
//   - WalkingObserver: the walk's figures (run/walking_metrics.h);
//   - ZmpTrace: the measured ZMP y of an annotated motion, for its step report.
// Each writes into the run's summary; none steers the simulation but through RunRecorder's
// verdict to stop.
#pragma once

#include "hydroleg/io/row_sink.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/trajectory_columns.h"
#include "hydroleg/run/walking_metrics.h"
#include "hydroleg/sim/controller_handler.h"

#include <chrono>
#include <optional>
#include <vector>

namespace hydroleg {

/// The CSV rows, every log_every-th tick, into the file and/or a TrajectoryTable in memory (either
/// may be null). A failed write stops the run with the error in the summary; the rows before it
/// stay whole.
class CsvRows {
public:
    CsvRows(RowSink* csv, TrajectoryTable* table, std::vector<const TrajectoryColumn*> columns, long log_every,
            RunSummary& summary);
    /// False when the row could not be written.
    bool onTick(const TickSample& s);
    /// Hands the buffered rows to the file; false when that failed.
    bool flush();

private:
    RowSink* csv_;
    TrajectoryTable* table_;
    std::vector<const TrajectoryColumn*> columns_;
    long log_every_;
    long ticks_ = 0;
    RunSummary& summary_;
    std::vector<double> row_;
};

/// The wall limit (RunOptions::wall_limit_s, 0: none) and a SIGINT or SIGTERM: either ends the
/// run at this tick, with the reason in the summary.
class StopRules {
public:
    StopRules(double wall_limit_s, RunSummary& summary);
    /// True when the run is to stop at this tick.
    bool stopNow();

private:
    double wall_limit_s_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    RunSummary& summary_;
};

/// A trial ends with the verdict "fell" when any tracking error passes 0.3 rad (motion phase),
/// or, on the ground, the pelvis drops more than 0.15 m below its start or a link other than a
/// foot (a corner of its box) touches the ground. The first reason found is kept.
class FallRule {
public:
    static constexpr double kTrackingErrorRad = 0.3;
    static constexpr double kPelvisDropM = 0.15;
    FallRule(bool ground, double settle_s, RunSummary& summary);
    /// False once the robot has fallen (at this tick).
    bool onTick(const TickSample& s, bool first_tick);

private:
    bool ground_;
    double settle_s_;
    double pelvis_start_z_ = 0;  ///< the pelvis's height over the floor under it at the start [m]
    RunSummary& summary_;
};

/// The tracking statistics over the motion phase.
class TrackingStats {
public:
    TrackingStats(double settle_s, double boundary_fraction, RunSummary& summary);
    void onTick(const TickSample& s);

private:
    double settle_s_, boundary_fraction_;
    long motion_ticks_ = 0;
    RunSummary& summary_;
};

/// The base-state estimate's errors against the truth over the motion phase (ground runs).
class EstimatorErrors {
public:
    EstimatorErrors(double settle_s, RunSummary& summary) : settle_s_(settle_s), summary_(summary) {}
    void onTick(const TickSample& s);

private:
    double settle_s_;
    RunSummary& summary_;
};

/// The walk's landings, advance, ZMP margin, slip and stance errors over the motion phase.
class WalkingObserver {
public:
    WalkingObserver(const RobotModel& model, double settle_s, RunSummary& summary);
    void onTick(const TickSample& s);
    /// Hands the walk's figures to the summary (once the run has ended, however it ended).
    void finish();

private:
    WalkingMetrics metrics_;
    double settle_s_;
    RunSummary& summary_;
};

/// The measured ZMP y against motion time, from the motion's start (annotated motions).
class ZmpTrace {
public:
    explicit ZmpTrace(double settle_s) : settle_s_(settle_s) {}
    void onTick(const TickSample& s);
    std::vector<double> t, zmp_y;

private:
    double settle_s_;
};

/// Where a run's recorder writes and what it watches for, beside the scenario.
struct RecorderSetup {
    RowSink* csv = nullptr;           ///< the trajectory's file (none without a run folder)
    TrajectoryTable* table = nullptr;  ///< the trajectory in memory (RunOptions::table), or none
    RunShape shape;                   ///< which column groups the rows have, and a ground run's rules
    double boundary_fraction = 0.8;   ///< the scheduler's (TrackingStats' crossings)
    double wall_limit_s = 0;          ///< RunOptions::wall_limit_s
};

/// A run's observers in their order: the divergence check (the rows so far flushed, then
/// SimulationDiverged), the CSV row, the stop rules, then the tick counts and the verdict and
/// statistics. The run goes on while this returns true. `plant` is the simulated robot's model
/// (the walk's figures take its soles).
class RunRecorder final : public TickObserver {
public:
    RunRecorder(const Scenario& sc, const RobotModel& plant, const RecorderSetup& setup, RunSummary& summary);
    bool onTick(const TickSample& s) override;
    /// The end of the run: the walk's figures to the summary.
    void finish();
    const ZmpTrace* zmpTrace() const { return zmp_ ? &*zmp_ : nullptr; }

private:
    RunSummary& summary_;
    std::optional<CsvRows> csv_;
    StopRules stop_;
    FallRule fall_;
    TrackingStats tracking_;
    EstimatorErrors estimator_;
    std::optional<WalkingObserver> walking_;
    std::optional<ZmpTrace> zmp_;
};

}  // namespace hydroleg
