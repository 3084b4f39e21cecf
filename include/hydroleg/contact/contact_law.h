// The seam for a contact law: how the ground pushes back on one contact point of a sole, normal
// to the plane z = 0, with one internal state number per point (a pad's arm stroke; a law without
// one keeps it at 0). The tangential stick-and-slip friction (ground_contact.h) is common to
// every law and reads the law's normal force. The force element (contact_force.h) holds one law,
// chosen by the model's `contact.law` (makeContactLaw). A new law is one file beside this one,
// its value of `contact.law` (model/robot_model.cpp) and its case in makeContactLaw.
#pragma once

#include <memory>

namespace hydroleg {

struct ContactParams;

class ContactLaw {
public:
    virtual ~ContactLaw() = default;
    /// The normal force on a point at height z moving at ż, its state at `state` [N, ≥ 0];
    /// `state_rate` (if given) receives the state's rate.
    virtual double normalForce(double z, double zdot, double state, double* state_rate = nullptr) const = 0;
    /// Whether the law has a state (otherwise it stays 0 and its rate is 0).
    virtual bool hasState() const = 0;
    /// The state of a point resting at `depth` into the ground (a run's standing start).
    virtual double restingState(double depth) const = 0;
    /// The stiffness a held load feels, per point [N/m]: a standing robot's depth, the base
    /// estimator's compliance.
    virtual double heldStiffness() const = 0;
};

/// The law the parameters name (contact.law).
std::unique_ptr<ContactLaw> makeContactLaw(const ContactParams& c);

}  // namespace hydroleg
