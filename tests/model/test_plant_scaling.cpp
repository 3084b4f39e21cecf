// Model mismatch: each factor lands on its figures and nowhere else; bad factors and unknown
// links are refused.
#include "hydroleg/model/plant_scaling.h"

#include "approx.h"

#include <stdexcept>
#include <string>

using namespace hydroleg;

namespace {
const RobotModel& shipped() {
    static const RobotModel m = loadRobotModel(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    return m;
}
}  // namespace

TEST_CASE("mass scaling: every link's mass and inertia, one link on top") {
    PlantScaling k;
    k.mass = 1.1;
    k.link_mass["pelvis"] = 1.2;
    const RobotModel m = scaledPlant(shipped(), k);
    const UrdfLink& p0 = shipped().tree.link("pelvis");
    const UrdfLink& p1 = m.tree.link("pelvis");
    CHECK_REL(p1.mass, p0.mass * 1.32, 1e-15);
    CHECK_REL(p1.inertia_com(0, 0), p0.inertia_com(0, 0) * 1.32, 1e-15);
    CHECK_REL(m.tree.link("l_shank").mass, shipped().tree.link("l_shank").mass * 1.1, 1e-15);
    const double others = shipped().tree.totalMass() - p0.mass;
    CHECK_REL(m.tree.totalMass(), others * 1.1 + p0.mass * 1.32, 1e-14);
    CHECK((m.tree.link("l_shank").com - shipped().tree.link("l_shank").com).norm() == 0);  // shapes unchanged
}

TEST_CASE("actuator and pad scaling, 1 leaves the model as it is") {
    PlantScaling k;
    k.actuator_a = 0.8;
    k.actuator_b = 1.2;
    k.actuator_c = 0.9;
    k.pad_stiffness = 0.5;
    k.pad_loss = 2.0;
    const RobotModel m = scaledPlant(shipped(), k);
    const ActuatorParams& a0 = shipped().actuator("l_knee_pitch");
    const ActuatorParams& a1 = m.actuator("l_knee_pitch");
    CHECK_REL(a1.a, a0.a * 0.8, 1e-15);
    CHECK_REL(a1.b, a0.b * 1.2, 1e-15);
    CHECK_REL(a1.c, a0.c * 0.9, 1e-15);
    CHECK(a1.u_max == a0.u_max);
    CHECK_REL(m.contact.stiffness_N_per_m, shipped().contact.stiffness_N_per_m * 0.5, 1e-15);
    CHECK_REL(m.contact.loss_factor, shipped().contact.loss_factor * 2.0, 1e-15);
    CHECK_REL(m.tree.totalMass(), shipped().tree.totalMass(), 1e-15);
    CHECK_FALSE(PlantScaling().any());
}

TEST_CASE("a factor out of range or a link the tree lacks is refused") {
    PlantScaling k;
    k.actuator_c = 0;
    CHECK_THROWS_WITH_AS(scaledPlant(shipped(), k), "plant actuator_c_scale = 0: must be a factor in (0, 100]",
                         std::invalid_argument);
    PlantScaling l;
    l.link_mass["torso"] = 1.1;
    CHECK_THROWS_AS(scaledPlant(shipped(), l), std::invalid_argument);
}
