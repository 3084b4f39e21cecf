#include "hydroleg/model/plant_scaling.h"

#include "hydroleg/util/validation.h"

#include <cmath>
#include <stdexcept>

namespace hydroleg {

namespace {

void requireFactor(double v, const char* field) {
    requireParam(std::isfinite(v) && v > 0 && v <= 100, "plant", field, v, "must be a factor in (0, 100]");
}

}  // namespace

RobotModel scaledPlant(const RobotModel& model, const PlantScaling& k) {
    requireFactor(k.mass, "mass_scale");
    requireFactor(k.actuator_a, "actuator_a_scale");
    requireFactor(k.actuator_b, "actuator_b_scale");
    requireFactor(k.actuator_c, "actuator_c_scale");
    requireFactor(k.pad_stiffness, "pad_stiffness_scale");
    requireFactor(k.pad_loss, "pad_loss_scale");
    RobotModel m = model;
    for (const auto& [name, f] : k.link_mass) {
        requireFactor(f, "link_mass_scale");
        bool found = false;
        for (const UrdfLink& l : m.tree.links) found = found || l.name == name;
        if (!found) throw std::invalid_argument("plant link_mass_scale: no link '" + name + "' in " + m.tree.file);
    }
    for (UrdfLink& l : m.tree.links) {
        const auto it = k.link_mass.find(l.name);
        const double f = k.mass * (it == k.link_mass.end() ? 1.0 : it->second);
        l.mass *= f;
        l.inertia_com *= f;
    }
    for (auto& [name, a] : m.actuator_classes) {
        a.a *= k.actuator_a;
        a.b *= k.actuator_b;
        a.c *= k.actuator_c;
    }
    m.contact.stiffness_N_per_m *= k.pad_stiffness;
    m.contact.loss_factor *= k.pad_loss;
    validate(m.contact);
    return m;
}

}  // namespace hydroleg
