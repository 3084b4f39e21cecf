// The robot's sensors together, as the controller gets them at a tick (sensors: scenario block):
// a potentiometer and an actuator force sensor at every joint, the joint rate differentiated
// from the potentiometer and filtered, a 6-axis force/torque sensor on each sole, and a transport
// delay in ticks for all of it (the paper's sub-controllers talk to the main computer at 1 kHz).
// `ideal` (the default) hands the plant's values through untouched, so every trial runs as it
// did before the sensors existed. Each sensor draws from its own stream of the one seed.
#pragma once

#include "hydroleg/sensors/sensor_models.h"
#include "hydroleg/util/joints.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace hydroleg {

struct SensorConfig {
    bool ideal = true;                    ///< every reading exact (then nothing below is used)
    std::uint64_t seed = 1;
    ScalarSensorParams potentiometer;     ///< joint angle [rad]
    double rate_filter_hz = 0;            ///< the differentiated angle's first-order filter (0: none)
    ScalarSensorParams actuator_force;    ///< joint torque [N·m]
    WrenchSensorParams sole;              ///< each sole's force [N] and torque [N·m]
    ImuParams imu;                        ///< the pelvis IMU: gyro [rad/s], accelerometer [m/s²]
    int delay_ticks = 0;                  ///< every reading this many ticks late
};

/// The quantities the robot's sensors measure at a tick, in the sensors' units and frames. `Kind`
/// only tells the truth and the readings apart: they are different types, and one passes for the
/// other only through a named conversion (exactReadings).
template <class Kind>
struct SensedQuantities {
    std::array<double, kNumJoints> angle{}, rate{}, torque{};  ///< [rad, rad/s, N·m]
    std::array<Eigen::Vector3d, 2> sole_force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};   ///< foot frame [N]
    std::array<Eigen::Vector3d, 2> sole_torque{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< foot frame [N·m]
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();            ///< pelvis angular velocity, pelvis frame
    Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  ///< acceleration minus gravity, pelvis frame
};
struct TruthKind;
struct ReadingKind;

/// What the plant is at a tick (the simulator's side only).
using PlantTruth = SensedQuantities<TruthKind>;
/// What the sensors report: all the controller side ever gets.
using SensorReadings = SensedQuantities<ReadingKind>;

/// Ideal sensors: readings equal to the truth, field by field.
SensorReadings exactReadings(const PlantTruth& truth);

/// Each joint's potentiometer, its rate (the potentiometer differentiated and filtered) and its
/// actuator force sensor, read together at one period: the main computer's suite samples them,
/// and so do the joints' sub-controllers (control/local_joint_loop.h), each with its own streams.
class JointSensors {
public:
    /// Joint i draws its potentiometer's noise from stream `pot_stream` + i of `config.seed`, its
    /// force sensor's from `force_stream` + i. Throws std::invalid_argument on a bad figure.
    JointSensors(const SensorConfig& config, double dt_s, std::uint64_t pot_stream, std::uint64_t force_stream);
    /// Joint i's readings of its true angle and torque: angle, rate and torque.
    void read(int i, double angle, double torque, double& angle_read, double& rate_read, double& torque_read);

private:
    std::vector<ScalarSensor> pots_, forces_;
    std::vector<DifferentiatedRate> rates_;
};

class SensorSuite {
public:
    SensorSuite(const SensorConfig& config, double tick_s);
    /// This tick's readings of `truth` (called once a tick, in time order).
    void read(const PlantTruth& truth, SensorReadings& out);
    bool ideal() const { return config_.ideal; }

private:
    SensorConfig config_;
    std::optional<JointSensors> joints_;
    std::vector<WrenchSensor> soles_;
    std::optional<Imu> imu_;
    std::optional<TickDelay<SensorReadings>> delay_;
};

}  // namespace hydroleg
