// One run of a scenario: build the robot, start it in its settled posture, integrate with the
// controller ticking, stream trajectory.csv, and gather what summary.json and the table report.
#pragma once

#include "hydroleg/control/controller_registry.h"
#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/motion/zmp_motion.h"
#include "hydroleg/run/smoothness.h"
#include "hydroleg/run/trajectory_columns.h"
#include "hydroleg/run/walking_metrics.h"

#include <Simbody.h>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

/// Tracking statistics of one joint over the motion phase (t ≥ settle_s).
struct JointStats {
    double max_abs_error = 0, sum_abs_error = 0;
    long samples = 0;
    double des_min = 0, des_max = 0;  ///< range of the desired angle [rad]
    /// k4 fit per mode (low, middle, high): with x = w·θd/k1 — w the mode's share of the
    /// leg's blend, k1 the blended k1 applied — e ≈ e0 − x·Δk4 (eq. (5)'s quasi-static split, docs/architecture.md),
    /// so the least-squares correction of that mode's k4 is Σe·x / Σx² (e = θd − θ).
    std::array<double, 3> k4_fit_ex{}, k4_fit_xx{};
    double sum_du = 0, sum_d2u = 0;  ///< Σ|Δu|, Σ|Δ²u| over ticks (valve chatter measure)
    double u_prev = 0, u_prev2 = 0;
    double sum_dv = 0, sum_d2v = 0;  ///< Σ|Δθ̇|, Σ|Δ²θ̇| over ticks (the joint's own vibration)
    double v_prev = 0, v_prev2 = 0;
    double meanAbsError() const { return samples ? sum_abs_error / samples : 0.0; }
    /// Adds one tick's valve command and joint velocity to the roughness sums; call after
    /// counting the tick in `samples`.
    void addRoughness(double u, double vel) {
        if (samples >= 2) sum_du += std::abs(u - u_prev), sum_dv += std::abs(vel - v_prev);
        if (samples >= 3) {
            sum_d2u += std::abs(u - 2 * u_prev + u_prev2);
            sum_d2v += std::abs(vel - 2 * v_prev + v_prev2);
        }
        u_prev2 = u_prev, u_prev = u, v_prev2 = v_prev, v_prev = vel;
    }
    /// Σ|Δ²u| / Σ|Δu|: ≈ 0 for a smooth valve command, → 2 for tick-to-tick chatter.
    double valveRoughness() const { return sum_du > 0 ? sum_d2u / sum_du : 0.0; }
    /// Chatter: rough (> 0.25) and not negligible (mean |Δ²u| above one D/A unit per tick) —
    /// a valve command that hardly moves is "rough" only in its rounding noise.
    bool valveChatters() const {
        return valveRoughness() > 0.25 && samples > 0 && sum_d2u / samples > 1.0;
    }
    /// The same measure on the joint's velocity: the joint itself vibrating at the tick rate
    /// (mean |Δ²θ̇| above 1 mrad/s per tick), whatever its valve command does.
    double motionRoughness() const { return sum_dv > 0 ? sum_d2v / sum_dv : 0.0; }
    bool motionChatters() const {
        return motionRoughness() > 0.25 && samples > 0 && sum_d2v / samples > 1e-3;
    }
};

/// The run's worst joints over the motion phase (indices into jointNames()).
struct WorstJoints {
    double max_rad = 0, mean_rad = 0;
    int max_joint = 0, mean_joint = 0;
};

/// How far the base-state estimator was from the truth over the motion phase (ground runs).
struct EstimatorStats {
    double sum_position2 = 0, sum_velocity2 = 0, sum_tilt2 = 0;
    long samples = 0;
    double positionRms() const { return samples ? std::sqrt(sum_position2 / samples) : 0.0; }
    double velocityRms() const { return samples ? std::sqrt(sum_velocity2 / samples) : 0.0; }
    double tiltRms() const { return samples ? std::sqrt(sum_tilt2 / samples) : 0.0; }
};

