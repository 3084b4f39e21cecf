#include "hydroleg/run/simulation.h"

#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/io/csv_writer.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/run/heun_stepper.h"
#include "hydroleg/run/trajectory_columns.h"
#include "hydroleg/render/frame_recorder.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/sim/motion_factory.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/interrupt.h"

#include <Simbody.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace hydroleg {

using namespace SimTK;

namespace {

// The fall rule (docs/architecture.md): a trial ends with the verdict "fell" when any tracking error passes
// 0.3 rad, the pelvis drops more than 0.15 m below its start, or a link other than a foot (a corner of its box)
// touches the ground.
constexpr double kFallTrackingErrorRad = 0.3;
constexpr double kFallPelvisDropM = 0.15;

class Recorder final : public TickObserver {
public:
    Recorder(const Scenario& sc, CsvWriter* csv, RunSummary& summary, bool ground,
             double boundary_fraction, bool annotated, const RobotModel& model, double wall_limit_s)
        : columns_(activeColumns(annotated, ground, sc.controller.feedforward)),
          wall_limit_s_(wall_limit_s), settle_s_(sc.settle_s), boundary_fraction_(boundary_fraction), annotated_(annotated), log_every_(sc.output.log_every), csv_(csv), summary_(summary),
          ground_(ground) {
        for (auto& j : summary_.joints) {
            j.des_min = std::numeric_limits<double>::infinity();
            j.des_max = -std::numeric_limits<double>::infinity();
        }
        row_.reserve(columns_.size());
        if (sc.motion == MotionKind::GroundWalking) {
            walking_.emplace(model.feet.sole_length_m, model.feet.sole_width_m, model.contact_debounce_s);
            summary_.walking = walking_->stats();
        }
    }

    bool onTick(const TickSample& s) override {
        bool finite = std::isfinite(s.time);
        for (int i = 0; i < kNumJoints; ++i)
            finite = finite && std::isfinite(s.pos[i]) && std::isfinite(s.vel[i]) &&
                     std::isfinite(s.tau[i]);
        if (!finite) {
            if (csv_ && !flushCsv()) return false;
            char msg[160];
            std::snprintf(msg, sizeof msg,
                          "simulation diverged at t = %.6f s (non-finite joint state)", s.time);
            throw SimulationDiverged(msg);
        }
        if (csv_ && summary_.ticks % log_every_ == 0 && !writeRow(s)) return false;
        if (wall_limit_s_ > 0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() > wall_limit_s_) {
            summary_.wall_limited = true;
            ++summary_.ticks;
            return false;
        }
        if (const int sig = interruptSignal()) {  // SIGINT / SIGTERM: stop at this tick, row written
            summary_.interrupted = true;
            summary_.interrupt_signal = sig;
            ++summary_.ticks;
            return false;
        }
        if (annotated_ && s.time >= settle_s_ - 1e-9) {
            zmp_t.push_back(s.time - settle_s_);
            zmp.push_back(s.zmp_valid ? s.zmp_y : std::numeric_limits<double>::quiet_NaN());
        }
        if (summary_.ticks == 0) pelvis_start_z_ = s.pelvis[2];
        ++summary_.ticks;
        bool keep_going = true;
        const auto fall = [&](const std::string& why) {
            if (summary_.fell) return;
            summary_.fell = true;
            summary_.fall_time_s = s.time;
            summary_.fall_reason = s.time < settle_s_ - 1e-9 ? "during settle, before the motion started: " + why : why;
            keep_going = false;
        };
        if (ground_ && s.pelvis[2] < pelvis_start_z_ - kFallPelvisDropM)
            fall("the pelvis dropped more than 0.15 m");
        if (ground_ && s.lowest_non_foot_z < 0.0) fall("a link other than a foot touched the ground");
        if (s.time >= settle_s_ - 1e-9) {
            if (s.zmp_valid) {
                // D of the stance the motion starts from (a fall moves the feet and D with them)
                if (!summary_.zmp_seen) summary_.zmp_boundary_m = boundary_fraction_ * s.zmp_D;
                summary_.zmp_y_min = summary_.zmp_seen ? std::min(summary_.zmp_y_min, s.zmp_y) : s.zmp_y;
                summary_.zmp_y_max = summary_.zmp_seen ? std::max(summary_.zmp_y_max, s.zmp_y) : s.zmp_y;
                summary_.zmp_seen = true;
            }
            if (motion_ticks_++ == 0) {
                summary_.pelvis_min = summary_.pelvis_max = s.pelvis;
                summary_.foot_start = s.foot_xy;
            }
            if (walking_) walkingTick(s);
            if (s.estimate_valid) {
                if (!summary_.estimator) summary_.estimator.emplace();
                EstimatorStats& es = *summary_.estimator;
                const ::Eigen::Vector3d p(s.pelvis[0], s.pelvis[1], s.pelvis[2]);
                es.sum_position2 += (s.estimate.position - p).squaredNorm();
                es.sum_velocity2 += (s.estimate.velocity - s.pelvis_vel).squaredNorm();
                es.sum_tilt2 += std::pow(tiltError(s.estimate.orientation, s.pelvisOrientation()), 2);
                ++es.samples;
            }
            summary_.blend_crossings[0].add(s.l_blend);
            summary_.blend_crossings[1].add(s.r_blend);
            for (int f = 0; f < 2; ++f)
                summary_.foot_slip_m[f] =
                    std::max(summary_.foot_slip_m[f], (s.foot_xy[f] - summary_.foot_start[f]).norm());
            for (int k = 0; k < 3; ++k) {
                summary_.pelvis_min[k] = std::min(summary_.pelvis_min[k], s.pelvis[k]);
                summary_.pelvis_max[k] = std::max(summary_.pelvis_max[k], s.pelvis[k]);
            }
            for (int i = 0; i < kNumJoints; ++i) {
                JointStats& j = summary_.joints[i];
                const double signed_e = s.des[i] - s.pos[i];
                const double e = std::abs(signed_e);
                const double blend = i < kJointsPerLeg ? s.l_blend : s.r_blend;
                for (GainMode m : {GainMode::Low, GainMode::Middle, GainMode::High}) {
                    if (!(s.k1[i] > 0)) break;
                    const double x = modeWeight(m, blend) * s.des[i] / s.k1[i];
                    j.k4_fit_ex[static_cast<int>(m)] += signed_e * x;
                    j.k4_fit_xx[static_cast<int>(m)] += x * x;
                }
                j.max_abs_error = std::max(j.max_abs_error, e);
                j.sum_abs_error += e;
                ++j.samples;
                j.des_min = std::min(j.des_min, s.des[i]);
                j.des_max = std::max(j.des_max, s.des[i]);
                j.addRoughness(s.u[i], s.vel[i]);
                if (e > kFallTrackingErrorRad)
                    fall("tracking error of joint " + jointNames()[i] + " passed 0.3 rad");
            }
        }
        return keep_going;
    }

