// The control stack driven by hand, with no simulator behind it: readings made up in the test, a
// motion and a controller that record what they were given, and a NominalDynamics double. Each
// figure is checked against a closed form of the robot's geometry (Table I's hip spacing) or of
// the statics of a body on two supports, not against the stack's own arithmetic.
#include "shipped_model.h"
#include "hydroleg/stack/control_stack.h"

#include "hydroleg/model/robot_model.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

using namespace hydroleg;

namespace {

using hydroleg::test::model;

/// Targets that say the time they were asked at (each joint i: t + i/100), and the feedback seen.
class ClockMotion final : public Motion {
public:
    JointTargets targets(double t) const override {
        JointTargets j;
        for (int i = 0; i < kNumJoints; ++i) j.q[i] = t + i / 100.0;
        return j;
    }
    void observe(double t, const MotionFeedback& in, MotionAnnotation&) const override {
        observed_t = t;
        seen = in;
    }
    mutable double observed_t = std::nan("");
    mutable MotionFeedback seen;
};

/// Valve commands that echo the input: valve i = 1000·angle_i + target_i; records the input.
class EchoController final : public Controller {
public:
    explicit EchoController(bool support) : support_(support) {}
    bool wantsSupport() const override { return support_; }
    void step(const ControlInput& in, ControlOutput& out) override {
        last = in;
        had_plan = in.plan != nullptr;
        if (in.plan) plan = *in.plan;
        for (int i = 0; i < kNumJoints; ++i) out.valve[i] = 1000 * in.angle[i] + in.target[i];
        out.l_blend = 0.25;
        out.r_blend = -0.5;
    }
    ControlInput last;
    bool had_plan = false;
    PlannedFeedforward plan;

private:
    bool support_;
};

/// Records the shares it was asked for and answers torque i = i + 10·left share.
class ShareDynamics final : public NominalDynamics {
public:
    PelvisPose weldedPelvis() const override {
        PelvisPose p;
        p.position = Eigen::Vector3d(0, 0, 1.0);
        return p;
    }
    std::array<double, kNumJoints> supportTorques(const BelievedConfiguration& at, const std::array<double, 2>& share,
                                                  const Eigen::Vector3d&, const std::array<double, kNumJoints>&) const override {
        last_share = share;
        last_floating = at.floating;
        std::array<double, kNumJoints> tau{};
        for (int i = 0; i < kNumJoints; ++i) tau[i] = i + 10 * share[0];
        return tau;
    }
    mutable std::array<double, 2> last_share{-1, -1};
    mutable bool last_floating = false;
};

/// Readings of the robot standing still with its legs straight, `left` of `total` newtons on the
/// left sole, each load straight down through its sensor.
SensorReadings standing(double total, double left_share) {
    SensorReadings r;
    r.sole_force[0] = Eigen::Vector3d(0, 0, total * left_share);
    r.sole_force[1] = Eigen::Vector3d(0, 0, total * (1 - left_share));
    r.specific_force = Eigen::Vector3d(0, 0, 9.81);
    return r;
}

BaseEstimate upright(double height) {
    BaseEstimate b;
    b.position = Eigen::Vector3d(0, 0, height);
    return b;
}

}  // namespace

TEST_CASE("in the air the stack hands the readings and the motion's targets at t - settle to the controller") {
    const ShareDynamics dynamics;
    const ClockMotion motion;
    auto owned = std::make_unique<EchoController>(false);
    EchoController& controller = *owned;
    ControlStack stack(model(), false, dynamics, motion, std::move(owned), 0.001, 0.5);
    SensorReadings read;
    for (int i = 0; i < kNumJoints; ++i) read.angle[i] = 0.01 * i, read.rate[i] = -0.1 * i, read.torque[i] = 3.0 * i;
    ValveCommands out;
    StackRecord rec;
    stack.step(read, 1.25, out, rec);
    CHECK(motion.observed_t == 0.75);
    CHECK_FALSE(motion.seen.zmp_valid);
    CHECK_FALSE(controller.last.zmp_valid);
    CHECK_FALSE(controller.had_plan);  // no plan and no ground: no feed-forward
    CHECK_FALSE(rec.estimate_valid);
    for (int i = 0; i < kNumJoints; ++i) {
        CHECK(controller.last.angle[i] == read.angle[i]);
        CHECK(controller.last.rate[i] == read.rate[i]);
        CHECK(controller.last.torque[i] == read.torque[i]);
        CHECK(rec.target[i] == 0.75 + i / 100.0);
        CHECK(out.valve[i] == 1000 * read.angle[i] + rec.target[i]);
    }
    CHECK(rec.l_blend == 0.25);
    CHECK(rec.r_blend == -0.5);
}

TEST_CASE("on the ground the stack needs its initial alignment before the first step") {
    const ShareDynamics dynamics;
    const ClockMotion motion;
    ControlStack stack(model(), true, dynamics, motion, std::make_unique<EchoController>(false), 0.001, 0);
    ValveCommands out;
    StackRecord rec;
    CHECK_THROWS_AS(stack.step(standing(785, 0.5), 0, out, rec), std::logic_error);
}

