#include "hydroleg/run/simulation.h"

#include "hydroleg/design/controller_factory.h"
#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/io/csv_writer.h"
#include "hydroleg/io/file_write.h"
#include "hydroleg/run/heun_stepper.h"
#include "hydroleg/run/run_observers.h"
#include "hydroleg/run/trajectory_columns.h"
#include "hydroleg/render/frame_recorder.h"
#include "hydroleg/render/replay_recorder.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/sim/motion_factory.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/interrupt.h"

#include <Simbody.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace hydroleg {

using namespace SimTK;

namespace {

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

RunShape runShape(const Scenario& sc, const Motion& motion) {
    RunShape r;
    r.annotated = motion.annotates();
    r.ground = sc.support == Support::Ground;
    r.feedforward = sc.controller.feedforward;
    return r;
}

RobotModel withGround(const RobotModel& model, const Scenario& sc) {
    RobotModel m = model;
    if (m.contact.law != "zener_pad" && (sc.ground.dissipation_s_per_m || sc.ground.loss_factor))
        throw InputError(sc.file, "ground: dissipation_s_per_m and loss_factor are the rubber pad's figures; " +
                         model.file + "'s contact.law has none");
    if (sc.ground.stiffness_N_per_m) m.contact.stiffness_N_per_m = *sc.ground.stiffness_N_per_m;
    if (sc.ground.dissipation_s_per_m) m.contact.dissipation_s_per_m = *sc.ground.dissipation_s_per_m;
    if (sc.ground.friction_coefficient) m.contact.friction_coefficient = *sc.ground.friction_coefficient;
    if (sc.ground.loss_factor) m.contact.loss_factor = *sc.ground.loss_factor;
    try {
        validate(m.contact);
    } catch (const std::invalid_argument& e) {
        throw InputError(sc.file, std::string("ground: ") + e.what());
    }
    return m;
}

RobotModel plantModel(const RobotModel& base, const Scenario& sc) {
    RobotModel m = withGround(base, sc);
    if (!sc.plant.any()) return m;
    try {
        return scaledPlant(m, sc.plant);
    } catch (const std::invalid_argument& e) {
        throw InputError(sc.file, std::string("plant: ") + e.what());
    }
}

namespace {

/// One run's parts, built in the order their checks and files need; never moved (the handler
/// holds the observers' address).
struct RunParts {
    std::optional<RobotModel> plant_model;  ///< a copy only when the scenario changes the ground or the plant
    std::unique_ptr<NominalHumanoid> nominal;
    std::unique_ptr<Humanoid> robot;
    std::unique_ptr<Motion> motion;
    std::unique_ptr<RunFiles> files;  ///< the run's tables in its folder (none without one)
    RowSink* trajectory = nullptr;    ///< owned by files
    std::unique_ptr<RunRecorder> recorder;
    TickFanout observers;
    JointControllerHandler* handler = nullptr;  ///< owned by the robot's system
    std::unique_ptr<FrameRecorder> frames;
    std::unique_ptr<ReplayRecorder> replay;
    const RobotModel& plant(const RobotModel& base) const { return plant_model ? *plant_model : base; }
};

/// The plant on its terrain with its pushes, the controller's nominal model of it (the model
/// file's, whatever the scenario does to the plant: the walk plans on it and the controller
/// evaluates its believed state on it), and the motion, checked in reach before the run.
void buildPlant(const Scenario& sc, const RobotModel& base_model, double duration, RunParts& p) {
    if (sc.ground.any() || sc.plant.any()) p.plant_model = plantModel(base_model, sc);
    p.nominal = std::make_unique<NominalHumanoid>(base_model, sc.support, sc.pelvis_height_m);
    try {
        p.robot = std::make_unique<Humanoid>(p.plant(base_model), sc.support, sc.pelvis_height_m, sc.terrain, sc.disturbances.pushes);
    } catch (const std::invalid_argument& e) {
        throw InputError(sc.file, e.what());
    }
    p.motion = makeMotion(sc, base_model, p.nominal->humanoid());
    if (p.motion->openLoop()) {  // a pose out of reach is bad input, found before the run
        // every 10 ms: 0.3 ms of IK per simulated second (at every 1 ms tick it was 2.6 ms, 2-3 %
        // of a run); a shorter excursion is still caught at its tick (stack/control_stack.cpp)
        try {
            checkReachable(*p.motion, std::max(0.0, duration - sc.settle_s), 0.01);
        } catch (const std::invalid_argument& e) {
            throw InputError(sc.file, std::string("motion: ") + e.what());
        }
    }
}

/// The controller's plan from the scenario's controller block and the model file's gains.
ControlPlan controlPlan(const Scenario& sc, const ControlConfig& control, const Motion& motion) {
    ControlPlan plan = makeControlPlan(control, sc.controller.schedule.fixed_mode, sc.controller.paper_knee_gains,
                                       sc.controller.schedule.switching);
    plan.schedule = sc.controller.schedule;
    plan.feedforward = sc.controller.feedforward;
    plan.ground = sc.support == Support::Ground;
    plan.mimo_designs = sc.controller.mimo_designs;
    plan.ground_posture = motion.targets(0).q;
    plan.open_loop_motion = motion.openLoop();
    plan.type = sc.controller.type;
    return plan;
}

/// The CSV, the recorder, the tick handler with its controller, and the frames and the replay.
void attachTick(const Scenario& sc, const ModelFile& file, const RunOptions& opts, RunSummary& summary,
                RunParts& p) {
    const RunShape shape = runShape(sc, *p.motion);
    if (!opts.out_dir.empty()) {
        p.files = std::make_unique<RunFiles>(opts.out_dir, sc.output.format,
                                             std::vector<std::pair<std::string, std::string>>{
                                                 {"scenario_file", sc.file}, {"scenario_yaml", sc.yaml}},
                                             opts.background_writes && usableCores() > 1);
        // HDF5 chunks of 2048 rows: at most 2 s of a 1 kHz trajectory lost to a SIGKILL (smaller
        // chunks leave an in-air run over half its CSV: docs/outputs.md)
        p.trajectory = &p.files->table("trajectory", trajectoryColumnInfo(shape), 2048);
    }
    summary.output_format = sc.output.format == OutputFormat::Hdf5 ? "hdf5" : "csv";
    summary.settle_s = sc.settle_s;
    ControlPlan plan = controlPlan(sc, file.control, *p.motion);
    RecorderSetup rec;
    rec.csv = p.trajectory;
    rec.table = opts.table;
    rec.shape = shape;
    rec.boundary_fraction = plan.schedule.boundary_fraction;
    rec.wall_limit_s = opts.wall_limit_s;
    p.recorder = std::make_unique<RunRecorder>(sc, p.plant(file.robot), rec, summary);
    p.observers.add(p.recorder.get());
    std::unique_ptr<Controller> controller;
    if (opts.controller) {  // the caller's own, on the same plan
        ControlPlan own = plan;
        own.nominal = &file.robot;
        own.control = &file.control;
        own.tick_s = 1.0 / sc.controller.rate_hz;
        controller = opts.controller(own);
    } else {
        controller = makeController(plan, file, sc.controller.rate_hz);
    }
    p.handler = new JointControllerHandler(*p.robot, *p.nominal, *p.motion, std::move(controller),
                                           sc.controller.rate_hz, sc.settle_s, &p.observers, sc.sensors,
                                           sc.controller.local_rate_hz, sc.controller.local_feedback);
    p.handler->setValveFaults(sc.disturbances.valve_faults);
    p.handler->setSensorFaults(sc.disturbances.sensor_faults);
    p.handler->compensateDelay(sc.controller.predict_delay_ticks);
    p.robot->addPeriodicHandler(p.handler);  // the system owns the handler
    if (SimTK::PeriodicEventHandler* local = p.handler->makeLocalLoopHandler()) p.robot->addPeriodicHandler(local);
    p.robot->system().realizeTopology();
    if (!opts.out_dir.empty()) FrameRecorder::removeOldFrames(opts.out_dir);
    if (sc.output.render.enabled && !opts.out_dir.empty()) {
        p.frames = std::make_unique<FrameRecorder>(*p.robot, sc.output.render, opts.out_dir);
        p.observers.add(p.frames.get());
    }
    if (!opts.out_dir.empty()) {
        std::error_code ec;  // a previous run's replay files never pass for this one's
        for (const char* name : {"scene.json", "poses.csv", "replay.html"})  // trajectory.h5: RunFiles
            std::filesystem::remove(std::filesystem::path(opts.out_dir) / name, ec);
    }
    if (sc.output.replay_hz > 0 && !opts.out_dir.empty()) {
        p.replay = std::make_unique<ReplayRecorder>(*p.robot, sc, opts.out_dir, *p.files);
        p.observers.add(p.replay.get());
    }
}

/// From the first tick at t = 0 to `end`: heun steps `state` itself, Simbody's integrators
/// under a TimeStepper a copy of it. A failed step or tick ends the run with what it has, and
/// says so; bad input found at a tick stays bad input.
void integrate(const Scenario& sc, const RunOptions& opts, double end, RunParts& p, State& state,
               RunSummary& summary) {
    Humanoid& robot = *p.robot;
    Progress progress(opts.progress, end);
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    const double chunk = 0.05;  // progress granularity [s]
    std::unique_ptr<Integrator> integ;
    std::unique_ptr<TimeStepper> stepper;
    std::unique_ptr<HeunIntegration> heun;
    bool stepping = false;  // the integration holds the run's state
    auto now = [&] { return integ && stepping ? integ->getTime() : state.getTime(); };
    try {
        p.handler->update(state);  // first tick at t = 0, before any integration
        if (sc.integrator.type == IntegratorType::Heun) {
            summary.integrator = "heun";
            heun = std::make_unique<HeunIntegration>(robot.system(), robot.periodicHandlers(),
                                                     sc.integrator.max_step_s, sc.integrator.accuracy, state,
                                                     sc.integrator.error_multibody_only ? ErrorStates::Multibody
                                                                                        : ErrorStates::All);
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
    } catch (const ControllerStopped& e) {  // the controller's own failure: the run ends at that tick
        summary.controller_error = e.what();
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
    p.recorder->finish();
    summary.wall_time_s = wall();
    summary.duration_s = now();
    summary.real_time_factor = summary.wall_time_s > 0 ? summary.duration_s / summary.wall_time_s : 0;
    summary.steps = heun ? heun->steps() : integ ? integ->getNumStepsTaken() : 0;
}

/// The figures that come after the run, and the files closed; a failed close is the run's
/// output error (the first one kept).
void finishRun(const Scenario& sc, RunParts& p, RunSummary& summary) {
    summary.footsteps = p.motion->footstepStats();
    summary.commanded_end = p.motion->commandedEnd();
    if (sc.motion.kind == MotionKind::ZmpControl)
        summary.zmp_steps = zmpStepReport(sc.motion.zmp, p.recorder->zmpTrace()->t, p.recorder->zmpTrace()->zmp_y,
                                          summary.duration_s - sc.settle_s);
    if (p.frames) {
        summary.frames = p.frames->frames();
        summary.render_wall_s = p.frames->renderSeconds();
    }
    if (!p.files) return;
    try {  // every row the run took written, then the files closed
        p.files->close();
    } catch (const WriteError& e) {
        if (summary.output_error.empty()) summary.output_error = e.what();
    }
    summary.rows = p.trajectory->rowsWritten();
}

}  // namespace

RunSummary runScenario(const Scenario& sc, const ModelFile& file, const RunOptions& opts) {
    RunSummary summary;
    summary.scenario = sc.name;
    summary.disturbances = sc.disturbances;
    summary.terrain = sc.terrain;
    summary.plant = sc.plant;
    const double duration = opts.duration_override.value_or(sc.duration_s);
    RunParts parts;
    buildPlant(sc, file.robot, duration, parts);
    try {
        attachTick(sc, file, opts, summary, parts);
    } catch (const WriteError& e) {  // a file that cannot even be begun: no run, and the summary says why
        summary.output_error = e.what();
        return summary;
    }
    const auto q0 = parts.motion->targets(0).q;
    State state = sc.support == Support::Ground ? parts.robot->makeStandingState(q0) : parts.robot->makeState(q0);
    summary.accuracy = sc.integrator.accuracy;
    summary.error_states = sc.integrator.error_multibody_only ? "multibody" : "all";
    const double end = std::min(duration, opts.stop_after_s.value_or(duration));  // where integration stops
    integrate(sc, opts, end, parts, state, summary);
    finishRun(sc, parts, summary);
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