    /// Hands the walk's figures to the summary once the run has ended (however it ended).
    void finish() {
        if (walking_) summary_.walking = walking_->stats();
    }

    std::vector<double> zmp_t, zmp;  ///< motion time and measured ZMP y (annotated motions)

private:
    /// The walking metrics' view of one motion-phase tick.
    void walkingTick(const TickSample& s) {
        WalkingTick t;
        t.time = s.time;
        t.pelvis_x = s.pelvis[0];
        t.contact = s.contact;
        t.sole_centre = s.sole_centre;
        t.sole_yaw = s.foot_yaw;
        t.fz = {s.l_foot_fz, s.r_foot_fz};
        t.zmp_valid = s.zmp_valid;
        t.zmp = s.zmp_world;
        for (int i = 0; i < kNumJoints; ++i) t.abs_error[i] = std::abs(s.des[i] - s.pos[i]);
        walking_->add(t);
    }

    /// Hands the buffered rows to the file; false (the run to stop) when the write failed.
    bool flushCsv() {
        try {
            csv_->flush();
            return true;
        } catch (const WriteError& e) {
            outputFailed(e);
            return false;
        }
    }

    void outputFailed(const WriteError& e) {
        summary_.output_error = e.what();
        ++summary_.ticks;
    }

    /// One CSV row, its values read by the column table (run/trajectory_columns.h); false (the
    /// run to stop, the error in the summary) when the write failed.
    bool writeRow(const TickSample& s) {
        row_.clear();
        for (const TrajectoryColumn* c : columns_) row_.push_back(c->value(s, c->arg));
        try {
            csv_->writeRow(row_);
        } catch (const WriteError& e) {
            outputFailed(e);
            return false;
        }
        ++summary_.rows;
        return true;
    }

