#include "hydroleg/sim/controller_handler.h"

#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/contact/zmp.h"
#include "hydroleg/sim/eigen_simtk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hydroleg {

using namespace SimTK;

JointControllerHandler::JointControllerHandler(const Humanoid& robot, const NominalHumanoid& nominal, const Motion& motion,
                                               std::unique_ptr<Controller> controller, double rate_hz,
                                               double settle_s, TickObserver* observer, const SensorConfig& sensors,
                                               double local_rate_hz, LocalFeedback local_feedback)
    : PeriodicEventHandler(1.0 / rate_hz),
      robot_(robot),
      dynamics_(nominal.model(), nominal.support() == Support::Ground, weldedPelvisPose(nominal.humanoid())),
      tick_s_(1.0 / rate_hz),
      observer_(observer),
      contact_state_{ContactHysteresis(robot.model().contact_on_N, robot.model().contact_off_N, true),
                     ContactHysteresis(robot.model().contact_on_N, robot.model().contact_off_N, true)},
      sensors_(sensors, 1.0 / rate_hz),
      stack_(nominal.model(), nominal.support() == Support::Ground, dynamics_, motion, std::move(controller),
             1.0 / rate_hz, settle_s) {
    if (nominal.support() != robot.support())
        throw std::invalid_argument("JointControllerHandler: the nominal model's support differs from the plant's");
    if (local_rate_hz > rate_hz) {
        local_tick_s_ = 1.0 / local_rate_hz;
        local_.emplace(sensors, local_tick_s_, local_feedback);
    }
}

namespace {
/// The sub-controllers' ticks, between the control ticks (the handler runs them at its own).
class LocalLoopHandler final : public PeriodicEventHandler {
public:
    LocalLoopHandler(const JointControllerHandler& main, double interval) : PeriodicEventHandler(interval), main_(main) {}
    void handleEvent(State& s, Real, bool&) const override { main_.localTick(s); }

private:
    const JointControllerHandler& main_;
};
}  // namespace

PeriodicEventHandler* JointControllerHandler::makeLocalLoopHandler() const {
    return local_ ? new LocalLoopHandler(*this, local_tick_s_) : nullptr;
}

void JointControllerHandler::localTick(State& s) const {
    if (!local_ || std::abs(s.getTime() - last_tick_) < 1e-12) return;  // a control tick ran them
    std::array<double, kNumJoints> valve{};
    local_->command(jointTruth(s), valve);
    applyValves(s, valve);
}

bool JointControllerHandler::update(State& s) const {
    const double t = s.getTime();
    if (std::abs(t - last_tick_) < 1e-12) return true;  // this tick was already handled
    last_tick_ = t;
    robot_.system().realize(s, Stage::Velocity);
    TickSample sample;
    sample.time = t;
    sense(s, sample);
    SensorReadings read;
    sensors_.read(plantTruth(s, sample), read);
    if (!sensor_faults_.empty()) sensor_faults_.apply(t, read);
    if (!started_ && robot_.contact()) {  // the robot is set down where it stands, and knows it
        BaseEstimate start;
        start.orientation = sample.pelvisOrientation();
        start.position = ::Eigen::Vector3d(sample.pelvis[0], sample.pelvis[1], sample.pelvis[2]);
        start.velocity = sample.pelvis_vel;
        stack_.alignBase(start);
    }
    started_ = true;
    ValveCommands commands;
    StackRecord record;
    stack_.step(read, t, commands, record);
    if (local_) {  // the sub-controllers take the command, and close its torque term at once
        local_->hold(commands.local);
        local_->command(JointTruth{sample.pos, sample.vel, sample.tau}, commands.valve);
    }
    sample.sensed_zmp = record.zmp;
    sample.l_blend = record.l_blend;
    sample.r_blend = record.r_blend;
    sample.estimate_valid = record.estimate_valid;
    sample.estimate = record.estimate;
    sample.annotation = record.annotation;
    sample.des = record.target;
    sample.k1 = record.k1;
    sample.tau_plan = record.tau_plan;
    actuate(s, commands, sample);
    sample.state = &s;
    return observer_ ? observer_->onTick(sample) : true;
}

PlantTruth JointControllerHandler::plantTruth(const State& s, const TickSample& sample) const {
    PlantTruth truth;
    truth.angle = sample.pos;
    truth.rate = sample.vel;
    truth.torque = sample.tau;
    if (!robot_.contact()) return truth;
    // The sole sensors measure in their feet's frames.
    for (int f = 0; f < 2; ++f) {
        const Rotation& R = robot_.foot(f == 0).getBodyRotation(s);
        truth.sole_force[f] = toEigen(~R * toVec3(sample.soles[f].force));
        truth.sole_torque[f] = toEigen(~R * toVec3(sample.soles[f].moment));
    }
    // The pelvis IMU: the rate in its own frame, the tick's mean acceleration less gravity.
    const ::Eigen::Matrix3d R = sample.pelvisOrientation().toRotationMatrix();
    const ::Eigen::Vector3d accel = started_ ? ::Eigen::Vector3d((sample.pelvis_vel - last_pelvis_vel_) / tick_s_)
                                             : ::Eigen::Vector3d::Zero();
    truth.gyro = R.transpose() * sample.pelvis_angvel;
    truth.specific_force = R.transpose() * (accel + ::Eigen::Vector3d(0, 0, robot_.model().gravity_mps2));
    last_pelvis_vel_ = sample.pelvis_vel;
    return truth;
}

