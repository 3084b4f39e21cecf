// Hunt–Crossley contact at each point, as Drake's compliant point contact and Simbody's
// HuntCrossleyForce write it: f_n = k·δ·(1 + d·δ̇) while the point is below the ground (δ = −z > 0),
// and never a pull. The dissipation d [s/m] makes the loss grow with the impact speed, so the force
// starts at zero at touch-down (no jump, unlike kelvin_voigt) and a slow touch-down is almost
// elastic: the restitution is e ≈ 1 − (2/3)·d·v for small d·v. It has no state and no
// frequency-dependent loss. `contact.law: hunt_crossley` with `stiffness_N_per_m` and
// `dissipation_s_per_m`.
#pragma once

#include "hydroleg/contact/contact_law.h"
#include "hydroleg/contact/contact_laws.h"

namespace hydroleg {

class HuntCrossleyContact final : public ContactLaw {
public:
    HuntCrossleyContact(double stiffness_N_per_m, double dissipation_s_per_m);
    double normalForce(double z, double zdot, double state, double* state_rate = nullptr) const override;
    bool hasState() const override { return false; }
    double restingState(double) const override { return 0; }
    double heldStiffness() const override { return k_; }

private:
    double k_, d_;
};

/// contact.law: hunt_crossley (contact_laws.h).
ContactLawEntry huntCrossleyLaw();

}  // namespace hydroleg
