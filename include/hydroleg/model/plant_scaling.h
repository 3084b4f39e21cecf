// Model mismatch (scenario `plant:`): the simulated robot made different from the model file
// while the controller keeps the file's model (its gains, designs, feed-forward, planner and
// estimator). Each factor multiplies the file's figure; 1 leaves it.
#pragma once

#include "hydroleg/model/robot_model.h"

#include <map>
#include <string>

namespace hydroleg {

struct PlantScaling {
    double mass = 1;  ///< every link's mass and inertia (same shapes, denser)
    std::map<std::string, double> link_mass;  ///< one link's mass and inertia, on top of `mass`
    double actuator_a = 1, actuator_b = 1, actuator_c = 1;  ///< every actuator's eq. (3-4) a, b, c
    double pad_stiffness = 1, pad_loss = 1;  ///< the soles' pad storage stiffness and loss factor
    bool any() const {
        return mass != 1 || !link_mass.empty() || actuator_a != 1 || actuator_b != 1 || actuator_c != 1 ||
               pad_stiffness != 1 || pad_loss != 1;
    }
};

/// The model with the scaling applied: link masses and inertias about their mass centres, every
/// actuator class's a, b, c, and the contact's pad. Throws std::invalid_argument for a factor
/// that is not > 0 or a link the tree does not have.
RobotModel scaledPlant(const RobotModel& model, const PlantScaling& scaling);

}  // namespace hydroleg
