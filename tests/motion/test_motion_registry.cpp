// The motions by name: the scenario's motion.type takes its choices from the table, each name
// reads its own keys, and each factory builds the motion its settings ask for, from a context
// that holds no Simbody.
#include "hydroleg/motion/motion_registry.h"

#include "hydroleg/motion/ground_walking.h"
#include "hydroleg/motion/zmp_motion.h"

#include "../shipped_model.h"

#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>

using namespace hydroleg;

namespace {

MotionSettings read(const std::string& motion_block, bool on_ground) {
    YamlMap top(YamlField(YAML::Load("motion: " + motion_block), "s.yaml", ""));
    return readMotionSettings(top, on_ground);
}

std::string errorOf(const std::string& motion_block, bool on_ground) {
    try {
        read(motion_block, on_ground);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

MotionContext context(int* standing_calls = nullptr, std::array<double, kNumJoints>* standing_q = nullptr) {
    MotionContext c;
    c.model = &test::model();
    c.scenario_file = "s.yaml";
    c.standing_pelvis = [=](const std::array<double, kNumJoints>& q) {
        if (standing_calls) ++*standing_calls;
        if (standing_q) *standing_q = q;
        return Eigen::Vector3d(0, 0, 0.95);
    };
    return c;
}

}  // namespace

TEST_CASE("motion.type's choices are the table's names, each once, in the documented order") {
    const std::vector<std::string> names = motionNames();
    CHECK(names == std::vector<std::string>{"walking_gait", "up_down", "side_to_side", "pelvis_step", "zmp_control",
                                            "ground_walking"});
    for (const std::string& n : names) CHECK(motionEntry(n).name == n);
    CHECK_THROWS_AS(motionEntry("moonwalk"), std::invalid_argument);
    const std::string e = errorOf("{type: moonwalk}", true);
    for (const std::string& n : names) CHECK(e.find(n) != std::string::npos);  // the message lists them
    CHECK(e.find("s.yaml") != std::string::npos);
}

TEST_CASE("each entry reads its own keys and refuses the other support") {
    CHECK(read("{type: up_down, peak_to_peak_m: 0.04, frequency_hz: 0.5}", true).pelvis.type == PelvisMotionType::UpDown);
    const MotionSettings s2s = read("{type: side_to_side, peak_to_peak_m: 0.04, frequency_hz: 0.5}", true);
    CHECK(s2s.kind == MotionKind::PelvisMotion);
    CHECK(s2s.pelvis.type == PelvisMotionType::SideToSide);
    CHECK(s2s.pelvis.peak_to_peak_m == 0.04);
    CHECK(read("{type: pelvis_step, step_y_m: 0.02}", true).pelvis_step.step_y_m == 0.02);
    CHECK(read("{type: walking_gait, step_period_s: 1, step_length_m: 0.2}", false).gait.step_length_m == 0.2);
    CHECK(errorOf("{type: walking_gait, step_period_s: 1, step_length_m: 0.2}", true).find("fixed_pelvis") !=
          std::string::npos);
    CHECK(errorOf("{type: pelvis_step, step_y_m: 0.02}", false).find("support: ground") != std::string::npos);
    // a key of another motion is not this one's
    CHECK(errorOf("{type: pelvis_step, step_y_m: 0.02, frequency_hz: 0.5}", true).find("frequency_hz") !=
          std::string::npos);
}

TEST_CASE("each factory builds the motion its settings name") {
    const LegGeometry l = test::model().legGeometry(true), r = test::model().legGeometry(false);
    auto same = [](const JointTargets& a, const JointTargets& b) { return a.q == b.q; };
    const MotionSettings gait = read("{type: walking_gait, step_period_s: 1, step_length_m: 0.2}", false);
    const MotionSettings updown = read("{type: up_down, peak_to_peak_m: 0.04, frequency_hz: 0.5}", true);
    const MotionSettings s2s = read("{type: side_to_side, peak_to_peak_m: 0.04, frequency_hz: 0.5}", true);
    const MotionSettings step = read("{type: pelvis_step, step_y_m: 0.02}", true);
    for (double t : {0.3, 0.7, 1.9}) {
        INFO("t = " << t);
        CHECK(same(makeMotion(gait, context())->targets(t), WalkingGaitMotion(gait.gait, l, r).targets(t)));
        CHECK(same(makeMotion(updown, context())->targets(t), PelvisMotion(updown.pelvis, l, r).targets(t)));
        CHECK(same(makeMotion(s2s, context())->targets(t), PelvisMotion(s2s.pelvis, l, r).targets(t)));
        CHECK(same(makeMotion(step, context())->targets(t + 1), PelvisStepMotion(step.pelvis_step, l, r).targets(t + 1)));
    }
    // up and down is not side to side: the table did not hand both the same settings
    CHECK_FALSE(same(makeMotion(updown, context())->targets(0.7), makeMotion(s2s, context())->targets(0.7)));
}

TEST_CASE("the walk asks the plant's side where the standing pelvis is, once, at the standing stance") {
    const MotionSettings walk = read("{type: ground_walking, steps: 2, step_length_m: 0.1, step_period_s: 1, "
                                     "double_support_fraction: 0.2}",
                                     true);
    int calls = 0;
    std::array<double, kNumJoints> q{};
    const std::unique_ptr<Motion> m = makeMotion(walk, context(&calls, &q));
    CHECK(calls == 1);
    const LegGeometry l = test::model().legGeometry(true), r = test::model().legGeometry(false);
    CHECK(q == pelvisOffsetAngles(l, r, walk.walking.leg_height_m, Eigen::Vector3d::Zero()).q);
    CHECK(dynamic_cast<const GroundWalkingMotion*>(m.get()) != nullptr);
}

TEST_CASE("zmp_control without the model's pendulum is bad input naming the model file") {
    RobotModel model = test::model();
    model.zmp_pendulum.reset();
    MotionContext c = context();
    c.model = &model;
    const MotionSettings z = read("{type: zmp_control, reference: [{time_s: 0.5, zmp_y_m: 0.02}], design: {method: lqr}}", true);
    try {
        makeMotion(z, c);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find(model.file) == 0);
        CHECK(std::string(e.what()).find("zmp_pendulum") != std::string::npos);
    }
}