struct RunSummary {
    std::string scenario;
    double duration_s = 0;  ///< simulated time actually reached
    bool fell = false;
    std::optional<double> fall_time_s;
    std::string fall_reason;
    bool interrupted = false;      ///< SIGINT / SIGTERM stopped the run at a tick
    int interrupt_signal = 0;
    bool diverged = false;         ///< the integration failed mid-run (the CSV holds what came before)
    double diverge_time_s = 0;     ///< the last time it reached [s]
    std::string diverge_reason;
    /// A write that failed (trajectory.csv, a frame): the run stopped at that tick and keeps what
    /// was written whole; "" when every write went through.
    std::string output_error;
    /// The controller ended the run at a tick (ControllerStopped): why; "" otherwise.
    std::string controller_error;
    bool wall_limited = false;     ///< RunOptions::wall_limit_s ended the run at a tick
    double wall_time_s = 0, real_time_factor = 0;
    std::string integrator;
    std::string error_states = "all";  ///< what the step control measures (integrator.error_states)
    std::string output_format = "csv";  ///< output.format: "csv" or "hdf5"
    double accuracy = 0;
    long steps = 0, ticks = 0, rows = 0;
    double settle_s = 0;       ///< the motion phase starts here [s]
    double zmp_boundary_m = 0; ///< the scheduler's outer boundaries at the motion's start: ±0.8·D [m]
    std::vector<ZmpStepStats> zmp_steps;  ///< zmp_control: how the ZMP followed each step
    int frames = 0;            ///< PNG frames rendered (output.render)
    double render_wall_s = 0;  ///< wall time spent drawing and writing them
    /// Simulated seconds per wall second, the frames' drawing time taken out.
    double simulationRealTimeFactor() const {
        const double w = wall_time_s - render_wall_s;
        return w > 0 ? duration_s / w : 0;
    }
    std::array<JointStats, kNumJoints> joints{};
    // Over the motion phase (t ≥ settle_s):
    bool zmp_seen = false;
    double zmp_y_min = 0, zmp_y_max = 0;  ///< measured ZMP y in the ZMP frame [m]
    SimTK::Vec3 pelvis_min{0, 0, 0}, pelvis_max{0, 0, 0};  ///< measured pelvis range [m]
    /// On the ground: each foot's largest horizontal excursion from where the motion found it
    /// (the trials' feet are meant to stay put; a sliding foot shows here) [m].
    std::array<double, 2> foot_slip_m{0, 0};
    std::array<BlendCrossings, 2> blend_crossings{};  ///< left, right, over the motion phase
    std::optional<WalkingStats> walking;             ///< motion ground_walking only
    std::optional<FootstepStats> footsteps;          ///< ground_walking with footsteps: adaptive
    std::optional<WalkEnd> commanded_end;            ///< ground_walking: where its footsteps end
    std::optional<EstimatorStats> estimator;         ///< ground runs: the estimate against the truth
    Smoothness smoothness;  ///< the targets' steps and the valves' roughness over the motion phase
    std::array<Eigen::Vector2d, 2> foot_start{};
    /// What the scenario did to the robot that its controller does not know (summary.json's
    /// disturbances, terrain and plant blocks).
    Disturbances disturbances;
    Terrain terrain;
    PlantScaling plant;
    WorstJoints worst() const;  ///< the largest max and mean error over the joints
};

struct RunOptions {
    std::string out_dir;     ///< where trajectory.csv and summary.json go ("" writes nothing)
    bool progress = true;    ///< progress line on stderr
    std::optional<double> duration_override;
    /// Integrate only this far, the pre-run checks still covering the whole duration (the scenario
    /// fuzzer's few ticks after the checks) [s].
    std::optional<double> stop_after_s;
    /// > 0: end the run at the first tick past this much wall time, with summary.wall_limited [s].
    double wall_limit_s = 0;
    /// Non-null: the trajectory's rows also kept here, at full precision (the Python module's
    /// arrays; the CSV has them to nine digits).
    TrajectoryTable* table = nullptr;
    /// Set: the run's controller, built from the plan, in place of controller.type's (the Python
    /// module's controllers written in Python). It sees what any controller sees (controller.h).
    std::function<std::unique_ptr<Controller>(const ControlPlan& plan)> controller;
    /// The run's files written on a thread of their own (io/run_files.h), where the process may
    /// use more than one core: a sweep that keeps every core busy with runs turns it off.
    bool background_writes = true;
};

/// Thrown at a tick whose state is non-finite; runScenario catches it and ends the run as
/// diverged (rows written so far stay in the CSV).
class SimulationDiverged : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The column groups and rules a run of the scenario with this motion has.
RunShape runShape(const Scenario& scenario, const Motion& motion);

/// The model with the scenario's ground block applied (a copy only when there is one).
RobotModel withGround(const RobotModel& model, const Scenario& scenario);

/// The robot the run simulates: the model with the scenario's ground block and its plant
/// scaling (model/plant_scaling.h) applied. The controller keeps the model file's.
RobotModel plantModel(const RobotModel& model, const Scenario& scenario);

/// Runs the scenario on the model file's body (the plant, after the scenario's changes, and the
/// controller's nominal model, unchanged) with its control settings. Throws InputError for bad
/// input (output folders, a pose out of reach); a failed step (a Simbody error, a non-finite
/// state) ends the run with summary.diverged set.
RunSummary runScenario(const Scenario& scenario, const ModelFile& model, const RunOptions& opts);

}  // namespace hydroleg