    std::vector<const TrajectoryColumn*> columns_;  ///< this run's CSV columns, in order
    double wall_limit_s_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    double settle_s_;
    double boundary_fraction_;
    bool annotated_;
    long log_every_;
    CsvWriter* csv_;
    RunSummary& summary_;
    bool ground_;
    std::optional<WalkingMetrics> walking_;
    double pelvis_start_z_ = 0;
    long motion_ticks_ = 0;
    std::vector<double> row_;
};

/// Progress on stderr: one rewritten line on a terminal, a line per 10% otherwise.
class Progress {
public:
    Progress(bool enabled, double total_s) : enabled_(enabled), total_(total_s),
        tty_(enabled && isatty(STDERR_FILENO)) {}
    void update(double t, double wall) {
        if (!enabled_) return;
        const int pct = static_cast<int>(100.0 * t / total_ + 1e-9);
        const double rtf = wall > 0 ? t / wall : 0;
        if (tty_) {
            std::fprintf(stderr, "\r  %3d%%  t = %6.2f / %.2f s  %6.1fx real time", pct, t, total_, rtf);
        } else if (pct / 10 > last_decile_) {
            last_decile_ = pct / 10;
            std::fprintf(stderr, "  %3d%%  t = %.2f / %.2f s  %.1fx real time\n", pct, t, total_, rtf);
        }
    }
    void done() {
        if (tty_) std::fputc('\n', stderr);
    }

private:
    bool enabled_;
    double total_;
    bool tty_;
    int last_decile_ = 0;
};

// A Simbody integrator for the error-controlled types (heun is ours: heun_stepper.h).
std::unique_ptr<Integrator> makeIntegrator(const IntegratorConfig& c, const MultibodySystem& sys,
                                           std::string& name) {
    std::unique_ptr<Integrator> integ;
    switch (c.type) {
        case IntegratorType::Heun:
            throw std::logic_error("makeIntegrator: heun is not a Simbody integrator");
        case IntegratorType::RungeKuttaMerson:
            integ = std::make_unique<RungeKuttaMersonIntegrator>(sys);
            name = "runge_kutta_merson";
            break;
        case IntegratorType::RungeKutta3:
            integ = std::make_unique<RungeKutta3Integrator>(sys);
            name = "runge_kutta_3";
            break;
        case IntegratorType::RungeKutta2:
            integ = std::make_unique<RungeKutta2Integrator>(sys);
            name = "runge_kutta_2";
            break;
        case IntegratorType::SemiExplicitEuler2:
            integ = std::make_unique<SemiExplicitEuler2Integrator>(sys);
            name = "semi_explicit_euler_2";
            break;
        case IntegratorType::Verlet:
            integ = std::make_unique<VerletIntegrator>(sys);
            name = "verlet";
            break;
    }
    integ->setAccuracy(c.accuracy);
    integ->setMaximumStepSize(c.max_step_s);
    return integ;
}

}  // namespace

RobotModel withGround(const RobotModel& model, const Scenario& sc) {
    RobotModel m = model;
    if (sc.ground.stiffness_N_per_m) m.contact.stiffness_N_per_m = *sc.ground.stiffness_N_per_m;
    if (sc.ground.dissipation_s_per_m) m.contact.dissipation_s_per_m = *sc.ground.dissipation_s_per_m;
    if (sc.ground.friction_coefficient) m.contact.friction_coefficient = *sc.ground.friction_coefficient;
    if (sc.ground.loss_factor) m.contact.loss_factor = *sc.ground.loss_factor;
    try {
        validate(m.contact);
    } catch (const std::invalid_argument& e) {
        throw InputError(sc.file + ": ground: " + e.what());
    }
    return m;
}

