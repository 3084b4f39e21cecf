#include "hydroleg/stack/control_stack.h"

#include "hydroleg/contact/ground_contact.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace hydroleg {

BaseEstimatorParams estimatorParams(const RobotModel& nominal) {
    BaseEstimatorParams p;
    p.gravity_mps2 = nominal.gravity_mps2;
    // the odometry anchors the sole's centre, sunk into its pads by the load: the model's
    // contact points in parallel under a held load (the pads' relaxed stiffness)
    p.sole_point = nominal.soleCentre();
    p.pad_compliance_m_per_N = 1.0 / (nominal.solePoints().size() * makeContactLaw(nominal.contact)->heldStiffness());
    return p;
}

std::array<double, 2> standingShare(const Eigen::Vector2d& c, const Eigen::Vector2d& left, const Eigen::Vector2d& right) {
    const double l = std::clamp((c - right).dot(left - right) / (left - right).squaredNorm(), 0.0, 1.0);
    return {l, 1 - l};
}

ControlStack::ControlStack(const RobotModel& nominal, bool ground, const NominalDynamics& dynamics, const Motion& motion,
                           std::unique_ptr<Controller> controller, double tick_s, double settle_s)
    : nominal_(nominal),
      ground_(ground),
      motion_(motion),
      controller_(std::move(controller)),
      predictor_(nominal.jointActuators(), tick_s, 0),
      tick_s_(tick_s),
      settle_s_(settle_s),
      contact_{ContactHysteresis(nominal.contact_on_N, nominal.contact_off_N, true),
               ContactHysteresis(nominal.contact_on_N, nominal.contact_off_N, true)},
      believed_(nominal, dynamics, ground) {
    if (!controller_) throw std::invalid_argument("ControlStack: no controller");
}

void ControlStack::compensateDelay(int ticks) { predictor_ = DelayPredictor(nominal_.jointActuators(), tick_s_, ticks); }

void ControlStack::step(const SensorReadings& read, double t, ValveCommands& out, StackRecord& record) {
    record = StackRecord();
    if (ground_) {  // the base-state estimator: started where the robot was set down
        const std::array<bool, 2> on = {contact_[0].update(read.sole_force[0].z()),
                                        contact_[1].update(read.sole_force[1].z())};
        record.contact = on;
        if (!estimator_) {
            if (!start_) throw std::logic_error("ControlStack: on the ground, alignBase comes before the first step");
            estimator_.emplace(estimatorParams(nominal_), nominal_.legGeometry(true), nominal_.legGeometry(false),
                               tick_s_, *start_);
        } else {
            estimator_->update(read.gyro, read.specific_force, read.angle, on,
                               {read.sole_force[0].z(), read.sole_force[1].z()});
        }
        record.estimate_valid = true;
        record.estimate = estimator_->estimate();
    }
    // From here on the motion and the controller see the robot as it believes it is (in the air
    // only the plan's feed-forward reads it).
    if (ground_ || controller_->wantsPlan()) believed_.update(estimator_ ? &estimator_->estimate() : nullptr, read);
    if (ground_ && motion_.zmpOnFoundFloor()) findFloors(record.contact);
    if (ground_) record.zmp = sensedZmp(read);
    const double motion_t = t - settle_s_;
    MotionFeedback feedback;
    feedback.zmp_valid = record.zmp.valid;
    feedback.zmp_y = record.zmp.y;
    feedback.zmp_world = record.zmp.world;
    if (ground_ && motion_.readsMassCentre()) feedback.com_world = believed_.massCentre().head<2>();
    if (ground_) {
        feedback.contact = record.contact;
        feedback.sole_load_N = {read.sole_force[0].z(), read.sole_force[1].z()};
        feedback.ankle_z = {believed_.footOrigin(0).z(), believed_.footOrigin(1).z()};
        feedback.pelvis_orientation = record.estimate.orientation.toRotationMatrix();
    }
    motion_.observe(motion_t, feedback, record.annotation);  // feedback motions update here
    const JointTargets target = motion_.targets(motion_t);
    if (!target.reachable()) {  // a feedback motion's pose, known only now: the run ends here
        std::ostringstream msg;
        msg << "the pose at motion time " << motion_t << " s is out of reach of the " << target.unreachableLegs();
        throw std::runtime_error(msg.str());
    }
    ControlInput in;
    in.time = t;
    in.angle = read.angle;
    in.rate = read.rate;
    in.torque = read.torque;
    predictor_.predict(in.angle, in.rate, in.torque);
    in.zmp_valid = record.zmp.valid;
    in.zmp_y = record.zmp.y;
    in.zmp_D = record.zmp.D;
    in.target = target.q;
    PlannedFeedforward ff;
    if (feedforward(motion_t, target, ff)) in.plan = &ff;
    ControlOutput c;
    controller_->step(in, c);
    predictor_.sent(c.valve);
    out.valve = c.valve;
    out.local.valve = c.valve;
    out.local.k1 = c.k1;
    out.local.k2 = c.k2;
    out.local.k3 = c.k3;
    out.local.angle = in.angle;
    out.local.rate = in.rate;
    out.local.torque = in.torque;
    record.target = target.q;
    record.k1 = c.k1;
    record.tau_plan = ff.torque;
    record.l_blend = c.l_blend;
    record.r_blend = c.r_blend;
}

void ControlStack::findFloors(const std::array<bool, 2>& on) {
    for (int f = 0; f < 2; ++f) {
        if (!floors_found_ || (on[f] && !was_on_[f]))
            floor_z_[f] = (believed_.footOrigin(f) + believed_.footRotation(f) * nominal_.soleCentre()).z();
        was_on_[f] = on[f];
    }
    floors_found_ = true;
}

FramedZmp ControlStack::sensedZmp(const SensorReadings& read) const {
    const FootWrench l = believed_.soleWrench(0, read.sole_force[0], read.sole_torque[0]);
    const FootWrench r = believed_.soleWrench(1, read.sole_force[1], read.sole_torque[1]);
    const double floor = floors_found_ ? loadWeightedFloor(l, r, floor_z_[0], floor_z_[1]) : 0.0;
    return framedZmp(l, r, believed_.footOrigin(0), believed_.footOrigin(1), nominal_.min_zmp_load_N, floor);
}

bool ControlStack::feedforward(double motion_t, const JointTargets& target, PlannedFeedforward& ff) const {
    // The plan's feed-forward (beyond the paper, controller.feedforward): the inverse dynamics of
    // the planned accelerations, and the planned rates; it takes over k4's job (the steady load).
    std::optional<PlannedMotion> planned;
    if (controller_->wantsPlan()) planned = motion_.planned(motion_t, target);
    if (planned) {
        ff.torque = believed_.supportTorques(planned->share, planned->pelvis_accel, planned->accel);
        ff.rate = planned->rate;
        return true;
    }
    if (ground_ && controller_->wantsSupport()) {
        // Standing still, the load shared as the believed mass centre sits between the feet. Not
        // as the sole sensors read it: that share follows every sway, so the torque reference
        // gives way to it (up_down fell at 4.6 s).
        const std::array<double, 2> share = standingShare(believed_.massCentre().head<2>(),
                                                          believed_.footOrigin(0).head<2>(),
                                                          believed_.footOrigin(1).head<2>());
        ff.torque = believed_.supportTorques(share, Eigen::Vector3d::Zero(), std::array<double, kNumJoints>{});
        ff.planned = false;
        return true;
    }
    return false;
}

}  // namespace hydroleg
