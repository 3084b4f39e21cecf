// A scenario file: which robot, how it is supported, what it does, how it is controlled and
// what is written. Loaded strictly (yaml_check.h): unknown, missing, mistyped, non-finite or
// out-of-range values are InputErrors with file, line and key.
#pragma once

#include "hydroleg/contact/terrain.h"
#include "hydroleg/disturbance/disturbance_settings.h"
#include "hydroleg/disturbance/push.h"
#include "hydroleg/disturbance/sensor_fault.h"
#include "hydroleg/disturbance/valve_fault.h"
#include "hydroleg/io/run_files.h"
#include "hydroleg/model/plant_scaling.h"
#include "hydroleg/sensors/sensor_suite.h"
#include "hydroleg/control/controller_settings.h"
#include "hydroleg/control/joint_controller.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/motion_settings.h"
#include "hydroleg/motion/walking_pattern.h"
#include "hydroleg/motion/zmp_motion.h"

#include <optional>
#include <string>
#include <utility>

namespace hydroleg {

enum class Support { FixedPelvis, Ground };

enum class IntegratorType { Heun, RungeKuttaMerson, RungeKutta3, RungeKutta2, SemiExplicitEuler2, Verlet };

struct IntegratorConfig {
    IntegratorType type = IntegratorType::RungeKuttaMerson;
    double accuracy = 1e-4;     ///< relative local error target of the error-controlled methods
    double max_step_s = 1e-3;   ///< cap on the internal step [s]
    /// heun only (`error_states: multibody`): the step control measures the positions' and
    /// velocities' error, not the auxiliary states' (actuator torques, contact states)
    bool error_multibody_only = false;
};

/// A camera that follows the robot: placed relative to the pelvis (scenario
/// output.render.camera).
struct CameraConfig {
    double azimuth_deg = -50, elevation_deg = 20, distance_m = 2.8, fov_y_deg = 40;
    double target_below_pelvis_m = 0.15;  ///< the camera looks at this far below the pelvis
};

struct RenderConfig {
    bool enabled = false;
    double fps = 30;
    int width = 640, height = 480;
    int supersample = 2;  ///< drawn this many times larger and averaged down (smooth edges)
    CameraConfig camera;
};

struct OutputConfig {
    /// csv: trajectory.csv and poses.csv; hdf5: one trajectory.h5 (io/run_files.h, docs/outputs.md)
    OutputFormat format = OutputFormat::Csv;
    int log_every = 1;  ///< one CSV row every N control ticks
    /// poses.csv's rate for the browser replay (render/replay_recorder.h); 0: no scene.json or
    /// poses.csv. 100 Hz keeps the 15.5 s walk's replay.html under 5 MB (docs/replay.md) [Hz]
    double replay_hz = 100;
    RenderConfig render;
};

/// The ground of a trial, where it differs from the model's contact block (the floor and the
/// soles' pads are a property of the experiment as much as of the robot).
struct GroundOverride {
    std::optional<double> stiffness_N_per_m, dissipation_s_per_m, friction_coefficient, loss_factor;
    bool any() const {
        return stiffness_N_per_m || dissipation_s_per_m || friction_coefficient || loss_factor;
    }
};

struct Scenario {
    std::string file;        ///< the scenario YAML
    std::string yaml;        ///< the document as run: the file with the overrides set (no comments)
    std::string name;
    std::string model_file;  ///< resolved against the scenario's folder
    double duration_s = 0;   ///< simulated time, settle phase included [s]
    double settle_s = 0;     ///< hold the start posture before the motion [s]
    Support support = Support::FixedPelvis;
    GroundOverride ground;   ///< support: ground only
    double pelvis_height_m = 1.0;  ///< height of the fixed pelvis origin (hip line) [m]
    MotionSettings motion;   ///< motion: its kind and that kind's keys (motion/motion_settings.h)
    ControllerConfig controller;
    IntegratorConfig integrator;
    OutputConfig output;
    /// sensors: what the controller reads (sensors/sensor_suite.h): ideal by default; a preset
    /// of models/sensor_presets.yaml (beside the model file) with any figure set on top.
    SensorConfig sensors;
    std::string compare_with;  ///< paper table for the report ("table_iii", "table_iv") or ""
    // Robustness (docs/robustness.md): what the controller's model does not know.
    Disturbances disturbances;             ///< disturbances: by type (disturbance/disturbance_settings.h)
    Terrain terrain;                       ///< terrain: the floor (support: ground only)
    PlantScaling plant;                    ///< plant: the simulated robot against the model file
};

/// Loads and validates a scenario YAML (the model file must exist; it is loaded separately).
Scenario loadScenario(const std::string& path);

/// The file with keys overridden (dotted paths to YAML values, as `sweep --set`), checked as
/// strictly as the file itself: an error in an override names the file and the key, no line.
Scenario loadScenario(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides);

/// Refuses a top-level key the scenario has, for a command that cannot honour it: InputError
/// "file:line:col: key: message" (exit 2).
[[noreturn]] void refuseScenarioKey(const Scenario& sc, const std::string& key, const std::string& message);

}  // namespace hydroleg