RunSummary runScenario(const Scenario& sc, const RobotModel& base_model, const RunOptions& opts) {
    std::optional<RobotModel> grounded;  // a copy only when the scenario changes the ground
    if (sc.ground.any()) grounded = withGround(base_model, sc);
    const RobotModel& model = grounded ? *grounded : base_model;
    RunSummary summary;
    summary.scenario = sc.name;
    const double duration = opts.duration_override.value_or(sc.duration_s);

    // The controller's model of the robot, the model file's whatever the scenario does to the
    // plant: the walk plans on it and the controller evaluates its believed state on it.
    const Humanoid nominal(base_model, sc.support, sc.pelvis_height_m);
    Humanoid robot(model, sc.support, sc.pelvis_height_m);
    const std::unique_ptr<Motion> motion = makeMotion(sc, base_model, nominal);
    if (motion->openLoop()) {  // a pose out of reach is bad input, found before the run
        // every 10 ms: 0.3 ms of IK per simulated second (at every 1 ms tick it was 2.6 ms, 2-3 %
        // of a run); a shorter excursion is still caught at its tick (controller_handler.cpp)
        try {
            checkReachable(*motion, std::max(0.0, duration - sc.settle_s), 0.01);
        } catch (const std::invalid_argument& e) {
            throw InputError(sc.file + ": motion: " + e.what());
        }
    }
    ControlPlan plan = makeControlPlan(model, sc.controller.fixed_mode,
                                             sc.controller.paper_knee_gains,
                                             sc.controller.gain_switching);
    plan.scheduler_filter_s = sc.controller.scheduler_filter_s;
    plan.feedforward = sc.controller.feedforward;

    std::unique_ptr<CsvWriter> csv;
    if (!opts.out_dir.empty())
        csv = std::make_unique<CsvWriter>(opts.out_dir + "/trajectory.csv",
                                          trajectoryHeader(motion->annotates(), sc.support == Support::Ground,
                                                           sc.controller.feedforward));
    summary.settle_s = sc.settle_s;
    Recorder recorder(sc, csv.get(), summary, sc.support == Support::Ground, plan.boundary_fraction,
                      motion->annotates(), model, opts.wall_limit_s);
    TickFanout observers;
    observers.add(&recorder);

    plan.type = sc.controller.type;
    auto* handler = new JointControllerHandler(robot, nominal, *motion,
                                               makeController(plan, base_model, sc.controller.rate_hz),
                                               sc.controller.rate_hz,
                                               sc.settle_s, &observers, sc.sensors);
    robot.addPeriodicHandler(handler);  // the system owns the handler
    robot.system().realizeTopology();
    std::unique_ptr<FrameRecorder> frames;
    if (!opts.out_dir.empty()) FrameRecorder::removeOldFrames(opts.out_dir);
    if (sc.output.render.enabled && !opts.out_dir.empty()) {
        frames = std::make_unique<FrameRecorder>(robot, sc.output.render, opts.out_dir);
        observers.add(frames.get());
    }

    const auto q0 = motion->targets(0).q;
    State state = sc.support == Support::Ground ? robot.makeStandingState(q0) : robot.makeState(q0);
    summary.accuracy = sc.integrator.accuracy;
    const double end = std::min(duration, opts.stop_after_s.value_or(duration));  // where integration stops
    Progress progress(opts.progress, end);
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const double chunk = 0.05;  // progress granularity [s]
    // Simbody's integrators under a TimeStepper hold their own copy of the state; heun steps
    // `state` itself. Either way these say where the run is.
    std::unique_ptr<Integrator> integ;
    std::unique_ptr<TimeStepper> stepper;
    std::unique_ptr<HeunIntegration> heun;
    bool stepping = false;  // the integration holds the run's state
    auto now = [&] { return integ && stepping ? integ->getTime() : state.getTime(); };
    try {
        handler->update(state);  // first tick at t = 0, before any integration
        if (sc.integrator.type == IntegratorType::Heun) {
            summary.integrator = "heun";
            heun = std::make_unique<HeunIntegration>(robot.system(), robot.periodicHandlers(),
                                                     sc.integrator.max_step_s, sc.integrator.accuracy, state);
            stepping = true;
            bool go = heun->initialize(state);
            for (long k = 1; go && state.getTime() < end - 1e-12; ++k) {
                go = heun->advanceTo(state, std::min(end, k * chunk));  // k·chunk: no drift
                progress.update(state.getTime(), wall());
            }
        } else {
            integ = makeIntegrator(sc.integrator, robot.system(), summary.integrator);
            stepper = std::make_unique<TimeStepper>(robot.system(), *integ);
            stepper->initialize(state);
            stepping = true;
            for (long k = 1; integ->getTime() < end - 1e-12 && !integ->isSimulationOver(); ++k) {
                stepper->stepTo(std::min(end, k * chunk));
                progress.update(integ->getTime(), wall());
            }
        }
    } catch (const InputError&) {
        throw;  // bad input found at a tick (a pose out of reach) stays bad input
    } catch (const WriteError& e) {  // a frame that could not be written: the run stops, and says why
        summary.output_error = e.what();
    } catch (const std::exception& e) {
        // a failed step or tick (Simbody could not advance, or the state went non-finite): the
        // run ends here with what it has, and says so — runScenario never throws for it
        summary.diverged = true;
        summary.diverge_time_s = now();
        summary.diverge_reason = e.what();
    }
    progress.done();
    recorder.finish();
    summary.wall_time_s = wall();
    summary.duration_s = now();
    summary.real_time_factor = summary.wall_time_s > 0 ? summary.duration_s / summary.wall_time_s : 0;
    summary.steps = heun ? heun->steps() : integ ? integ->getNumStepsTaken() : 0;
    if (sc.motion == MotionKind::ZmpControl)
        summary.zmp_steps = zmpStepReport(sc.zmp, recorder.zmp_t, recorder.zmp, summary.duration_s - sc.settle_s);
    if (frames) {
        summary.frames = frames->frames();
        summary.render_wall_s = frames->renderSeconds();
    }
    if (csv) {
        try {
            csv->close();
        } catch (const WriteError& e) {
            if (summary.output_error.empty()) summary.output_error = e.what();
        }
    }
    return summary;
}

WorstJoints RunSummary::worst() const {
    WorstJoints w;
    for (int i = 0; i < kNumJoints; ++i) {
        if (joints[i].max_abs_error > w.max_rad) w.max_rad = joints[i].max_abs_error, w.max_joint = i;
        if (joints[i].meanAbsError() > w.mean_rad) w.mean_rad = joints[i].meanAbsError(), w.mean_joint = i;
    }
    return w;
}

}  // namespace hydroleg