TEST_CASE("standing straight-legged, the sensed ZMP sits at the load-weighted ankle line: y = (2·share − 1)·D") {
    // With the legs straight the ankles are as far apart as the hips, 0.17780 m (Table I), so the
    // ZMP frame's D is half that, and a load split (s, 1 − s) puts the ZMP at (2s − 1)·D.
    const double D = 0.17780 / 2;
    const ShareDynamics dynamics;
    const ClockMotion motion;
    auto owned = std::make_unique<EchoController>(false);
    EchoController& controller = *owned;
    ControlStack stack(model(), true, dynamics, motion, std::move(owned), 0.001, 0);
    stack.alignBase(upright(0.9));
    ValveCommands out;
    StackRecord rec;
    for (const double s : {0.5, 0.7, 0.1, 1.0}) {
        stack.step(standing(785, s), 0, out, rec);
        REQUIRE(rec.zmp.valid);
        CHECK_ABS(rec.zmp.D, D, 1e-9);
        CHECK_ABS(rec.zmp.y, (2 * s - 1) * D, 1e-9);
        CHECK(controller.last.zmp_valid);
        CHECK(controller.last.zmp_y == rec.zmp.y);
        CHECK(controller.last.zmp_D == rec.zmp.D);
        CHECK(motion.seen.zmp_y == rec.zmp.y);
        CHECK(rec.estimate_valid);
        CHECK(rec.contact[0] == (785 * s > model().contact_off_N));
    }
    // below the nominal model's minimum load there is no ZMP, and the controller is told so
    stack.step(standing(0.5 * model().min_zmp_load_N, 0.5), 0.001, out, rec);
    CHECK_FALSE(rec.zmp.valid);
    CHECK_FALSE(controller.last.zmp_valid);
    CHECK_FALSE(rec.contact[0]);
    CHECK_FALSE(rec.contact[1]);
}

namespace {
/// Holds the start posture, and asks for the ZMP on the floor its soles were found on.
class FloorMotion final : public Motion {
public:
    JointTargets targets(double) const override { return JointTargets(); }
    bool zmpOnFoundFloor() const override { return true; }
};
}  // namespace

TEST_CASE("a motion that asks gets the ZMP on the floor its soles were found on, the others on z = 0") {
    // All the load on the left sole, first straight down (the ZMP under the sensor), then with a
    // tenth of it forward: on the sole's own floor the ZMP moves back by the sensor's height over
    // the sole times f_x / f_z (the model's feet block); on z = 0, by the sensor's height above 0.
    const ShareDynamics dynamics;
    const FloorMotion floor_motion;
    const ClockMotion clock;
    ControlStack found(model(), true, dynamics, floor_motion, std::make_unique<EchoController>(false), 0.001, 0);
    ControlStack start(model(), true, dynamics, clock, std::make_unique<EchoController>(false), 0.001, 0);
    ValveCommands out;
    StackRecord a, b;
    SensorReadings r = standing(785, 1.0);
    found.alignBase(upright(0.9));
    start.alignBase(upright(0.9));
    found.step(r, 0, out, a);
    start.step(r, 0, out, b);
    REQUIRE(a.zmp.valid);
    const double under_sensor = a.zmp.world.x();
    CHECK_ABS(b.zmp.world.x(), under_sensor, 1e-12);  // a vertical load: any plane
    r.sole_force[0].x() = 78.5;
    found.step(r, 0.001, out, a);
    start.step(r, 0.001, out, b);
    const double h = model().feet.sensor_height_m;
    CHECK_ABS(a.zmp.world.x(), under_sensor - h * 0.1, 1e-6);
    // the legs straight under a pelvis at 0.9 m: the sole's underside at 0.9 + hip z − thigh − shank − ankle
    const LegGeometry g = model().legGeometry(true);
    const double sole_z = 0.9 + g.hip_in_pelvis.z() - g.thigh_m - g.shank_m - model().feet.ankle_height_m;
    CHECK_ABS(b.zmp.world.x(), under_sensor - (sole_z + h) * 0.1, 1e-6);
}

TEST_CASE("standing still, a controller that wants support gets the dynamics' torques at the statics' share") {
    // legs straight and the model left-right symmetric: the believed mass centre is midway
    // between the feet, so each carries half
    const ShareDynamics dynamics;
    const ClockMotion motion;
    auto owned = std::make_unique<EchoController>(true);
    EchoController& controller = *owned;
    ControlStack stack(model(), true, dynamics, motion, std::move(owned), 0.001, 0);
    stack.alignBase(upright(0.9));
    ValveCommands out;
    StackRecord rec;
    stack.step(standing(785, 0.8), 0, out, rec);  // the soles' split does not set the share
    REQUIRE(controller.had_plan);
    CHECK_FALSE(controller.plan.planned);
    CHECK_ABS(dynamics.last_share[0], 0.5, 1e-9);
    CHECK_ABS(dynamics.last_share[1], 0.5, 1e-9);
    CHECK(dynamics.last_floating);
    for (int i = 0; i < kNumJoints; ++i) CHECK(rec.tau_plan[i] == controller.plan.torque[i]);
    CHECK_ABS(rec.tau_plan[3], 3 + 10 * 0.5, 1e-8);
}

TEST_CASE("the statics of a body on two supports: the share of each foot, clamped outside them") {
    const Eigen::Vector2d l(0.1, 0.09), r(0.1, -0.09);
    auto left = [&](const Eigen::Vector2d& c) { return standingShare(c, l, r)[0]; };
    CHECK_ABS(left(Eigen::Vector2d(0.1, 0.0)), 0.5, 1e-15);
    CHECK_ABS(left(Eigen::Vector2d(0.3, 0.045)), 0.75, 1e-15);  // only the lateral offset counts
    CHECK_ABS(left(Eigen::Vector2d(0.1, -0.072)), 0.1, 1e-15);
    CHECK(left(Eigen::Vector2d(0.1, 0.2)) == 1.0);
    CHECK(left(Eigen::Vector2d(0.1, -0.2)) == 0.0);
    const auto s = standingShare(Eigen::Vector2d(0.1, 0.03), l, r);
    CHECK_ABS(s[0] + s[1], 1.0, 1e-15);
}