void JointControllerHandler::actuate(State& s, const ValveCommands& commands, TickSample& sample) const {
    applyValves(s, commands.valve);
    for (int i = 0; i < kNumJoints; ++i) sample.u[i] = robot_.actuator(i).getValve(s);
}

JointTruth JointControllerHandler::jointTruth(const State& s) const {
    JointTruth j;
    for (int i = 0; i < kNumJoints; ++i) {
        const ActuatedJoint& act = robot_.actuator(i);
        j.angle[i] = act.getAngle(s);
        j.rate[i] = act.getRate(s);
        j.torque[i] = act.getTorque(s);
    }
    return j;
}

void JointControllerHandler::applyValves(State& s, const std::array<double, kNumJoints>& valve) const {
    const double t = s.getTime();
    for (int i = 0; i < kNumJoints; ++i)
        robot_.actuator(i).setValve(s, faults_.empty() ? valve[i] : faults_.apply(i, t, valve[i]));
}

void JointControllerHandler::sense(const State& s, TickSample& sample) const {
    const JointTruth joints = jointTruth(s);
    sample.pos = joints.angle;
    sample.vel = joints.rate;
    sample.tau = joints.torque;
    sample.pelvis = robot_.pelvis().getBodyOriginLocation(s);
    for (int f = 0; f < 2; ++f) {
        // by columns (the foot's axes in ground), not SimTK's strided rows (humanoid.cpp)
        const Rotation& r = robot_.foot(f == 0).getBodyRotation(s);
        const Vec3 x_axis = r.x().asVec3(), y_axis = r.y().asVec3();
        sample.foot_roll[f] = std::asin(std::clamp(y_axis[2], -1.0, 1.0));  // z of the foot's y axis
        sample.foot_yaw[f] = std::atan2(x_axis[1], x_axis[0]);               // its x axis on the ground
    }
    sample.zmp_x = sample.zmp_y = std::numeric_limits<double>::quiet_NaN();
    const GroundContactForce* contact = robot_.contact();
    if (!contact) return;  // in the air: no ground to touch, no sole load
    sample.lowest_non_foot_z = robot_.lowestNonFootHeight(s);
    const Quaternion q = robot_.pelvis().getBodyRotation(s).convertRotationToQuaternion();
    sample.pelvis_quat = {q[0], q[1], q[2], q[3]};
    const Vec3 v = robot_.pelvis().getBodyOriginVelocity(s), w = robot_.pelvis().getBodyAngularVelocity(s);
    sample.pelvis_vel = ::Eigen::Vector3d(v[0], v[1], v[2]);
    sample.pelvis_angvel = ::Eigen::Vector3d(w[0], w[1], w[2]);
    const Vec3 la = robot_.foot(true).getBodyOriginLocation(s);
    const Vec3 ra = robot_.foot(false).getBodyOriginLocation(s);
    sample.foot_xy = {::Eigen::Vector2d(la[0], la[1]), ::Eigen::Vector2d(ra[0], ra[1])};
    // The sole sensors: the net ground wrench on each foot about its sensor origin.
    const Vec3 sensor = toVec3(robot_.model().soleSensor());
    const FootWrench wl = contact->sensorWrench(s, 0, sensor);
    const FootWrench wr = contact->sensorWrench(s, 1, sensor);
    sample.soles = {wl, wr};
    sample.l_foot_fz = wl.force.z();
    sample.r_foot_fz = wr.force.z();
    sample.contact = {contact_state_[0].update(wl.force.z()), contact_state_[1].update(wr.force.z())};
    const Vec3 sole = toVec3(robot_.model().soleCentre());
    std::array<double, 2> floor{};  // the terrain under each sole's centre
    for (int f = 0; f < 2; ++f) {
        const Vec3 c = robot_.foot(f == 0).findStationLocationInGround(s, sole);
        sample.sole_centre[f] = ::Eigen::Vector2d(c[0], c[1]);
        floor[f] = contact->terrain().height(c[0], c[1]);
    }
    const Vec3 com = robot_.matter().calcSystemMassCenterLocationInGround(s);
    sample.com = ::Eigen::Vector3d(com[0], com[1], com[2]);
    // the true ZMP on the floor the soles stand on (on flat ground z = 0)
    const FramedZmp zmp = framedZmp(wl, wr, toEigen(la), toEigen(ra), robot_.model().min_zmp_load_N,
                                    loadWeightedFloor(wl, wr, floor[0], floor[1]));
    if (!zmp.valid) return;
    sample.zmp_valid = true;
    sample.zmp_x = zmp.x;
    sample.zmp_y = zmp.y;
    sample.zmp_world = zmp.world;
    sample.zmp_D = zmp.D;
}

void JointControllerHandler::handleEvent(State& s, Real, bool& shouldTerminate) const {
    if (!update(s)) shouldTerminate = true;
}

}  // namespace hydroleg
