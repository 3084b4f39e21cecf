#include "hydroleg/run/simulation.h"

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

RobotModel withGround(const RobotModel& model, const Scenario& sc) {
    RobotModel m = model;
    if (m.contact.law != ContactLawType::ZenerPad && (sc.ground.dissipation_s_per_m || sc.ground.loss_factor))
        throw InputError(sc.file + ": ground: dissipation_s_per_m and loss_factor are the rubber pad's figures; " +
                         model.file + "'s contact.law has none");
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

RobotModel plantModel(const RobotModel& base, const Scenario& sc) {
    RobotModel m = withGround(base, sc);
    if (!sc.plant.any()) return m;
    try {
        return scaledPlant(m, sc.plant);
    } catch (const std::invalid_argument& e) {
        throw InputError(sc.file + ": plant: " + e.what());
    }
}

RunSummary runScenario(const Scenario& sc, const RobotModel& base_model, const RunOptions& opts) {
    std::optional<RobotModel> plant;  // a copy only when the scenario changes the ground or the plant
    if (sc.ground.any() || sc.plant.any()) plant = plantModel(base_model, sc);
    const RobotModel& model = plant ? *plant : base_model;
    RunSummary summary;
    summary.scenario = sc.name;
    summary.pushes = sc.pushes;
    summary.valve_faults = sc.valve_faults;
    summary.terrain = sc.terrain;
    summary.plant = sc.plant;
    const double duration = opts.duration_override.value_or(sc.duration_s);

    // The controller's model of the robot, the model file's whatever the scenario does to the
    // plant: the walk plans on it and the controller evaluates its believed state on it.
    const Humanoid nominal(base_model, sc.support, sc.pelvis_height_m);
    std::unique_ptr<Humanoid> built;  // the plant, on its terrain and with its pushes
    try {
        built = std::make_unique<Humanoid>(model, sc.support, sc.pelvis_height_m, sc.terrain, sc.pushes);
    } catch (const std::invalid_argument& e) {
        throw InputError(sc.file + ": " + e.what());
    }
    Humanoid& robot = *built;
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
    ControlPlan plan = makeControlPlan(base_model, sc.controller.fixed_mode,
                                             sc.controller.paper_knee_gains,
                                             sc.controller.gain_switching);
    plan.scheduler_filter_s = sc.controller.scheduler_filter_s;
    plan.feedforward = sc.controller.feedforward;
    plan.ground = sc.support == Support::Ground;
    plan.mimo_designs = sc.controller.mimo_designs;
    plan.ground_posture = motion->targets(0).q;
    plan.open_loop_motion = motion->openLoop();

    std::unique_ptr<CsvWriter> csv;
    if (!opts.out_dir.empty())
        csv = std::make_unique<CsvWriter>(opts.out_dir + "/trajectory.csv",
                                          trajectoryHeader(motion->annotates(), sc.support == Support::Ground,
                                                           sc.controller.feedforward));
    summary.settle_s = sc.settle_s;
    RunRecorder recorder(sc, csv.get(), opts.table, summary, sc.support == Support::Ground, plan.boundary_fraction,
                      motion->annotates(), model, opts.wall_limit_s);
    TickFanout observers;
    observers.add(&recorder);

    plan.type = sc.controller.type;
    auto* handler = new JointControllerHandler(robot, nominal, *motion,
                                               makeController(plan, base_model, sc.controller.rate_hz),
                                               sc.controller.rate_hz,
                                               sc.settle_s, &observers, sc.sensors);
    handler->setValveFaults(sc.valve_faults);
    robot.addPeriodicHandler(handler);  // the system owns the handler
    robot.system().realizeTopology();
    std::unique_ptr<FrameRecorder> frames;
    if (!opts.out_dir.empty()) FrameRecorder::removeOldFrames(opts.out_dir);
    if (sc.output.render.enabled && !opts.out_dir.empty()) {
        frames = std::make_unique<FrameRecorder>(robot, sc.output.render, opts.out_dir);
        observers.add(frames.get());
    }
    std::unique_ptr<ReplayRecorder> replay;
    if (!opts.out_dir.empty()) {
        std::error_code ec;  // a previous run's replay files never pass for this one's
        for (const char* name : {"scene.json", "poses.csv", "replay.html"})
            std::filesystem::remove(std::filesystem::path(opts.out_dir) / name, ec);
    }
    if (sc.output.replay_hz > 0 && !opts.out_dir.empty()) {
        replay = std::make_unique<ReplayRecorder>(robot, sc, opts.out_dir);
        observers.add(replay.get());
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
        summary.zmp_steps = zmpStepReport(sc.zmp, recorder.zmpTrace()->t, recorder.zmpTrace()->zmp_y,
                                          summary.duration_s - sc.settle_s);
    if (frames) {
        summary.frames = frames->frames();
        summary.render_wall_s = frames->renderSeconds();
    }
    if (replay) {
        try {
            replay->close();
        } catch (const WriteError& e) {
            if (summary.output_error.empty()) summary.output_error = e.what();
        }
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
